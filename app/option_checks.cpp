#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace s2sim::app {
namespace {

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// The whole of `text` as a double (strtod rounds 1e400 to inf, which the caller rejects).
bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace

CLI::Validator finite_in(double min, double max) {
  const std::string range = "[" + number_text(min) + ", " + number_text(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_double(text, v) || !std::isfinite(v) || v < min || v > max) {
          return "expected a finite number in " + range + ", got '" + text + "'";
        }
        return "";
      },
      "FLOAT in " + range, "finite_in");
}

CLI::Validator whole_in(std::int64_t min, std::int64_t max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        std::int64_t v = 0;
        const char* first = text.data();
        const char* last = text.data() + text.size();
        if (first != last && *first == '+') ++first;
        const auto [end, ec] = std::from_chars(first, last, v);
        if (first == last || ec != std::errc() || end != last || v < min || v > max) {
          return "expected a whole number in " + range + ", got '" + text + "'";
        }
        return "";
      },
      "INT in " + range, "whole_in");
}

CLI::Validator unsigned_64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* last = text.data() + text.size();
        const auto [end, ec] = std::from_chars(text.data(), last, v);
        if (text.empty() || ec != std::errc() || end != last) {
          return "expected a whole number in [0, 2^64-1], got '" + text + "'";
        }
        return "";
      },
      "in [0, 2^64-1]", "unsigned_64");
}

CLI::Validator printable_text() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        for (std::size_t i = 0; i < text.size(); ++i) {
          const auto c = static_cast<unsigned char>(text[i]);
          if (c < 0x20 || c == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02x", c);
            return "control character " + std::string(code) + " at position " + std::to_string(i) +
                   " in '" + text.substr(0, i) + "...'";
          }
        }
        return "";
      },
      "PRINTABLE", "printable_text");
}

}  // namespace s2sim::app
