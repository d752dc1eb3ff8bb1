#pragma once
// What keeps `s2sim eval --out DIR` from destroying anything that is not its own: which folders a
// run may write into, the lock that keeps two runs out of one folder, and the checksummed journal
// lines --resume trusts (docs/formats.md, "Run folders").

#include <optional>
#include <string>

namespace s2sim::eval {

// Throws InputError unless `run_dir` may hold this run: a new or empty folder, or (with
// `resume`) an s2sim run folder. An existing run folder without `resume` is refused as before
// ("already holds a run"); a non-empty folder without an s2sim manifest is always refused.
void check_run_folder(const std::string& run_dir, bool resume);

// True when `dir`/manifest.json is a JSON object whose "format" is s2sim's run format.
bool is_run_folder(const std::string& dir);

// An exclusive, non-blocking flock on `<dir>/run.lock`, held while the object lives; the file
// holds the owner's pid. Throws InputError "run folder X is in use by another s2sim (pid N)".
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A journal line: `{"check":"<sha256 of JSON>",` followed by JSON without its opening brace, so
// the line is still one JSON object for other readers.
std::string sealed_journal_line(const std::string& json);
// The JSON a sealed line carries, or nullopt when the line is not sealed or its checksum does not
// match (an edited or damaged line).
std::optional<std::string> unsealed_journal_line(const std::string& line);

}  // namespace s2sim::eval
