#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace s2sim::eval {

// Progress of a long job on stderr: on a terminal a bar redrawn in place at most 10 times a
// second ("eval navmini [=====>    ] 1234/12146  523/s  ETA 0:21"); otherwise a plain line at every
// tenth of the work, so logs and CI stay short. Thread-safe.
class ProgressMeter {
 public:
  enum class Style { kBar, kLines, kNone };
  // kAuto picks kBar when stderr is a terminal and kLines otherwise.
  static Style automatic();

  ProgressMeter(std::string label, std::size_t total, Style style, std::FILE* out = stderr);
  ~ProgressMeter();

  void advance(std::size_t done = 1);
  // Ends the bar line; prints the final count.
  void finish();

 private:
  void draw(bool final);

  std::string label_;
  std::size_t total_;
  Style style_;
  std::FILE* out_;
  std::mutex mutex_;
  std::size_t done_ = 0;
  std::size_t next_line_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// What `--progress` asks for; kAuto: a bar on a terminal, lines otherwise.
enum class ProgressDisplay { kAuto, kBar, kLines, kNone };
ProgressMeter::Style progress_style(ProgressDisplay display);
// The value of `--progress` (auto, bar, lines, none); throws InputError otherwise.
ProgressDisplay progress_display_option(const std::string& text);

}  // namespace s2sim::eval
