#include "s2sim/scenarios/episode_store.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include <sqlite3.h>
#include <zlib.h>

#include <s2sim/sim/input_error.h>

#include "sqlite_file.h"

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;

// 'S2SE' in SQLite's application_id: tells episode stores from scene stores ('S2SS').
constexpr std::int32_t kApplicationId = 0x53325345;
constexpr int kEncodingDeflated = 1;

std::string inflate(const void* data, std::size_t size, std::int64_t raw_size,
                    const std::string& context) {
  if (raw_size < 0 || raw_size > (std::int64_t{1} << 30)) {
    throw InputError(context + ": implausible episode size");
  }
  std::string out(static_cast<std::size_t>(raw_size), '\0');
  uLongf out_size = static_cast<uLongf>(raw_size);
  const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &out_size,
                            static_cast<const Bytef*>(data), static_cast<uLong>(size));
  if (rc != Z_OK || out_size != static_cast<uLongf>(raw_size)) {
    throw InputError(context + ": damaged episode data (decompression failed)");
  }
  return out;
}

std::string format_seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", s);
  return buffer;
}

}  // namespace

std::string default_episode_store_file(const std::string& scene_store_file) {
  fs::path p(scene_store_file);
  const std::string stem = p.extension() == ".sqlite" ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + ".episodes.sqlite")).string();
}

// ---------------------------------------------------------------------------------------------
// Reading

struct EpisodeStore::Impl {
  std::string path;
  sqlite3* db = nullptr;
  std::mutex mutex;
  EpisodeStoreMetadata metadata;
  ~Impl() {
    if (db) sqlite3_close(db);
  }
};

EpisodeStore::EpisodeStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EpisodeStore::EpisodeStore(EpisodeStore&&) noexcept = default;
EpisodeStore& EpisodeStore::operator=(EpisodeStore&&) noexcept = default;
EpisodeStore::~EpisodeStore() = default;

EpisodeStore EpisodeStore::open(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw InputError(path + ": no episode store (make one with `s2sim scenes episodes`)");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  if (sqlite3_open_v2(path.c_str(), &impl->db, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    throw InputError(path + ": cannot open the episode store");
  }
  const auto not_ours = [&](const std::string& why) {
    return InputError(path + ": not an s2sim episode store (" + why + ")");
  };
  std::int64_t application_id = 0, user_version = 0;
  try {
    application_id = pragma_int(impl->db, "PRAGMA application_id", path);
    user_version = pragma_int(impl->db, "PRAGMA user_version", path);
  } catch (const InputError&) {
    throw not_ours("not an SQLite database");
  }
  if (application_id != kApplicationId) throw not_ours("wrong application id");
  if (user_version > kEpisodeStoreSchemaVersion) {
    throw InputError(path + ": episode store schema " + std::to_string(user_version) +
                     " is newer than this s2sim's (" + std::to_string(kEpisodeStoreSchemaVersion) +
                     ")");
  }
  const std::map<std::string, std::string> meta = read_meta(impl->db, path, "episode store");
  const auto get = [&](const std::string& key) {
    const auto it = meta.find(key);
    if (it == meta.end()) {
      throw InputError(path + ": damaged episode store: meta key " + key + " is missing");
    }
    return it->second;
  };
  EpisodeStoreMetadata& m = impl->metadata;
  m.schema_version = static_cast<int>(user_version);
  m.split_name = get("split_name");
  m.split_hash = get("split_hash");
  m.s2sim_version = get("s2sim_version");
  m.sumo_version = get("sumo_version");
  try {
    m.horizon_s = std::stod(get("horizon_s"));
    m.episode_count = static_cast<std::size_t>(std::stoull(get("episode_count")));
  } catch (const std::logic_error&) {
    throw InputError(path + ": damaged episode store: horizon_s or episode_count is not a number");
  }
  Statement count(impl->db, "SELECT COUNT(*) FROM episodes", path);
  count.step();
  if (static_cast<std::size_t>(count.integer(0)) != m.episode_count) {
    throw InputError(path + ": damaged episode store: meta says " +
                     std::to_string(m.episode_count) + " episodes, the table holds " +
                     std::to_string(count.integer(0)));
  }
  return EpisodeStore(std::move(impl));
}

const std::string& EpisodeStore::path() const {
  return impl_->path;
}

const EpisodeStoreMetadata& EpisodeStore::metadata() const {
  return impl_->metadata;
}

std::size_t EpisodeStore::size() const {
  return impl_->metadata.episode_count;
}

std::vector<std::string> EpisodeStore::tokens() const {
  const std::lock_guard lock(impl_->mutex);
  std::vector<std::string> out;
  Statement st(impl_->db, "SELECT token FROM episodes ORDER BY token", impl_->path);
  while (st.step()) out.push_back(st.text(0));
  return out;
}

bool EpisodeStore::contains(std::string_view token) const {
  const std::lock_guard lock(impl_->mutex);
  Statement st(impl_->db, "SELECT 1 FROM episodes WHERE token = ?1", impl_->path);
  st.bind(1, token);
  return st.step();
}

EpisodeLog EpisodeStore::load(std::string_view token) const {
  const std::string context = impl_->path + ": episode " + std::string(token);
  std::string compressed;
  std::int64_t raw_size = 0, encoding = 0;
  {
    const std::lock_guard lock(impl_->mutex);
    Statement st(impl_->db, "SELECT raw_size, encoding, data FROM episodes WHERE token = ?1",
                 impl_->path);
    st.bind(1, token);
    if (!st.step()) {
      throw InputError(impl_->path + ": no episode log for scene " + std::string(token));
    }
    raw_size = st.integer(0);
    encoding = st.integer(1);
    std::size_t size = 0;
    const void* data = st.blob(2, size);
    compressed.assign(static_cast<const char*>(data), size);
  }
  if (encoding != kEncodingDeflated) throw InputError(context + ": unknown encoding");
  EpisodeLog e =
      decode_episode_log(inflate(compressed.data(), compressed.size(), raw_size, context), context);
  if (e.scene_token != token) throw InputError(context + ": holds scene " + e.scene_token);
  return e;
}

void EpisodeStore::check_split_hash(const std::string& split_hash,
                                    const std::string& scene_store_path) const {
  if (impl_->metadata.split_hash == split_hash) return;
  throw InputError(impl_->path + ": episode logs of another version of the split (split hash " +
                   impl_->metadata.split_hash.substr(0, 16) + "..., " + scene_store_path + " has " +
                   split_hash.substr(0, 16) +
                   "...): cut them again with `s2sim scenes episodes --force`");
}

// ---------------------------------------------------------------------------------------------
// Writing

struct EpisodeStoreWriter::Impl {
  std::string path;
  std::string tmp;
  sqlite3* db = nullptr;
  EpisodeStoreMetadata metadata;
  std::size_t count = 0;
  bool committed = false;
  ~Impl() {
    if (db) sqlite3_close(db);
    if (!committed) {
      std::error_code ec;
      fs::remove(tmp, ec);
    }
  }
};

EpisodeStoreWriter::EpisodeStoreWriter(std::string path, EpisodeStoreMetadata metadata)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = std::move(path);
  impl_->tmp = impl_->path + ".tmp";
  impl_->metadata = std::move(metadata);
  std::error_code ec;
  fs::remove(impl_->tmp, ec);
  if (sqlite3_open(impl_->tmp.c_str(), &impl_->db) != SQLITE_OK) {
    throw InputError(impl_->tmp + ": cannot create the episode store");
  }
  const std::string& p = impl_->tmp;
  exec(impl_->db,
       "PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;"
       "CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);"
       "CREATE TABLE episodes (token TEXT PRIMARY KEY NOT NULL, horizon_s REAL NOT NULL, "
       "raw_size INTEGER NOT NULL, encoding INTEGER NOT NULL, data BLOB NOT NULL);"
       "BEGIN;",
       p);
  exec(impl_->db,
       ("PRAGMA application_id = " + std::to_string(kApplicationId) +
        "; PRAGMA user_version = " + std::to_string(kEpisodeStoreSchemaVersion) + ";")
           .c_str(),
       p);
}

