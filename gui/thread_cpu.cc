#include "gui/thread_cpu.h"

#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace classmate::gui {

namespace {

// "tid (comm) state ppid ... utime stime ...": comm may hold spaces and
// parentheses, so the fields are counted from the last ')'. utime and stime
// are fields 14 and 15 (proc(5)), in clock ticks.
bool ReadStat(const std::string& path, std::string* name, double* seconds) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto open = line.find('('), close = line.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return false;
  if (name) *name = line.substr(open + 1, close - open - 1);
  std::istringstream fields(line.substr(close + 2));
  std::string field;
  double utime = 0.0, stime = 0.0;
  for (int i = 3; fields >> field; ++i) {
    if (i == 14) utime = std::strtod(field.c_str(), nullptr);
    if (i == 15) {
      stime = std::strtod(field.c_str(), nullptr);
      break;
    }
  }
  *seconds = (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  return true;
}

}  // namespace

std::vector<ThreadCpuTime> ReadThreadCpuTimes() {
  std::vector<ThreadCpuTime> out;
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return out;
  const int pid = static_cast<int>(getpid());
  while (const dirent* entry = readdir(dir)) {
    const int tid = std::atoi(entry->d_name);
    if (tid <= 0) continue;
    ThreadCpuTime t;
    t.tid = tid;
    t.main = tid == pid;
    if (ReadStat("/proc/self/task/" + std::string(entry->d_name) + "/stat", &t.name, &t.seconds)) {
      out.push_back(t);
    }
  }
  closedir(dir);
  return out;
}

double ReadProcessCpuSeconds() {
  double seconds = 0.0;
  ReadStat("/proc/self/stat", nullptr, &seconds);
  return seconds;
}

}  // namespace classmate::gui
