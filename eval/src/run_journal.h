#pragma once
// The per-scene journal of a run folder: one checksummed JSON line per finished scene, appended
// and flushed as it finishes, so a killed run loses at most the scenes in flight.

#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include <s2sim/eval/scene_runner.h>

namespace s2sim::eval {

// A journal entry to resume from, and where it was read (for messages).
struct JournalEntry {
  nlohmann::json entry;
  std::string where;  // "<journal>:<line>"
};

class Journal {
 public:
  explicit Journal(const std::string& path) : path_(path) {}
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Reads what an interrupted run finished, by token (the latest entry of a scene wins); a
  // truncated last line (the kill) is dropped and the file rewritten without it. Scenes lost to
  // an unreachable policy are left to run again. Any other line whose checksum does not match
  // was edited or damaged: the run would trust a result s2sim did not compute, so it stops,
  // naming the line. `runner` checks each entry.
  std::map<std::string, JournalEntry> load(const SceneRunner& runner);

  void open_for_append();
  void append(const nlohmann::ordered_json& entry);  // thread-safe

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace s2sim::eval
