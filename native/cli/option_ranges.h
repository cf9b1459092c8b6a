#pragma once
// Every numeric option states its range and refuses, by name, a value outside it: no silent clamping
// of an overflowing integer, no NaN, no count that would exhaust memory. The text is parsed strictly
// (all of it, no overflow) before CLI11 converts it.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

namespace mmrl::cli {

template <class T>
CLI::Validator in_range(T lo, T hi) {
  static_assert(std::is_arithmetic_v<T>, "numeric options only");
  std::ostringstream desc;
  desc << "in " << +lo << ".." << +hi;
  const std::string range = desc.str();
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const char* s = text.c_str();
        char* end = nullptr;
        errno = 0;
        bool ok = !text.empty() && !std::isspace(static_cast<unsigned char>(text[0]));
        if constexpr (std::is_floating_point_v<T>) {
          const double v = std::strtod(s, &end);
          ok = ok && end == s + text.size() && errno != ERANGE && std::isfinite(v) && v >= lo && v <= hi;
        } else if constexpr (std::is_signed_v<T>) {
          const long long v = std::strtoll(s, &end, 10);
          ok = ok && end == s + text.size() && errno != ERANGE && v >= static_cast<long long>(lo) &&
               v <= static_cast<long long>(hi);
        } else {
          const unsigned long long v = std::strtoull(s, &end, 10);
          ok = ok && text[0] != '-' && end == s + text.size() && errno != ERANGE &&
               v >= static_cast<unsigned long long>(lo) && v <= static_cast<unsigned long long>(hi);
        }
        return ok ? std::string() : "'" + text + "' is not a number " + range;
      },
      range);
}

// Seeds: any 64-bit unsigned number (a negative or overflowing one is refused, not wrapped).
inline CLI::Validator any_seed() { return in_range<uint64_t>(0, std::numeric_limits<uint64_t>::max()); }

}  // namespace mmrl::cli
