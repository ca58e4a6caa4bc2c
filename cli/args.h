#pragma once
// Small helpers the commands share for reading their arguments.

#include <sstream>
#include <string>

namespace classmate::cli {

/// The whole of `s` as a number ("0.5x" is not one).
inline bool ParseNumber(const std::string& s, double* out) {
  std::istringstream in(s);
  in >> *out;
  return in && in.peek() == std::char_traits<char>::eof();
}

}  // namespace classmate::cli
