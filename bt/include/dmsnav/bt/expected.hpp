#pragma once
/// A value or an error text (BT.CPP's Expected<T>): an expected miss, never an exception (STYLE 7).

#include <string>
#include <utility>
#include <variant>

#include "dmsnav/core/error.hpp"

namespace dmsnav::bt {

/// Wraps an error text so that `return Unexpected("...")` converts to any Expected<T>.
struct Unexpected {
  std::string error;
  explicit Unexpected(std::string text) : error(std::move(text)) {}
};

/// Either a T or the text of why there is none. Reading value() of an error is a programmer
/// error (asserts).
template <typename T>
class Expected {
 public:
  Expected(T value) : data_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit
  Expected(Unexpected error)                                              // NOLINT: implicit
      : data_(std::in_place_index<1>, std::move(error.error)) {}

  bool has_value() const { return data_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  const T& value() const& {
    DMSNAV_ASSERT(has_value());
    return std::get<0>(data_);
  }
  T& value() & {
    DMSNAV_ASSERT(has_value());
    return std::get<0>(data_);
  }
  T&& value() && {
    DMSNAV_ASSERT(has_value());
    return std::get<0>(std::move(data_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  /// The value, or `fallback` when there is none.
  T value_or(T fallback) const { return has_value() ? std::get<0>(data_) : std::move(fallback); }

  /// The error text; empty when there is a value.
  std::string error() const { return has_value() ? std::string{} : std::get<1>(data_); }

 private:
  std::variant<T, std::string> data_;
};

/// Success or an error text (BT.CPP's Result).
using Result = Expected<std::monostate>;

}  // namespace dmsnav::bt
