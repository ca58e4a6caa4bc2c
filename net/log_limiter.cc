#include "net/log_limiter.h"

namespace classmate::net {

bool LogLimiter::Allow(const std::string& category, double now, std::uint64_t* held_back) {
  auto it = categories_.find(category);
  if (it == categories_.end()) it = categories_.emplace(category, Category(config_)).first;
  Category& c = it->second;
  *held_back = 0;
  if (!c.bucket.Take(now)) {
    if (c.held_back++ == 0) c.first_held_back = now;
    ++held_back_total_;
    return false;
  }
  *held_back = c.held_back;
  c.held_back = 0;
  return true;
}

std::vector<std::string> LogLimiter::Summaries(double now) {
  std::vector<std::string> lines;
  for (auto& [name, c] : categories_) {
    if (c.held_back == 0 || now - c.first_held_back < config_.summary_after) continue;
    lines.push_back(std::to_string(c.held_back) + " more '" + name + "' lines held back in the last " +
                    std::to_string(static_cast<int>(now - c.first_held_back)) + " s");
    c.held_back = 0;
  }
  return lines;
}

}  // namespace classmate::net
