#pragma once

// Errors, the three tiers of STYLE.md:
//  - bad input at an API or file boundary: throw stereotrack::Error with a message a user can
//    act on (which file, which key, what was expected) — THROW_CHECK / ThrowError;
//  - broken invariants (a bug in this code): CHECK, which throws InternalError;
//  - expected failures (nothing found): values in result structs, never exceptions.
// The library never calls exit(); the binary maps Error to exit code 1 and UsageError to 2.

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace stereotrack {

// Bad input: a file, a flag value or data that cannot be used as it is.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad input on the command line (a flag or its value); the binary exits with code 2.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
};

// A broken invariant inside the library: a bug, not the user's fault.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

// Throws Error with a fmt-formatted message.
template <typename... Args>
[[noreturn]] void ThrowError(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

namespace internal {
[[noreturn]] void FailCheck(const char* file,
                            int line,
                            const char* condition,
                            const std::string& message);
}  // namespace internal

}  // namespace stereotrack

// Bad input at an API boundary: throws stereotrack::Error(message) unless `condition` holds.
#define THROW_CHECK(condition, ...)                           \
  do {                                                        \
    if (!(condition)) ::stereotrack::ThrowError(__VA_ARGS__); \
  } while (false)

// A broken invariant: throws stereotrack::InternalError naming the place and the condition.
#define CHECK(condition, ...)                                             \
  do {                                                                    \
    if (!(condition))                                                     \
      ::stereotrack::internal::FailCheck(                                 \
          __FILE__, __LINE__, #condition, ::fmt::format("" __VA_ARGS__)); \
  } while (false)
