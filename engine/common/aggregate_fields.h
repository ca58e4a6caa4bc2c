#pragma once
// The number of members of a plain aggregate struct, found at compile time by
// brace-initialising it with ever more "convert to anything" values (the trick
// Boost.PFR uses). A configuration struct with a table of its fields
// static_asserts that the table has a row for every member, so a field added
// to the struct and forgotten in the table does not compile.

#include <cstddef>
#include <utility>

namespace classmate {
namespace aggregate_fields_internal {

struct AnyValue {
  template <typename T>
  constexpr operator T() const noexcept {  // NOLINT(google-explicit-constructor): the point of it
    return T{};
  }
};

template <typename T, typename... Values>
constexpr auto BraceInitialisable(int) -> decltype(T{std::declval<Values>()...}, true) {
  return true;
}
template <typename T, typename... Values>
constexpr bool BraceInitialisable(...) {
  return false;
}

}  // namespace aggregate_fields_internal

/// Members of the aggregate T (no base classes, no arrays or nested
/// aggregates among the members: a config struct of ints, doubles and bools).
template <typename T, typename... Values>
constexpr std::size_t AggregateFieldCount() {
  using aggregate_fields_internal::AnyValue;
  if constexpr (aggregate_fields_internal::BraceInitialisable<T, Values..., AnyValue>(0)) {
    return AggregateFieldCount<T, Values..., AnyValue>();
  } else {
    return sizeof...(Values);
  }
}

}  // namespace classmate
