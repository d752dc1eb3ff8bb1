// The PDM-Closed reference cache: stored plans are the planned doubles, the file says what it
// was made for, and a file that is not intact or not for this key is never used.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/maps/sumo_import.h>
#include <s2sim/scoring/reference_cache.h>
#include <s2sim/scoring/scene_scorer.h>

namespace s2sim::scoring {
namespace {

namespace fs = std::filesystem;
using scenarios::kCurrentSample;
using scenarios::kNumSamples;
using scenarios::Scene;

// The ego drives along WJ_0 (y = -1.6) of the signalised T-junction at 10 m/s, behind a car
// 30 m ahead at 6 m/s (so PDM-Closed has something to plan around).
Scene following_scene(const std::string& token) {
  Scene s;
  s.token = token;
  s.log_name = "signalised_t-s1";
  s.map_name = "signalised_t";
  s.ego_vehicle_id = "ego.1";
  s.t0_us = 30'000'000;
  for (int i = 0; i < kNumSamples; ++i) {
    auto& e = s.ego[static_cast<std::size_t>(i)];
    e.x = -60.0 + 10.0 * (i - kCurrentSample) * 0.1;
    e.y = -1.6;
    e.vx = 10.0;
  }
  scenarios::ObjectTrack lead{"lead", scenarios::ObjectType::kVehicle, 4.5, 1.9, 1.5, {}};
  for (int i = 0; i < kNumSamples; ++i) {
    lead.samples[static_cast<std::size_t>(i)] = {
        true, -30.0 + 6.0 * (i - kCurrentSample) * 0.1, -1.6, 0.0, 6.0, 0.0};
  }
  s.objects.push_back(lead);
  s.route_roadblock_ids = {"WJ", ":J_0", "JE"};
  return s;
}

class ReferenceCacheTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map_ = new maps::Map(maps::import_sumo_network(std::string(S2SIM_SOURCE_DIR) +
                                                   "/tests/data/maps/signalised_t.net.xml"));
  }
  static void TearDownTestSuite() { delete map_; }
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("s2sim_reference_cache_" + std::to_string(::getpid())))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ReferenceKey key(ScorerVersion version = ScorerVersion::kNavsimV1) const {
    return reference_key("ab12", {{"signalised_t", map_}}, version);
  }
  static maps::Map* map_;
  std::string dir_;
};
maps::Map* ReferenceCacheTest::map_ = nullptr;

bool same_bits(const std::vector<sim::Pose2>& a, const std::vector<sim::Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].heading != b[i].heading) return false;
  }
  return true;
}

TEST_F(ReferenceCacheTest, AWarmPreparationScoresExactlyAsAColdOne) {
  const Scene scene = following_scene("00000000000000a1");
  const PreparedScene planned = prepare_scene(scene, *map_, ScorerVersion::kNavsimV1);
  ASSERT_EQ(planned.context.pdm_closed_trajectory.size(), 51u);
  {
    ReferenceCache cold(dir_, key());
    EXPECT_EQ(cold.stored(), 0u);
    const PreparedScene p = cold.prepare(scene, *map_);
    EXPECT_TRUE(same_bits(p.context.pdm_closed_trajectory, planned.context.pdm_closed_trajectory));
    EXPECT_EQ(cold.planned(), 1u);
    cold.save();
    EXPECT_EQ(fs::path(cold.file()).filename(), "ab12-v1.s2ref");
  }
  ReferenceCache warm(dir_, key());
  EXPECT_TRUE(warm.warning().empty()) << warm.warning();
  EXPECT_EQ(warm.stored(), 1u);
  const PreparedScene p = warm.prepare(scene, *map_);
  EXPECT_EQ(warm.planned(), 0u);
  EXPECT_TRUE(p.pdm_closed.proposal_scores.empty());  // not planned
  EXPECT_TRUE(same_bits(p.context.pdm_closed_trajectory, planned.context.pdm_closed_trajectory));
  // A submission scores the same against either reference, to the last bit.
  const RelativeTrajectory straight{0.5,
                                    {{5, 0, 0},
                                     {10, 0, 0},
                                     {15, 0, 0},
                                     {20, 0, 0},
                                     {25, 0, 0},
                                     {30, 0, 0},
                                     {35, 0, 0},
                                     {40, 0, 0}}};
  const auto score = [&](const PreparedScene& prepared) {
    return SceneScorer(prepared.context, ScorerVersion::kNavsimV1, prepared.drivable_map)
        .score(straight)
        .final;
  };
  const SubScores a = score(planned), b = score(p);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.ego_progress, b.ego_progress);
  EXPECT_GT(a.ego_progress, 0.0);
}

