#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <s2sim/scenarios/episode_store.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;

// The test scene's log stretched to 100 samples (t0 + 8.4 s): objects keep moving at their
// last velocity, and one off-grid value shows that any double round-trips.
EpisodeLog long_episode() {
  EpisodeLog e = episode_log_of_scene(testing::make_scene(3));
  const std::size_t n = 100;
  while (e.ego.size() < n) {
    EgoSample s = e.ego.back();
    s.x += 0.5;
    e.ego.push_back(s);
  }
  for (EpisodeObjectTrack& t : e.objects) t.samples.resize(n, t.samples.back());
  for (EpisodeTrafficLightTrack& t : e.traffic_lights) t.red.resize(n, 1);
  e.ego[80].vy = 0.1 + 0.2;  // not on the 0.1 mm/s grid
  return e;
}

EpisodeStoreMetadata metadata() {
  EpisodeStoreMetadata m;
  m.split_name = "tiny";
  m.split_hash = std::string(64, 'a');
  m.horizon_s = 15.0;
  m.s2sim_version = "test";
  m.sumo_version = "SUMO 1.15.0";
  return m;
}

TEST(EpisodeStore, CodecRoundTripsEveryValue) {
  const EpisodeLog e = long_episode();
  EXPECT_NEAR(e.horizon_s(), 8.4, 1e-12);
  const std::string bytes = encode_episode_log(e);
  EXPECT_EQ(decode_episode_log(bytes, "test"), e);
  EXPECT_EQ(bytes.substr(0, 4), "S2EP");
  try {
    decode_episode_log(bytes.substr(0, bytes.size() - 3), "x.episodes.sqlite: episode t");
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(
        std::string(err.what()).rfind("x.episodes.sqlite: episode t: corrupt episode data", 0), 0u)
        << err.what();
  }
  EXPECT_THROW(decode_episode_log(bytes + "x", "test"), InputError);
}

TEST(EpisodeStore, WritesAndLoadsByToken) {
  testing::TempDir dir;
  const std::string path = dir.file("tiny.episodes.sqlite");
  const EpisodeLog a = long_episode();
  EpisodeLog b = episode_log_of_scene(testing::make_scene(4));
  {
    EpisodeStoreWriter writer(path, metadata());
    writer.add_encoded(a.scene_token, a.horizon_s(), encode_episode_log(a));
    writer.add_encoded(b.scene_token, b.horizon_s(), encode_episode_log(b));
    EXPECT_FALSE(fs::exists(path));  // only the .tmp until commit
    EXPECT_THROW(writer.add_encoded(b.scene_token, b.horizon_s(), encode_episode_log(b)),
                 InputError);
    EXPECT_GT(writer.commit(), 0u);
  }
  const EpisodeStore store = EpisodeStore::open(path);
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.metadata().split_name, "tiny");
  EXPECT_EQ(store.metadata().horizon_s, 15.0);
  EXPECT_EQ(store.metadata().split_hash, std::string(64, 'a'));
  EXPECT_EQ(store.load(a.scene_token), a);
  EXPECT_EQ(store.load(b.scene_token), b);
  EXPECT_TRUE(store.contains(b.scene_token));
  EXPECT_FALSE(store.contains("0000000000000000"));
  try {
    store.load("0000000000000000");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (path + ": no episode log for scene 0000000000000000").c_str());
  }
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  store.check_split_hash(std::string(64, 'a'), "tiny.sqlite");
  try {
    store.check_split_hash(std::string(64, 'b'), "tiny.sqlite");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 (path + ": episode logs of another version of the split (split hash "
                         "aaaaaaaaaaaaaaaa..., tiny.sqlite has bbbbbbbbbbbbbbbb...): cut them "
                         "again with `s2sim scenes episodes --force`")
                     .c_str());
  }
}

TEST(EpisodeStore, MissingForeignAndCorruptFilesAreNamed) {
  testing::TempDir dir;
  const auto error_of = [](const std::string& path) {
    try {
      EpisodeStore::open(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(dir.file("none.episodes.sqlite")),
            dir.file("none.episodes.sqlite") +
                ": no episode store (make one with `s2sim scenes episodes`)");
  std::ofstream(dir.file("text.sqlite")) << "not a database, just text that is long enough";
  EXPECT_EQ(error_of(dir.file("text.sqlite"))
                .rfind(dir.file("text.sqlite") + ": not an s2sim episode store", 0),
            0u);
  // A scene store (or any other SQLite file) is foreign.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(dir.file("other.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA application_id = 1395807059; CREATE TABLE t (x);", nullptr, nullptr,
               nullptr);
  sqlite3_close(db);
  EXPECT_EQ(error_of(dir.file("other.sqlite")),
            dir.file("other.sqlite") + ": not an s2sim episode store (wrong application id)");
  // A damaged blob fails at load, naming the file and the scene.
  const std::string path = dir.file("damaged.episodes.sqlite");
  const EpisodeLog a = long_episode();
  {
    EpisodeStoreWriter writer(path, metadata());
    writer.add_encoded(a.scene_token, a.horizon_s(), encode_episode_log(a));
    writer.commit();
  }
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "UPDATE episodes SET data = x'0102030405'", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  const EpisodeStore store = EpisodeStore::open(path);
  try {
    store.load(a.scene_token);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (path + ": episode " + a.scene_token +
                            ": damaged episode data (decompression failed)")
                               .c_str());
  }
}

TEST(EpisodeStore, DefaultFileSitsBesideTheSceneStore) {
  EXPECT_EQ(default_episode_store_file("/data/navtest.sqlite"), "/data/navtest.episodes.sqlite");
  EXPECT_EQ(default_episode_store_file("navmini.sqlite"), "navmini.episodes.sqlite");
}

}  // namespace
}  // namespace s2sim::scenarios
