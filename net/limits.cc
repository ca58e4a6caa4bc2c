#include "net/limits.h"

#include <algorithm>

namespace classmate::net {

bool TokenBucket::Take(double now) {
  if (last_ >= 0.0 && now > last_) tokens_ = std::min(burst_, tokens_ + (now - last_) * rate_);
  last_ = std::max(last_, now);
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

bool TickDue(double now, double period, double* next) {
  if (now < *next) return false;
  *next += period;
  if (*next <= now) *next = now + period;
  return true;
}

}  // namespace classmate::net
