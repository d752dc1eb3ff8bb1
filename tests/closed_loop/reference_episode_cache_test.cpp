// The closed-loop reference cache: metrics come back as the computed doubles, the file's name
// says which settings it is for, and a file that is not intact or of another build is not used.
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
