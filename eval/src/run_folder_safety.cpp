#include "run_folder_safety.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sys/file.h>
#include <unistd.h>

#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSealPrefix = "{\"check\":\"";
constexpr std::size_t kSha256HexSize = 64;

}  // namespace

bool is_run_folder(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "manifest.json", std::ios::binary);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return false;
  const auto format = j.find("format");
  return format != j.end() && format->is_string() &&
         format->get<std::string>().rfind("s2sim-run/", 0) == 0;
}

void check_run_folder(const std::string& run_dir, bool resume) {
  if (run_dir.empty()) throw InputError("--out: the run folder name is empty");
  std::error_code ec;
  const fs::file_status status = fs::status(run_dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) throw InputError(run_dir + ": exists and is not a folder (--out)");
  // A folder holding only a lock is one another run has just begun: that run's lock says so.
  bool empty = true;
  for (fs::directory_iterator it(run_dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() != "run.lock") empty = false;
  }
  if (ec) throw InputError(run_dir + ": cannot read the folder (--out): " + ec.message());
  if (empty) return;  // a new run, also with --resume (nothing to resume yet)
  if (!is_run_folder(run_dir)) {
    if (resume) {
      throw InputError(run_dir +
                       ": --resume: no manifest.json written by s2sim eval in this folder");
    }
    // Its files are someone's: a run would overwrite scores.csv, summary.json, ... in it.
    throw InputError(run_dir +
                     ": not empty and not an s2sim run folder (no manifest.json written by "
                     "s2sim eval); choose a new or empty folder for --out");
  }
  if (!resume) {
    throw InputError(run_dir +
                     ": already holds a run; pass --resume to continue it or choose another --out");
  }
}

RunFolderLock::RunFolderLock(const std::string& dir) {
  const std::string path = (fs::path(dir) / "run.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(path + ": cannot open the run folder's lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char buffer[32] = {};
    const ssize_t n = ::pread(fd_, buffer, sizeof buffer - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK) {
      throw InputError(path + ": cannot lock the run folder: " + std::strerror(error));
    }
    std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    throw InputError("run folder " + dir + " is in use by another s2sim (pid " +
                     (pid.empty() ? "unknown" : pid) + ")");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid; a second run then says "pid unknown".
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

std::string sealed_journal_line(const std::string& json) {
  // json is one object, "{...}"; the checksum becomes its first member.
  return std::string(kSealPrefix) + sim::sha256_hex(json) + "\"," + json.substr(1);
}

std::optional<std::string> unsealed_journal_line(const std::string& line) {
  const std::size_t head = kSealPrefix.size() + kSha256HexSize + 2;  // prefix, hash, `",`
  if (line.size() <= head || line.compare(0, kSealPrefix.size(), kSealPrefix) != 0 ||
      line.compare(head - 2, 2, "\",") != 0) {
    return std::nullopt;
  }
  std::string json = "{" + line.substr(head);
  if (sim::sha256_hex(json) != line.substr(kSealPrefix.size(), kSha256HexSize)) return std::nullopt;
  return json;
}

}  // namespace s2sim::eval
