#include "s2sim/eval/progress_meter.h"

#include <algorithm>

#include <unistd.h>

#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

std::string clock_text(double seconds) {
  const long s = std::max(0L, static_cast<long>(seconds + 0.5));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

ProgressMeter::Style ProgressMeter::automatic() {
  return ::isatty(STDERR_FILENO) ? Style::kBar : Style::kLines;
}

ProgressMeter::ProgressMeter(std::string label, std::size_t total, Style style, std::FILE* out)
    : label_(std::move(label)), total_(total), style_(style), out_(out) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
  next_line_ = std::max<std::size_t>(1, total_ / 10);
}

ProgressMeter::~ProgressMeter() {
  finish();
}

void ProgressMeter::advance(std::size_t done) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += done;
  if (style_ == Style::kBar) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ >= std::chrono::milliseconds(100) || done_ == total_) {
      last_draw_ = now;
      draw(false);
    }
  } else if (style_ == Style::kLines && done_ >= next_line_ && done_ < total_) {
    next_line_ += std::max<std::size_t>(1, total_ / 10);
    draw(false);
  }
}

void ProgressMeter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || style_ == Style::kNone) {
    finished_ = true;
    return;
  }
  finished_ = true;
  draw(true);
}

void ProgressMeter::draw(bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - std::min(done_, total_)) / rate : 0.0;
  char counts[128];
  std::snprintf(counts, sizeof(counts), "%zu/%zu  %.1f/s  %s %s", done_, total_, rate,
                final ? "in" : "ETA", clock_text(final ? elapsed : eta).c_str());
  if (style_ == Style::kBar) {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '=');
    if (filled < kWidth)
      bar += '>' + std::string(static_cast<std::size_t>(kWidth - filled - 1), ' ');
    std::fprintf(out_, "\r%s [%s] %s\x1b[K%s", label_.c_str(), bar.c_str(), counts,
                 final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s: %s\n", label_.c_str(), counts);
  }
  std::fflush(out_);
}

ProgressDisplay progress_display_option(const std::string& s) {
  if (s == "auto") return ProgressDisplay::kAuto;
  if (s == "bar") return ProgressDisplay::kBar;
  if (s == "lines") return ProgressDisplay::kLines;
  if (s == "none") return ProgressDisplay::kNone;
  throw InputError("--progress: expected auto, bar, lines or none, got '" + s + "'");
}

ProgressMeter::Style progress_style(ProgressDisplay d) {
  switch (d) {
    case ProgressDisplay::kBar:
      return ProgressMeter::Style::kBar;
    case ProgressDisplay::kLines:
      return ProgressMeter::Style::kLines;
    case ProgressDisplay::kNone:
      return ProgressMeter::Style::kNone;
    case ProgressDisplay::kAuto:
      break;
  }
  return ProgressMeter::automatic();
}

}  // namespace s2sim::eval