EpisodeStoreWriter::~EpisodeStoreWriter() = default;

void EpisodeStoreWriter::add_encoded(const std::string& token, double horizon_s,
                                     std::string_view encoded) {
  Statement st(impl_->db,
               "INSERT INTO episodes (token, horizon_s, raw_size, encoding, data) "
               "VALUES (?1, ?2, ?3, ?4, ?5)",
               impl_->tmp);
  st.bind(1, token);
  st.bind(2, horizon_s);
  st.bind(3, static_cast<std::int64_t>(encoded.size()));
  st.bind(4, static_cast<std::int64_t>(kEncodingDeflated));
  st.bind_blob(5, deflate_bytes(encoded));
  try {
    st.step();
  } catch (const InputError&) {
    throw InputError(impl_->path + ": scene " + token + " has two episode logs");
  }
  ++impl_->count;
}

std::size_t EpisodeStoreWriter::size() const {
  return impl_->count;
}

std::uintmax_t EpisodeStoreWriter::commit() {
  EpisodeStoreMetadata& m = impl_->metadata;
  m.episode_count = impl_->count;
  const std::string& p = impl_->tmp;
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"schema_version", std::to_string(m.schema_version)},
           {"split_name", m.split_name},
           {"split_hash", m.split_hash},
           {"horizon_s", format_seconds(m.horizon_s)},
           {"episode_count", std::to_string(m.episode_count)},
           {"s2sim_version", m.s2sim_version},
           {"sumo_version", m.sumo_version}}) {
    Statement st(impl_->db, "INSERT INTO meta (key, value) VALUES (?1, ?2)", p);
    st.bind(1, key);
    st.bind(2, value);
    st.step();
  }
  exec(impl_->db, "COMMIT;", p);
  if (sqlite3_close(impl_->db) != SQLITE_OK) throw InputError(p + ": cannot close");
  impl_->db = nullptr;
  fs::rename(impl_->tmp, impl_->path);
  impl_->committed = true;
  return fs::file_size(impl_->path);
}

}  // namespace s2sim::scenarios
