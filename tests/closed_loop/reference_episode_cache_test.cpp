// The closed-loop reference cache: metrics come back as the computed doubles, the file's name
// says which settings it is for, a file that is not intact or of another build is not used, and
// a killed run keeps what it drove.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <unistd.h>

#include <s2sim/closed_loop/reference_episode_cache.h>

namespace s2sim::closed_loop {
namespace {

namespace fs = std::filesystem;

scoring::ProposalMetrics metrics(double progress_m) {
  scoring::ProposalMetrics m;
  m.no_at_fault_collisions = 0.5;
  m.time_to_collision_within_bound = 0.0;
  m.history_comfort = 0.0;
  m.progress_raw_m = progress_m;
  return m;
}

ReferenceEpisodeKey key() {
  ReferenceEpisodeKey k;
  k.split_hash = "ab12";
  k.map_hashes = {{"grid3", "ff00"}};
  k.agents = AgentsMode::kIdm;
  k.horizon_s = 15.0;
  k.replan_period_s = 0.5;
  return k;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("s2sim-clref-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(ReferenceEpisodeCache, StoresTheDoublesAndReadsThemBack) {
  const TempDir dir;
  const double progress_m = 123.456789012345678;  // not a short decimal
  {
    ReferenceEpisodeCache cache(dir.path.string(), key());
    EXPECT_EQ(cache.stored(), 0u);
    EXPECT_FALSE(cache.find("t1"));
    cache.insert("t1", metrics(progress_m));
    cache.insert("t0", metrics(1.0));
    cache.insert("t1", metrics(99.0));  // the first stays
    EXPECT_EQ(cache.computed(), 2u);
    cache.save();
  }
  ReferenceEpisodeCache again(dir.path.string(), key());
  EXPECT_TRUE(again.warning().empty()) << again.warning();
  EXPECT_EQ(again.stored(), 2u);
  const auto m = again.find("t1");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->progress_raw_m, progress_m);
  EXPECT_EQ(m->no_at_fault_collisions, 0.5);
  EXPECT_EQ(m->time_to_collision_within_bound, 0.0);
  EXPECT_EQ(m->history_comfort, 0.0);
  EXPECT_EQ(m->drivable_area_compliance, 1.0);
  // Nothing new: the file is not written again.
  const auto written = fs::last_write_time(again.file());
  again.save();
  EXPECT_EQ(fs::last_write_time(again.file()), written);
}

// A run killed before its end (no save()) keeps the reference episodes of every full batch of
// `save_every`, and the next run adds to them.
TEST(ReferenceEpisodeCache, AKilledRunKeepsAllButItsLastBatch) {
  const TempDir dir;
  {
    ReferenceEpisodeCache cache(dir.path.string(), key(), 4);
    for (int i = 0; i < 10; ++i) cache.insert("t" + std::to_string(i), metrics(i + 0.25));
    cache.insert("t3", metrics(99.0));  // not new: does not count
  }                                     // no save(): the process "dies" here
  {
    ReferenceEpisodeCache cache(dir.path.string(), key(), 4);
    EXPECT_TRUE(cache.warning().empty()) << cache.warning();
    ASSERT_EQ(cache.stored(), 8u);  // t0..t7; t8 and t9 were after the last batch
    EXPECT_EQ(cache.find("t7")->progress_raw_m, 7.25);
    EXPECT_EQ(cache.find("t3")->progress_raw_m, 3.25);
    EXPECT_FALSE(cache.find("t8"));
    cache.insert("t8", metrics(8.25));
    cache.insert("t9", metrics(9.25));
    cache.save();
  }
  ReferenceEpisodeCache cache(dir.path.string(), key());
  EXPECT_EQ(cache.stored(), 10u);
  EXPECT_EQ(cache.find("t9")->progress_raw_m, 9.25);
}

// Saved in batches or once at the end, the file has the same bytes.
TEST(ReferenceEpisodeCache, BatchSavesEndInTheSameFile) {
  std::string bytes[2];
  for (int batched = 0; batched < 2; ++batched) {
    const TempDir dir;
    ReferenceEpisodeCache cache(dir.path.string(), key(), batched ? 3 : 1000);
    for (int i = 9; i >= 0; --i) cache.insert("t" + std::to_string(i), metrics(i));
    cache.save();
    std::ifstream in(cache.file(), std::ios::binary);
    bytes[batched].assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_FALSE(bytes[0].empty());
  EXPECT_EQ(bytes[0], bytes[1]);
}

TEST(ReferenceEpisodeCache, OtherSettingsAreAnotherFile) {
  const TempDir dir;
  const std::string base = ReferenceEpisodeCache(dir.path.string(), key()).file();
  EXPECT_EQ(fs::path(base).filename().string().rfind("ab12-closed-loop-idm-", 0), 0u) << base;
  EXPECT_EQ(fs::path(base).extension(), ".s2clref");
  for (int change = 0; change < 6; ++change) {
    ReferenceEpisodeKey k = key();
    if (change == 0) k.agents = AgentsMode::kLog;
    if (change == 1) k.horizon_s = 10.0;
    if (change == 2) k.replan_period_s = 0.1;
    if (change == 3) k.episodes = "store ab12 horizon 15";
    if (change == 4) k.map_hashes["grid3"] = "ff01";
    if (change == 5) k.sumo_version = "1.15.0";
    EXPECT_NE(ReferenceEpisodeCache(dir.path.string(), k).file(), base) << change;
    EXPECT_NE(reference_episode_key_text(k), reference_episode_key_text(key())) << change;
  }
}

TEST(ReferenceEpisodeCache, ADamagedOrForeignFileIsNotUsed) {
  const TempDir dir;
  std::string file;
  {
    ReferenceEpisodeCache cache(dir.path.string(), key());
    cache.insert("t1", metrics(5.0));
    cache.save();
    file = cache.file();
  }
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // One flipped bit.
  std::string damaged = bytes;
  damaged[damaged.size() - 3] ^= 0x10;
  std::ofstream(file, std::ios::binary) << damaged;
  {
    ReferenceEpisodeCache cache(dir.path.string(), key());
    EXPECT_EQ(cache.stored(), 0u);
    EXPECT_NE(cache.warning().find(file + ": the reference cache is corrupt"), std::string::npos)
        << cache.warning();
  }
  // Intact, but of another build (the key text differs, the settings not).
  std::ofstream(file, std::ios::binary) << serialize_reference_episodes(
      "s2sim-closed-loop-reference/1 s2sim 0.0.1 0123456789ab", {{"t1", metrics(5.0)}});
  {
    ReferenceEpisodeCache cache(dir.path.string(), key());
    EXPECT_EQ(cache.stored(), 0u);
    EXPECT_NE(cache.warning().find("made by another s2sim build"), std::string::npos);
  }
  // A non-finite metric is not one the cache wrote.
  EXPECT_FALSE(deserialize_reference_episodes(
                   serialize_reference_episodes("k", {{"t", metrics(std::nan(""))}}))
                   .ok);
  EXPECT_TRUE(
      deserialize_reference_episodes(serialize_reference_episodes("k", {{"t", metrics(1)}})).ok);
}

}  // namespace
}  // namespace s2sim::closed_loop
