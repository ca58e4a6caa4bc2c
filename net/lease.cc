#include "net/lease.h"

namespace classmate::net {

bool LeaseManager::Acquire(std::uint32_t session, const std::string& name) {
  if (session == 0) return false;
  if (holder_ != 0 && holder_ != session) return false;
  holder_ = session;
  holder_name_ = name;
  return true;
}

bool LeaseManager::Release(std::uint32_t session) {
  if (session == 0 || holder_ != session) return false;
  holder_ = 0;
  holder_name_.clear();
  return true;
}

}  // namespace classmate::net
