#pragma once
/// Error family and check macros of gin-cpp.
///
/// Library code throws one of these; only the executable's `main` turns them into a one-line
/// message and an exit code (2 for errors, 64 for usage errors).
#include <sstream>
#include <stdexcept>
#include <string>

namespace gin {

/// Base of every error thrown by gin-cpp.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};
/// Bad configuration: file, line, key, value and what is allowed are in the message.
class ConfigError : public Error {
 public:
  using Error::Error;
};
/// SUMO raised or the simulation reached a state the environment cannot continue from.
class SimulationError : public Error {
 public:
  using Error::Error;
};
/// A checkpoint that cannot be written, read or does not match the configuration.
class CheckpointError : public Error {
 public:
  using Error::Error;
};
/// Input data (network file, demonstration file, exported model) that cannot be used.
class DataError : public Error {
 public:
  using Error::Error;
};
/// A numerical failure (NaN/Inf in a loss or parameter).
class NumericalError : public Error {
 public:
  using Error::Error;
};
/// The command line was used wrongly (exit code 64).
class UsageError : public Error {
 public:
  using Error::Error;
};

namespace detail {
template <class T>
std::string to_display(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
[[noreturn]] void throw_check_failure(const char* file, int line, const std::string& expr,
                                      const std::string& detail);
}  // namespace detail
}  // namespace gin

/// Throws gin::Error with file and line when `cond` is false; `msg` is streamed (`"x=" << x`).
#define GIN_CHECK(cond, msg)                                                              \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::ostringstream gin_check_os_;                                                   \
      gin_check_os_ << msg;                                                               \
      ::gin::detail::throw_check_failure(__FILE__, __LINE__, #cond, gin_check_os_.str()); \
    }                                                                                     \
  } while (0)

#define GIN_CHECK_OP_(a, b, op)                                                            \
  do {                                                                                     \
    const auto& gin_a_ = (a);                                                              \
    const auto& gin_b_ = (b);                                                              \
    if (!(gin_a_ op gin_b_)) {                                                             \
      ::gin::detail::throw_check_failure(                                                  \
          __FILE__, __LINE__, #a " " #op " " #b,                                           \
          ::gin::detail::to_display(gin_a_) + " vs " + ::gin::detail::to_display(gin_b_)); \
    }                                                                                      \
  } while (0)

/// Comparison checks that report both values: `GIN_CHECK_EQ(a, b)` -> "a == b (3 vs 4)".
#define GIN_CHECK_EQ(a, b) GIN_CHECK_OP_(a, b, ==)
#define GIN_CHECK_NE(a, b) GIN_CHECK_OP_(a, b, !=)
#define GIN_CHECK_LT(a, b) GIN_CHECK_OP_(a, b, <)
#define GIN_CHECK_LE(a, b) GIN_CHECK_OP_(a, b, <=)
#define GIN_CHECK_GT(a, b) GIN_CHECK_OP_(a, b, >)
#define GIN_CHECK_GE(a, b) GIN_CHECK_OP_(a, b, >=)
