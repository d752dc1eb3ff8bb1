#include "s2sim/scenarios/scene_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <sqlite3.h>
#include <zlib.h>

#include <s2sim/maps/map_name.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

#include "sqlite_file.h"

namespace s2sim::scenarios {
namespace {

// 'S2SS' in SQLite's application_id header field: tells our files from other SQLite files.
constexpr std::int32_t kApplicationId = 0x53325353;
constexpr int kEncodingDeflatedScene = 1;

std::string decompress_bytes(const void* data, std::size_t size, std::size_t raw_size,
                             const std::string& context) {
  if (raw_size > (std::size_t{1} << 30)) throw InputError(context + ": implausible scene size");
  std::string out(raw_size, '\0');
  uLongf out_size = static_cast<uLongf>(raw_size);
  const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &out_size,
                            static_cast<const Bytef*>(data), static_cast<uLong>(size));
  if (rc != Z_OK || out_size != raw_size) {
    throw InputError(context + ": damaged scene data (decompression failed)");
  }
  return out;
}

constexpr const char* kSummaryColumns =
    "token, log_name, map_name, t0_us, ego_vehicle_id, driving_command, ego_speed_mps, "
    "num_objects, content_hash";
constexpr const char* kStoreOrder = " ORDER BY log_name, t0_us, token";

SceneSummary read_summary(Statement& st, const std::string& path) {
  SceneSummary s;
  s.token = st.text(0);
  s.log_name = st.text(1);
  s.map_name = st.text(2);
  if (!maps::is_valid_map_name(s.map_name)) {
    throw InputError(path + ": scene " + s.token + ": map_name: \"" + s.map_name +
                     "\" is not a map name (" + maps::kMapNameRule + ")");
  }
  s.t0_us = st.integer(3);
  s.ego_vehicle_id = st.text(4);
  const auto command = parse_driving_command(st.text(5));
  if (!command) throw InputError(path + ": scene " + s.token + ": bad driving_command column");
  s.driving_command = *command;
  s.ego_speed_mps = st.real(6);
  s.num_objects = static_cast<int>(st.integer(7));
  s.content_hash = st.text(8);
  return s;
}

}  // namespace

std::string split_content_hash(const std::vector<TokenAndHash>& scenes) {
  sim::Sha256 h;
  h.update("s2sim.split.v" + std::to_string(kSceneStoreSchemaVersion) + "\n");
  for (const auto& s : scenes) {
    h.update(s.token);
    h.update(" ");
    h.update(s.content_hash);
    h.update("\n");
  }
  return h.finish_hex();
}

// ---------------------------------------------------------------------------------------------
// Reading

struct SceneStore::Impl {
  std::string path;
  sqlite3* db = nullptr;
  StoreMetadata metadata;
  ~Impl() {
    if (db) sqlite3_close(db);
  }
};

SceneStore::SceneStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneStore::SceneStore(SceneStore&&) noexcept = default;
SceneStore& SceneStore::operator=(SceneStore&&) noexcept = default;
SceneStore::~SceneStore() = default;

SceneStore SceneStore::open(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": no such scene store (generate it with `s2sim scenes generate`)");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  if (sqlite3_open_v2(path.c_str(), &impl->db, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    throw InputError(path + ": cannot open: " + sqlite3_errmsg(impl->db));
  }
  sqlite3* db = impl->db;
  std::int64_t application_id = 0, user_version = 0;
  try {
    application_id = pragma_int(db, "PRAGMA application_id", path);
    user_version = pragma_int(db, "PRAGMA user_version", path);
  } catch (const InputError&) {
    throw InputError(path + ": not a scene store (not an SQLite database, or damaged)");
  }
  if (application_id != kApplicationId) {
    throw InputError(path + ": an SQLite file, but not an s2sim scene store");
  }
  if (user_version > kSceneStoreSchemaVersion) {
    throw InputError(path + ": scene store schema version " + std::to_string(user_version) +
                     " is newer than this s2sim supports (" +
                     std::to_string(kSceneStoreSchemaVersion) + "); use a newer s2sim");
  }
  if (user_version < 1) throw InputError(path + ": scene store without a schema version");

  const std::map<std::string, std::string> meta = read_meta(db, path, "scene store");
  const auto get = [&](const char* key) {
    const auto it = meta.find(key);
    if (it == meta.end())
      throw InputError(path + ": damaged scene store: meta key " + key + " is missing");
    return it->second;
  };
  StoreMetadata& m = impl->metadata;
  m.schema_version = static_cast<int>(user_version);
  if (get("schema_version") != std::to_string(user_version)) {
    throw InputError(path + ": damaged scene store: schema_version in meta disagrees with header");
  }
  m.split_name = get("split_name");
  m.split_hash = get("split_hash");
  m.definition_hash = get("definition_hash");
  m.s2sim_version = get("s2sim_version");
  m.sumo_version = get("sumo_version");
  if (const auto it = meta.find("generation_counts"); it != meta.end()) {
    m.generation_counts = it->second;
  }
  try {
    m.scene_count = static_cast<std::size_t>(std::stoull(get("scene_count")));
  } catch (const std::logic_error&) {
    throw InputError(path + ": damaged scene store: scene_count is not a number");
  }
  Statement count(db, "SELECT count(*) FROM scenes", path);
  count.step();
  if (static_cast<std::size_t>(count.integer(0)) != m.scene_count) {
    throw InputError(path + ": damaged scene store: meta says " + std::to_string(m.scene_count) +
                     " scenes, the table holds " + std::to_string(count.integer(0)));
  }
  return SceneStore(std::move(impl));
}

