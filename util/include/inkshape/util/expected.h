#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace inkshape {

/// Why an I/O or decoding step failed, in words a user can act on.
struct Error {
  std::string message;
};

/// The value of a fallible step of the host, the tools or the viewer, or the Error that
/// prevented it: their one error convention (docs/architecture.md, "Errors"). std::expected
/// arrives with C++23; this is the subset inkshape needs.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : v_(std::in_place_index<0>, std::move(value)) {}
  Expected(Error error) : v_(std::in_place_index<1>, std::move(error)) {}

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Success without a value: `return Ok{};`.
struct Ok {};

/// A step that yields nothing but can fail.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Ok) {}
  Expected(Error error) : error_(std::move(error)) {}

  bool has_value() const { return !error_; }
  explicit operator bool() const { return has_value(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

/// Shorthand for returning an error.
inline Error make_error(std::string message) { return Error{std::move(message)}; }

}  // namespace inkshape
