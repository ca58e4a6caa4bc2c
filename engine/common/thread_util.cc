#include "engine/common/thread_util.h"

#if defined(__linux__)
#include <malloc.h>
#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace classmate {

void LowerCurrentThreadPriority(int increment) {
#if defined(__linux__)
  // On Linux the nice value is per thread: PRIO_PROCESS with a thread id.
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  const int current = getpriority(PRIO_PROCESS, tid);
  setpriority(PRIO_PROCESS, tid, current + increment);
#else
  (void)increment;
#endif
}

void NameCurrentThread(const char* name) {
#if defined(__linux__)
  char buffer[16] = {};
  for (int i = 0; i < 15 && name[i] != '\0'; ++i) buffer[i] = name[i];
  pthread_setname_np(pthread_self(), buffer);
#else
  (void)name;
#endif
}

void ReleaseFreeMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void UseOneAllocatorArena() {
#if defined(__GLIBC__)
  mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace classmate
