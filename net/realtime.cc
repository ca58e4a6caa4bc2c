#include "net/realtime.h"

#include <sched.h>

#include <cstring>
#include <system_error>

namespace classmate::net {

std::string MakeCurrentThreadRealtime(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  return error == 0 ? std::string() : std::string(std::strerror(error));
}

PriorityInheritingMutex::PriorityInheritingMutex() {
  pthread_mutexattr_t attr;
  pthread_mutexattr_init(&attr);
  pthread_mutexattr_settype(&attr, PTHREAD_MUTEX_RECURSIVE);
  pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT);
  const int error = pthread_mutex_init(&mutex_, &attr);
  pthread_mutexattr_destroy(&attr);
  if (error != 0) throw std::system_error(error, std::generic_category(), "pthread_mutex_init");
}

PriorityInheritingMutex::~PriorityInheritingMutex() { pthread_mutex_destroy(&mutex_); }

void PriorityInheritingMutex::lock() {
  const int error = pthread_mutex_lock(&mutex_);
  if (error != 0) throw std::system_error(error, std::generic_category(), "pthread_mutex_lock");
}

void PriorityInheritingMutex::unlock() { pthread_mutex_unlock(&mutex_); }

}  // namespace classmate::net
