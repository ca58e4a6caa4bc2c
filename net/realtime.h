#pragma once
// What the robot's control thread needs to keep its period on a busy
// machine: a real-time scheduling class, and a mutex with priority
// inheritance, so that a normal thread holding the lock the control thread
// waits for runs at the control thread's priority until it lets go (without
// it, a preempted io thread would delay the safety layer). Linux; elsewhere
// the class is refused and the mutex is a plain recursive one.

#include <pthread.h>

#include <string>

namespace classmate::net {

/// Puts the calling thread in SCHED_FIFO at `priority` (1..99). Returns an
/// empty string, or why not (no privilege: CAP_SYS_NICE or RLIMIT_RTPRIO).
std::string MakeCurrentThreadRealtime(int priority);

/// A recursive mutex with priority inheritance (BasicLockable).
class PriorityInheritingMutex {
 public:
  PriorityInheritingMutex();
  ~PriorityInheritingMutex();
  PriorityInheritingMutex(const PriorityInheritingMutex&) = delete;
  PriorityInheritingMutex& operator=(const PriorityInheritingMutex&) = delete;
  void lock();
  void unlock();

 private:
  pthread_mutex_t mutex_;
};

}  // namespace classmate::net
