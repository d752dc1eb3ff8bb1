#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace s2sim::replay {

// A number with fixed decimals through printf, which gives the same bytes on every glibc machine;
// NaN is "-", and a value that rounds to zero is never "-0.00" ("+0.00" with `sign`).
inline std::string fixed_decimals(double value, int decimals, bool sign = false) {
  if (std::isnan(value)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", decimals, value);
  std::string s(buf);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s = sign ? "+" + s.substr(1) : s.substr(1);
  }
  return s;
}

}  // namespace s2sim::replay
