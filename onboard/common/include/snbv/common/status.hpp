#pragma once
/// Status and Result: how every fallible function in snbv reports failure.
///
/// `Status` is two words (a code and a pointer to a static message), never allocates and
/// is safe on hot paths. `Result<T, E>` carries either a value or an error `E` (a `Status`
/// by default; the config loader uses a string-bearing error because its messages name
/// files and lines). No exception crosses a module boundary: adapters catch and convert.

#include <cassert>
#include <cstdint>
#include <new>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace snbv {

enum class StatusCode : std::uint8_t {
  kOk = 0,
  kInvalidArgument,    ///< input from outside failed validation
  kOutOfRange,         ///< a value outside its allowed range
  kResourceExhausted,  ///< a fixed-capacity structure is full (counted by the owner)
  kDeadlineExceeded,   ///< the cycle's deadline passed; state stays consistent
  kUnavailable,        ///< a peer or resource is not there (link down, no data)
  kNotFound,
  kCorrupt,  ///< checksum or format error in stored or received data
  kIoError,
  kInternal,  ///< a programmer error that was caught rather than asserted
};

/// Stable lower-case name of a code, e.g. "resource_exhausted".
[[nodiscard]] std::string_view toString(StatusCode code) noexcept;

class [[nodiscard]] Status {
 public:
  constexpr Status() noexcept = default;
  /// `message` must outlive the Status (a string literal in practice).
  constexpr Status(StatusCode code, const char* message) noexcept : code_(code), message_(message) {}

  static constexpr Status ok() noexcept { return {}; }

  [[nodiscard]] constexpr bool isOk() const noexcept { return code_ == StatusCode::kOk; }
  constexpr explicit operator bool() const noexcept { return isOk(); }
  [[nodiscard]] constexpr StatusCode code() const noexcept { return code_; }
  [[nodiscard]] constexpr std::string_view message() const noexcept {
    return message_ != nullptr ? std::string_view(message_) : std::string_view();
  }

  friend constexpr bool operator==(const Status& a, const Status& b) noexcept { return a.code_ == b.code_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  const char* message_ = nullptr;
};

/// Tag that marks the error alternative when constructing a Result.
template <typename E>
struct Err {
  E error;
};
template <typename E>
Err(E) -> Err<E>;

/// Either a value of type T or an error of type E. Allocation-free unless T or E allocate.
template <typename T, typename E = Status>
class [[nodiscard]] Result {
 public:
  // NOLINTNEXTLINE(google-explicit-constructor): implicit from a value, like std::expected.
  Result(T value) noexcept(std::is_nothrow_move_constructible_v<T>)
      : storage_(std::in_place_index<0>, std::move(value)) {}
  template <typename U>
  // NOLINTNEXTLINE(google-explicit-constructor)
  Result(Err<U> err) : storage_(std::in_place_index<1>, E(std::move(err.error))) {}

  [[nodiscard]] bool hasValue() const noexcept { return storage_.index() == 0; }
  explicit operator bool() const noexcept { return hasValue(); }

  /// Precondition: hasValue().
  [[nodiscard]] T& value() & noexcept { return *std::get_if<0>(&storage_); }
  [[nodiscard]] const T& value() const& noexcept { return *std::get_if<0>(&storage_); }
  [[nodiscard]] T&& value() && noexcept { return std::move(*std::get_if<0>(&storage_)); }
  T* operator->() noexcept { return std::get_if<0>(&storage_); }
  const T* operator->() const noexcept { return std::get_if<0>(&storage_); }
  T& operator*() & noexcept { return value(); }
  const T& operator*() const& noexcept { return value(); }

  /// Precondition: !hasValue().
  [[nodiscard]] const E& error() const& noexcept { return *std::get_if<1>(&storage_); }
  [[nodiscard]] E&& error() && noexcept { return std::move(*std::get_if<1>(&storage_)); }

 private:
  std::variant<T, E> storage_;
};

}  // namespace snbv
