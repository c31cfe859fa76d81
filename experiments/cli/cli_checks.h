#pragma once
// Validators for the command line's numbers, with one-line messages. CLI11's own PositiveNumber
// prints its range as "0.000000 to 17976931348623157...", over two lines, and an unsigned seed
// parsed by CLI11 wraps "-1" and 2^64 to 2^64-1 silently.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace ilpo::cli {

namespace detail {
inline CLI::Validator number_above(double lowest, bool inclusive, const std::string& text) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(value.c_str(), &end);
        const bool ok = !value.empty() && end != nullptr && *end == '\0' && errno == 0 &&
                        std::isfinite(v) && (inclusive ? v >= lowest : v > lowest);
        return ok ? "" : "expected " + text + ", got '" + value + "'";
      },
      text);
}
}  // namespace detail

/// A finite number > 0.
inline const CLI::Validator kPositive = detail::number_above(0, false, "a number > 0");
/// A finite number >= 0.
inline const CLI::Validator kNonNegative = detail::number_above(0, true, "a number >= 0");

/// A finite number in [0, 1].
inline const CLI::Validator kProbability(
    [](std::string& value) -> std::string {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(value.c_str(), &end);
      const bool ok =
          !value.empty() && end != nullptr && *end == '\0' && errno == 0 && v >= 0.0 && v <= 1.0;
      return ok ? "" : "expected a probability 0 .. 1, got '" + value + "'";
    },
    "a probability 0 .. 1");

/// A seed: decimal digits only, at most 2^64 - 1.
inline const CLI::Validator kSeed(
    [](std::string& value) -> std::string {
      const std::string bad = "expected a seed 0 .. 18446744073709551615, got '" + value + "'";
      if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos) return bad;
      errno = 0;
      std::strtoull(value.c_str(), nullptr, 10);
      return errno == ERANGE ? bad : "";
    },
    "SEED");

}  // namespace ilpo::cli
