#include "run_journal.h"

#include <fstream>
#include <optional>
#include <stdexcept>

#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "run_folder_safety.h"

namespace s2sim::eval {

Journal::~Journal() {
  if (file_) std::fclose(file_);
}

std::map<std::string, JournalEntry> Journal::load(const SceneRunner& runner) {
  std::map<std::string, JournalEntry> done;
  std::ifstream in(path_);
  if (!in) return done;
  std::string kept;
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const bool unterminated = in.eof();
    if (line.empty()) continue;
    const std::optional<std::string> json = unsealed_journal_line(line);
    const std::string where = path_ + ":" + std::to_string(line_number);
    if (!json) {
      if (unterminated) continue;  // cut off mid-write
      throw InputError(where +
                       ": damaged or edited journal line (checksum mismatch); delete that "
                       "line to plan its scene again, or start a new run");
    }
    nlohmann::json entry = nlohmann::json::parse(*json);
    const JournalKey key = runner.check_journal_entry(entry, where);
    kept += line + "\n";
    if (key.lost) {
      done.erase(key.token);  // run again; its new line comes later in the journal
      continue;
    }
    done[key.token] = {std::move(entry), where};
  }
  sim::write_file_atomically(path_, kept);
  return done;
}

void Journal::open_for_append() {
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_) throw std::runtime_error(path_ + ": cannot open the journal for writing");
}

void Journal::append(const nlohmann::ordered_json& entry) {
  const std::string line = sealed_journal_line(entry.dump()) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

}  // namespace s2sim::eval
