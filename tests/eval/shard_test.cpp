// Which scenes a shard gets (`eval --shard I/N`): whole driven sequences, round-robin in order of
// their first scene, so that NAVSIM v2's EC pairs never straddle two shards.

#include <gtest/gtest.h>

#include <s2sim/eval/shard.h>
#include <s2sim/sim/input_error.h>

namespace {

using s2sim::eval::Shard;

s2sim::scenarios::SceneSummary scene(const char* token, const char* log, const char* ego) {
  s2sim::scenarios::SceneSummary s;
  s.token = token;
  s.log_name = log;
  s.ego_vehicle_id = ego;
  return s;
}

// Store order (log, t0): two egos of log A interleave, then log B, whose ego id repeats A's.
const std::vector<s2sim::scenarios::SceneSummary> kScenes = {
    scene("a1", "A", "e1"), scene("a2", "A", "e2"), scene("a3", "A", "e1"), scene("a4", "A", "e2"),
    scene("b1", "B", "e1"), scene("b2", "B", "e1"), scene("b3", "B", "e7")};

TEST(Shard, WholeSequencesGoRoundRobinInOrderOfTheirFirstScene) {
  // Sequences: (A,e1)=0, (A,e2)=1, (B,e1)=2, (B,e7)=3.
  EXPECT_EQ(s2sim::eval::shard_assignment(kScenes, 2),
            (std::vector<std::size_t>{0, 1, 0, 1, 0, 0, 1}));
  EXPECT_EQ(s2sim::eval::shard_assignment(kScenes, 3),
            (std::vector<std::size_t>{0, 1, 0, 1, 2, 2, 0}));
  std::vector<std::string> tokens;
  for (const auto& s : s2sim::eval::scenes_of_shard(kScenes, Shard{1, 3})) {
    tokens.push_back(s.token);
  }
  EXPECT_EQ(tokens, (std::vector<std::string>{"a2", "a4"}));
  EXPECT_TRUE(s2sim::eval::scenes_of_shard(kScenes, Shard{4, 5}).empty());
  EXPECT_EQ(s2sim::eval::scenes_of_shard(kScenes, Shard{}).size(), 7u);
}

TEST(Shard, ParsesIOfNAndNamesTheOptionOtherwise) {
  const Shard s = s2sim::eval::parse_shard("2/7");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 7u);
  EXPECT_EQ(s2sim::eval::shard_name(s), "2/7");
  for (const char* bad : {"3/3", "1/0", "-1/2", "1", "1/2/3", " 1/2", "1/100001", "a/b", "/2"}) {
    try {
      s2sim::eval::parse_shard(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const s2sim::InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--shard: expected I/N with 0 <= I < N <= "
                                                   "100000 (shard I of N, counted from 0), got '") +
                                           bad + "'");
    }
  }
}

}  // namespace
