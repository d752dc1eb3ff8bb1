#pragma once
// Range checks for numeric and text options, as CLI11 validators: CLI11 turns a failed check into
// "<option>: <message>" and main() into exit code 2. CLI11's own CLI::Range lets NaN through (no
// comparison with NaN is true) and unsigned targets wrap "-1" to 2^64-1, hence these.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace s2sim::app {

// A finite number in [min, max] (rejects nan, inf and overflowing literals such as 1e400).
CLI::Validator finite_in(double min, double max);

// A whole number in [min, max], written in decimal without a sign when min >= 0.
CLI::Validator whole_in(std::int64_t min, std::int64_t max);

// A non-negative whole number that fits 64 bits unsigned (for seeds).
CLI::Validator unsigned_64();

// Text without control characters (a newline in a key=value would be a second entry to a reader
// of the manifest or the policy's own config).
CLI::Validator printable_text();

}  // namespace s2sim::app
