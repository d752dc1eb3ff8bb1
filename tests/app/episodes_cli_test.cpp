// `s2sim scenes episodes` through the real binary, on a one-log split of the grid3 test network.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <s2sim/scenarios/episode_store.h>

#include "cli_run.h"

namespace s2sim {
namespace {

namespace fs = std::filesystem;
using cli_test::run_s2sim;

TEST(ScenesEpisodesCli, WritesTheStoreBesideTheSplitAndRefusesToOverwrite) {
  const fs::path dir =
      fs::temp_directory_path() / ("s2sim-episodes-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.yaml") << "name: tiny\ntarget_scenes: 6\nwarmup_s: 20\nlogs:\n"
                                      "  - map: grid3\n    seeds: [2]\n    duration_s: 40\n";
  const std::string yaml = (dir / "tiny.yaml").string();
  ASSERT_EQ(
      run_s2sim("scenes generate --split " + yaml + " --out " + dir.string() + " -q -j 1", dir)
          .exit_code,
      0);
  const std::string episodes =
      "scenes episodes --split " + yaml + " --data " + dir.string() + " -q";
  const auto first = run_s2sim(episodes + " -j 2", dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string store = (dir / "tiny.episodes.sqlite").string();
  EXPECT_NE(first.out.find(store + ": 6 episodes from 1 logs"), std::string::npos) << first.out;
  EXPECT_EQ(scenarios::EpisodeStore::open(store).size(), 6u);

  const auto again = run_s2sim(episodes, dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find(store + ": an episode store already exists; pass --force to replace it"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(run_s2sim(episodes + " --horizon 4", dir).exit_code, 2);
  const auto missing = run_s2sim("scenes episodes --split " + (dir / "none.sqlite").string(), dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.sqlite: no such scene store"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace s2sim
