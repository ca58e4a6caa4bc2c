#pragma once
// CPU time of this process's threads, by thread name, from
// /proc/self/task/*/stat (Linux; empty elsewhere). The SLAM engine names its
// threads "slam-local", "slam-global" and "slam-map"; the GUI thread is the
// one whose id is the process id.

#include <string>
#include <vector>

namespace classmate::gui {

struct ThreadCpuTime {
  int tid = 0;
  std::string name;
  double seconds = 0.0;  ///< user + system CPU time so far
  bool main = false;     ///< the process's first thread (the GUI thread)
};

/// Every thread of this process now.
std::vector<ThreadCpuTime> ReadThreadCpuTimes();

/// User + system CPU seconds of the whole process so far.
double ReadProcessCpuSeconds();

}  // namespace classmate::gui
