#include "net/auth_throttle.h"

#include <algorithm>
#include <cmath>

#include <boost/asio/ip/address.hpp>

namespace classmate::net {

std::string AuthSource(std::string_view address) {
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(std::string(address), ec);
  if (ec) return std::string(address);
  if (a.is_v4()) return a.to_string();
  const auto v6 = a.to_v6();
  if (v6.is_v4_mapped()) return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, v6).to_string();
  auto bytes = v6.to_bytes();
  std::fill(bytes.begin() + 8, bytes.end(), 0);
  return boost::asio::ip::address_v6(bytes).to_string() + "/64";
}

double AuthThrottle::WaitFor(const std::string& source, double now) const {
  const auto it = sources_.find(source);
  if (it == sources_.end()) return 0.0;
  return std::max(0.0, it->second.blocked_until - now);
}

void AuthThrottle::OnFailure(const std::string& source, double now) {
  auto it = sources_.find(source);
  if (it == sources_.end()) {
    if (sources_.size() >= config_.max_sources) ForgetQuietest();
    it = sources_.emplace(source, Record{}).first;
  }
  Record& r = it->second;
  if (r.failures > 0 && now - r.last_failure > config_.forget_after) r = Record{};
  r.failures++;
  r.last_failure = now;
  const int beyond = r.failures - config_.free_failures;
  if (beyond > 0) {
    // 1, 2, 4, ... times first_wait; the exponent is capped so that it cannot overflow.
    const double wait = config_.first_wait * std::ldexp(1.0, std::min(beyond - 1, 30));
    r.blocked_until = now + std::min(wait, config_.max_wait);
  }
}

void AuthThrottle::OnSuccess(const std::string& source) { sources_.erase(source); }

void AuthThrottle::ForgetQuietest() {
  auto quietest = sources_.begin();
  for (auto it = sources_.begin(); it != sources_.end(); ++it) {
    if (it->second.last_failure < quietest->second.last_failure) quietest = it;
  }
  if (quietest != sources_.end()) sources_.erase(quietest);
}

}  // namespace classmate::net