const std::string& SceneStore::path() const {
  return impl_->path;
}
const StoreMetadata& SceneStore::metadata() const {
  return impl_->metadata;
}
std::size_t SceneStore::size() const {
  return impl_->metadata.scene_count;
}

std::vector<SceneSummary> SceneStore::list() const {
  const std::string sql = std::string("SELECT ") + kSummaryColumns + " FROM scenes" + kStoreOrder;
  Statement st(impl_->db, sql.c_str(), impl_->path);
  std::vector<SceneSummary> out;
  while (st.step()) out.push_back(read_summary(st, impl_->path));
  return out;
}

bool SceneStore::contains(std::string_view token) const {
  Statement st(impl_->db, "SELECT 1 FROM scenes WHERE token = ?1", impl_->path);
  st.bind(1, token);
  return st.step();
}

std::string SceneStore::load_encoded(std::string_view token) const {
  const std::string context = impl_->path + ": scene " + std::string(token);
  std::string compressed;
  std::int64_t raw_size = 0, encoding = 0;
  std::string expected_hash;
  {
    Statement st(impl_->db,
                 "SELECT encoding, raw_size, content_hash, data FROM scenes WHERE token = ?1",
                 impl_->path);
    st.bind(1, token);
    if (!st.step()) throw InputError(impl_->path + ": no scene with token " + std::string(token));
    encoding = st.integer(0);
    raw_size = st.integer(1);
    expected_hash = st.text(2);
    const void* blob = sqlite3_column_blob(st.get(), 3);
    compressed.assign(static_cast<const char*>(blob),
                      static_cast<std::size_t>(sqlite3_column_bytes(st.get(), 3)));
  }
  if (encoding != kEncodingDeflatedScene) {
    throw InputError(context + ": unknown scene encoding " + std::to_string(encoding));
  }
  if (raw_size < 0) throw InputError(context + ": damaged row (negative size)");
  std::string raw = decompress_bytes(compressed.data(), compressed.size(),
                                     static_cast<std::size_t>(raw_size), context);
  if (sim::sha256_hex(raw) != expected_hash) {
    throw InputError(context + ": damaged scene (content hash mismatch)");
  }
  return raw;
}

Scene SceneStore::load(std::string_view token) const {
  const std::string context = impl_->path + ": scene " + std::string(token);
  Scene scene = decode_scene(load_encoded(token), context);
  if (scene.token != token) throw InputError(context + ": row holds scene " + scene.token);
  return scene;
}

void SceneStore::verify() const {
  std::vector<TokenAndHash> hashes;
  for (const SceneSummary& s : list()) {
    load(s.token);
    hashes.push_back({s.token, s.content_hash});
  }
  if (split_content_hash(hashes) != impl_->metadata.split_hash) {
    throw InputError(impl_->path + ": split hash mismatch (the file was modified)");
  }
}

void SceneStore::verify_split_hash() const {
  std::vector<TokenAndHash> hashes;
  for (const SceneSummary& s : list()) hashes.push_back({s.token, s.content_hash});
  const std::string actual = split_content_hash(hashes);
  if (actual != impl_->metadata.split_hash) {
    throw InputError(impl_->path +
                     ": the store was modified after it was written (its scenes hash to " + actual +
                     ", its metadata says " + impl_->metadata.split_hash + ")");
  }
}

// ---------------------------------------------------------------------------------------------
// Writing

struct SceneStoreWriter::Impl {
  std::string path;
  std::string tmp_path;
  StoreMetadata metadata;
  sqlite3* db = nullptr;
  std::size_t count = 0;
  bool committed = false;

  void close() {
    if (db) sqlite3_close(db);
    db = nullptr;
  }
  ~Impl() {
    close();
    if (!committed) {
      std::error_code ec;
      std::filesystem::remove(tmp_path, ec);
      std::filesystem::remove(tmp_path + "-journal", ec);
    }
  }
};