TEST_F(ReferenceCacheTest, AFileForAnotherKeyOrNotIntactIsReplanned) {
  const Scene scene = following_scene("00000000000000a1");
  {
    ReferenceCache cache(dir_, key());
    cache.prepare(scene, *map_);
    cache.save();
  }
  // Another map hash: same file name, other key text.
  ReferenceKey other = key();
  other.map_hashes["signalised_t"] = std::string(64, '0');
  {
    ReferenceCache cache(dir_, other);
    EXPECT_EQ(cache.stored(), 0u);
    EXPECT_EQ(cache.warning(), cache.file() +
                                   ": the reference cache was made for other maps, scorer or "
                                   "s2sim build; planning again");
    cache.prepare(scene, *map_);
    EXPECT_EQ(cache.planned(), 1u);
  }
  // v2 plans by other rules: a file of its own.
  EXPECT_EQ(fs::path(ReferenceCache(dir_, key(ScorerVersion::kNavsimV2)).file()).filename(),
            "ab12-v2.s2ref");
  // One flipped byte.
  const std::string file = ReferenceCache(dir_, key()).file();
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_TRUE(deserialize_references(bytes).ok);
  bytes[bytes.size() - 9] ^= 0x10;
  EXPECT_FALSE(deserialize_references(bytes).ok);
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes; }
  ReferenceCache corrupt(dir_, key());
  EXPECT_EQ(corrupt.stored(), 0u);
  EXPECT_EQ(corrupt.warning(),
            file + ": the reference cache is corrupt or of another format; planning again");
}

TEST(ReferenceFile, RoundTripsAndRefusesDamage) {
  std::map<std::string, std::vector<sim::Pose2>, std::less<>> t;
  t["b"] = {{1.0, 2.0, 0.1}, {1.5, 2.0, -0.3}};
  t["a"] = {{0.1 + 0.2, -7.25, 3.0}};
  const std::string bytes = serialize_references("key text", t);
  const ReadReferences read = deserialize_references(bytes);
  ASSERT_TRUE(read.ok);
  EXPECT_EQ(read.key_text, "key text");
  ASSERT_EQ(read.trajectories.size(), 2u);
  EXPECT_EQ(read.trajectories.at("a")[0].x, 0.1 + 0.2);
  EXPECT_EQ(read.trajectories.at("b")[1].heading, -0.3);
  EXPECT_FALSE(deserialize_references(bytes.substr(0, bytes.size() - 1)).ok);
  EXPECT_FALSE(deserialize_references(bytes + "x").ok);
  EXPECT_FALSE(deserialize_references("").ok);
  std::string other_version = bytes;
  other_version[8] = 9;
  EXPECT_FALSE(deserialize_references(other_version).ok);
  // The key text names the build and every map.
  ReferenceKey k;
  k.split_hash = "f00d";
  k.map_hashes = {{"m2", "22"}, {"m1", "11"}};
  const std::string text = reference_key_text(k);
  EXPECT_NE(text.find(" scorer v1 split f00d map m1 11 map m2 22"), std::string::npos) << text;
}

}  // namespace
}  // namespace s2sim::scoring
