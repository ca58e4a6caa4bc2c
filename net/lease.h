#pragma once
// The control lease: at most one console drives the robot; the others watch.
// A lease is released explicitly or when its connection ends; it is never
// taken away from a live holder.

#include <cstdint>
#include <string>

namespace classmate::net {

class LeaseManager {
 public:
  /// True if `session` holds the lease afterwards (it may already have held it).
  bool Acquire(std::uint32_t session, const std::string& name);
  /// True if `session` held the lease and released it.
  bool Release(std::uint32_t session);

  bool held() const { return holder_ != 0; }
  bool HeldBy(std::uint32_t session) const { return session != 0 && holder_ == session; }
  const std::string& holder_name() const { return holder_name_; }

 private:
  std::uint32_t holder_ = 0;  // 0: free (session ids start at 1)
  std::string holder_name_;
};

}  // namespace classmate::net