SceneStoreWriter::SceneStoreWriter(std::string path, StoreMetadata metadata)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = std::move(path);
  impl_->tmp_path = impl_->path + ".tmp";
  impl_->metadata = std::move(metadata);
  const std::filesystem::path target(impl_->path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  std::error_code ec;
  std::filesystem::remove(impl_->tmp_path, ec);  // left over from an interrupted run
  if (sqlite3_open_v2(impl_->tmp_path.c_str(), &impl_->db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    throw std::runtime_error(impl_->tmp_path + ": cannot create: " + sqlite3_errmsg(impl_->db));
  }
  const std::string& p = impl_->tmp_path;
  exec(impl_->db, "PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;", p);
  exec(impl_->db, ("PRAGMA application_id = " + std::to_string(kApplicationId)).c_str(), p);
  exec(impl_->db, ("PRAGMA user_version = " + std::to_string(kSceneStoreSchemaVersion)).c_str(), p);
  exec(impl_->db,
       "CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);"
       "CREATE TABLE scenes ("
       "  token TEXT PRIMARY KEY NOT NULL,"
       "  log_name TEXT NOT NULL,"
       "  map_name TEXT NOT NULL,"
       "  t0_us INTEGER NOT NULL,"
       "  ego_vehicle_id TEXT NOT NULL,"
       "  driving_command TEXT NOT NULL,"
       "  ego_speed_mps REAL NOT NULL,"
       "  num_objects INTEGER NOT NULL,"
       "  content_hash TEXT NOT NULL,"
       "  encoding INTEGER NOT NULL,"
       "  raw_size INTEGER NOT NULL,"
       "  data BLOB NOT NULL);"
       "BEGIN;",
       p);
}

SceneStoreWriter::~SceneStoreWriter() = default;

void SceneStoreWriter::add(const Scene& scene) {
  add_encoded(scene, encode_scene(scene));
}

void SceneStoreWriter::add_encoded(const Scene& scene, std::string_view encoded) {
  validate_scene(scene, impl_->path);
  Statement st(impl_->db,
               "INSERT INTO scenes (token, log_name, map_name, t0_us, ego_vehicle_id, "
               "driving_command, ego_speed_mps, num_objects, content_hash, encoding, raw_size, "
               "data) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)",
               impl_->tmp_path);
  st.bind(1, scene.token);
  st.bind(2, scene.log_name);
  st.bind(3, scene.map_name);
  st.bind(4, std::int64_t{scene.t0_us});
  st.bind(5, scene.ego_vehicle_id);
  st.bind(6, driving_command_name(scene.driving_command));
  st.bind(7, scene.ego[kCurrentSample].vx);
  st.bind(8, static_cast<std::int64_t>(scene.objects.size()));
  st.bind(9, sim::sha256_hex(encoded));
  st.bind(10, std::int64_t{kEncodingDeflatedScene});
  st.bind(11, static_cast<std::int64_t>(encoded.size()));
  st.bind_blob(12, deflate_bytes(encoded));
  if (sqlite3_step(st.get()) != SQLITE_DONE) {
    const int code = sqlite3_extended_errcode(impl_->db);
    if (code == SQLITE_CONSTRAINT_PRIMARYKEY) {
      throw InputError(impl_->path + ": two scenes with token " + scene.token);
    }
    throw std::runtime_error(impl_->tmp_path + ": insert failed: " + sqlite3_errmsg(impl_->db));
  }
  ++impl_->count;
}

std::size_t SceneStoreWriter::size() const {
  return impl_->count;
}

std::string SceneStoreWriter::commit() {
  const std::string& p = impl_->tmp_path;
  std::vector<TokenAndHash> hashes;
  {
    const std::string sql = std::string("SELECT token, content_hash FROM scenes") + kStoreOrder;
    Statement st(impl_->db, sql.c_str(), p);
    while (st.step()) hashes.push_back({st.text(0), st.text(1)});
  }
  StoreMetadata& m = impl_->metadata;
  m.schema_version = kSceneStoreSchemaVersion;
  m.scene_count = hashes.size();
  m.split_hash = split_content_hash(hashes);
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"schema_version", std::to_string(m.schema_version)},
      {"split_name", m.split_name},
      {"split_hash", m.split_hash},
      {"scene_count", std::to_string(m.scene_count)},
      {"definition_hash", m.definition_hash},
      {"s2sim_version", m.s2sim_version},
      {"sumo_version", m.sumo_version},
      {"generation_counts", m.generation_counts}};
  for (const auto& [key, value] : rows) {
    Statement st(impl_->db, "INSERT INTO meta (key, value) VALUES (?1, ?2)", p);
    st.bind(1, key);
    st.bind(2, value);
    st.step();
  }
  exec(impl_->db, "CREATE INDEX scenes_in_order ON scenes (log_name, t0_us, token); COMMIT;", p);
  impl_->close();
  std::error_code ec;
  std::filesystem::rename(impl_->tmp_path, impl_->path, ec);
  if (ec) throw std::runtime_error(impl_->path + ": rename failed: " + ec.message());
  impl_->committed = true;
  return m.split_hash;
}

std::string import_scene(const std::string& store_path, const Scene& scene) {
  validate_scene(scene, store_path);
  const SceneStore store = SceneStore::open(store_path);
  StoreMetadata metadata = store.metadata();
  SceneStoreWriter writer(store_path, metadata);
  for (const SceneSummary& s : store.list()) {
    if (s.token == scene.token) continue;
    const std::string encoded = store.load_encoded(s.token);
    writer.add_encoded(decode_scene(encoded, store_path + ": scene " + s.token), encoded);
  }
  writer.add(scene);
  return writer.commit();
}

}  // namespace s2sim::scenarios
