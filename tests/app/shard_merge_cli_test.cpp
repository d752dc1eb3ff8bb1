// `s2sim eval --shard I/N` + `s2sim merge`, and `mpirun -np 2 s2sim eval --mpi`: the merged run
// folder holds the bytes of the unsharded run (scores.csv, trajectories.json, summary.json but
// its timing, manifest.json but its "run" part), also for navsim-v2 whose extended comfort pairs
// consecutive scenes, and with the parts' aux/ files; merge refuses parts of other runs and
// repeated or missing shards, naming the part folder; scripts/slurm_eval.sh with a stand-in sbatch.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Result = s2sim::cli_test::CommandResult;
using s2sim::cli_test::read_text;

class ShardMergeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("s2sim-shard-merge-cli-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "tiny.yaml")
        << "name: tiny\ntarget_scenes: 12\nwarmup_s: 20\nburst_scenes: 2\n"
           "logs:\n  - map: grid3\n    seeds: \"1-2\"\n"
           "    duration_s: 60\n";
    generate_ = new Result(run("scenes generate --split " + (*dir_ / "tiny.yaml").string() +
                               " --jobs 2 --out " + dir_->string() + " --quiet"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete generate_;
    delete dir_;
  }
  static std::string environment() {
    return "S2SIM_ROOT=" + std::string(S2SIM_SOURCE_DIR) +
           " S2SIM_CACHE_DIR=" + (*dir_ / "cache").string();
  }
  static Result run(const std::string& args) {
    return s2sim::cli_test::run_s2sim(args, *dir_, environment());
  }
  static std::string store() { return (*dir_ / "tiny.sqlite").string(); }
  static fs::path folder(const std::string& name) { return *dir_ / name; }
  // `eval` of constant velocity into `name` with `extra` options (--shard, --scorer, --limit).
  static Result eval(const std::string& name, const std::string& extra) {
    return run("eval --split " + store() + " --policy constant_velocity --jobs 2 --progress none " +
               "--out " + folder(name).string() + " " + extra);
  }
  // Shards 0..n-1 of `extra`'s run into <name>-<i>of<n>, then merged into <name>-merged<n>.
  static Result shard_and_merge(const std::string& name, std::size_t n, const std::string& extra) {
    std::string parts;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string part = name + "-" + std::to_string(i) + "of" + std::to_string(n);
      const Result r =
          eval(part, extra + " --shard " + std::to_string(i) + "/" + std::to_string(n));
      EXPECT_EQ(r.exit_code, 0) << part << ": " << r.out << r.err;
      parts += " " + folder(part).string();
    }
    return run("merge" + parts + " --out " + folder(name + "-merged" + std::to_string(n)).string());
  }
  static fs::path* dir_;
  static Result* generate_;
};
fs::path* ShardMergeCli::dir_ = nullptr;
Result* ShardMergeCli::generate_ = nullptr;

json read_json(const fs::path& p) {
  return json::parse(read_text(p));
}

// Everything a run makes deterministic must be equal; timing and the "run" part may differ.
void expect_same_run(const fs::path& single, const fs::path& merged) {
  for (const char* f : {"scores.csv", "trajectories.json"}) {
    const std::string expected = read_text(single / f);
    EXPECT_FALSE(expected.empty()) << f;
    EXPECT_EQ(expected, read_text(merged / f)) << f << " of " << merged;
  }
  json a = read_json(single / "summary.json"), b = read_json(merged / "summary.json");
  EXPECT_EQ(a["timing"].size(), b["timing"].size());
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a.dump(2), b.dump(2)) << merged;
  json ma = read_json(single / "manifest.json"), mb = read_json(merged / "manifest.json");
  EXPECT_FALSE(mb.contains("shard"));
  ma.erase("run");
  mb.erase("run");
  EXPECT_EQ(ma.dump(2), mb.dump(2)) << merged;
}

std::size_t score_rows(const fs::path& run) {
  const std::string csv = read_text(run / "scores.csv");
  return static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 2;  // header, avg
}

TEST_F(ShardMergeCli, MergedShardsAreTheUnshardedRunForOneTwoAndThreeShards) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  ASSERT_EQ(eval("v1", "").exit_code, 0);
  ASSERT_EQ(score_rows(folder("v1")), 12u);
  for (std::size_t n : {1, 2, 3}) {
    const Result merged = shard_and_merge("v1", n, "");
    ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
    EXPECT_NE(merged.out.find("merged " + std::to_string(n) + " parts into run folder: "),
              std::string::npos)
        << merged.out;
    expect_same_run(folder("v1"), folder("v1-merged" + std::to_string(n)));
    EXPECT_EQ(
        read_json(folder("v1-merged" + std::to_string(n)) / "manifest.json")["run"]["merged_from"]
            .size(),
        n);
    // The parts split the 12 scenes without overlap, and each knows its shard.
    std::size_t total = 0;
    std::set<std::string> tokens;
    for (std::size_t i = 0; i < n; ++i) {
      const fs::path part = folder("v1-" + std::to_string(i) + "of" + std::to_string(n));
      const json shard = read_json(part / "manifest.json")["shard"];
      EXPECT_EQ(shard["index"], i);
      EXPECT_EQ(shard["count"], n);
      EXPECT_EQ(shard["scenes"], score_rows(part));
      EXPECT_EQ(read_json(part / "manifest.json")["split"]["scenes"], 12);
      total += score_rows(part);
      const json trajectories = read_json(part / "trajectories.json");
      for (const auto& t : trajectories["trajectories"]) {
        tokens.insert(t["token"].get<std::string>());
      }
    }
    EXPECT_EQ(total, 12u);
    EXPECT_EQ(tokens.size(), 12u);
  }
  // The merged folder is an ordinary run: --resume takes all 12 scenes from the parts' journals
  // and writes the same files again.
  const Result resumed = eval("v1-merged2", "--resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_NE(read_text(folder("v1-merged2") / "run.log").find("12 scenes taken from the journal"),
            std::string::npos);
  expect_same_run(folder("v1"), folder("v1-merged2"));
}

TEST_F(ShardMergeCli, NavsimV2ExtendedComfortIsPairedAsInTheUnshardedRun) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  ASSERT_EQ(eval("v2", "--scorer navsim-v2").exit_code, 0);
  const Result merged = shard_and_merge("v2", 3, "--scorer navsim-v2");
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  expect_same_run(folder("v2"), folder("v2-merged3"));
  // EC was computed for some scene (a pair within a sequence), so the pairing was exercised.
  const json metrics = read_json(folder("v2") / "summary.json")["metrics"];
  EXPECT_TRUE(metrics["two_frame_extended_comfort"].is_number());
}

TEST_F(ShardMergeCli, AnEmptyShardIsAPartAndAPartResumes) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  // Two scenes are at most two driven sequences, so shard 2 of 3 has none.
  ASSERT_EQ(eval("two", "--limit 2").exit_code, 0);
  const Result merged = shard_and_merge("two", 3, "--limit 2");
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  expect_same_run(folder("two"), folder("two-merged3"));
  const fs::path empty = folder("two-2of3");
  EXPECT_EQ(read_json(empty / "manifest.json")["shard"]["scenes"], 0);
  EXPECT_EQ(read_json(empty / "summary.json")["scenes"], 0);
  EXPECT_EQ(score_rows(empty), 0u);

  // A part is a run folder of its own: --resume of a finished part gives the same bytes.
  const std::string before = read_text(folder("two-0of3") / "scores.csv");
  const Result again = eval("two-0of3", "--limit 2 --shard 0/3 --resume");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_text(folder("two-0of3") / "scores.csv"), before);
  // ... and refuses another shard.
  const Result other = eval("two-0of3", "--limit 2 --shard 1/3 --resume");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("shard.index: the run has 0, this command 1"), std::string::npos)
      << other.err;
}

TEST_F(ShardMergeCli, MergeRefusesPartsOfOtherRunsAndRepeatedOrMissingShards) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  for (const char* s : {"0/2", "1/2"}) {
    const std::string name = std::string("r") + s[0];
    ASSERT_EQ(eval(name, std::string("--limit 3 --shard ") + s).exit_code, 0);
  }
  ASSERT_EQ(eval("v2part", "--limit 3 --scorer navsim-v2 --shard 1/2").exit_code, 0);
  ASSERT_EQ(run("eval --split " + store() + " --policy pdm_closed --jobs 2 --progress none " +
                "--limit 3 --shard 1/2 --out " + folder("pdmpart").string())
                .exit_code,
            0);
  ASSERT_EQ(eval("r3", "--limit 3 --shard 1/3").exit_code, 0);
  ASSERT_EQ(eval("whole", "--limit 3").exit_code, 0);
  const std::string r0 = folder("r0").string(), r1 = folder("r1").string();
  const auto merge = [&](const std::string& parts, const std::string& out = "m") {
    return run("merge " + parts + " --out " + folder(out).string());
  };

  Result r = merge(r0 + " " + folder("v2part").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("v2part").string() + ": not a part of the same run as " + r0 +
                       ": scorer.mode: " + r0 + " has \"navsim-v1\", " + folder("v2part").string() +
                       " has \"navsim-v2\""),
            std::string::npos)
      << r.err;

  r = merge(r0 + " " + folder("pdmpart").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("pdmpart").string() + ": not a part of the same run as " + r0 +
                       ": policy.spec: "),
            std::string::npos)
      << r.err;

  // A part made from another version of the split (its hash differs).
  fs::copy(folder("r1"), folder("r1-other-split"), fs::copy_options::recursive);
  json m = read_json(folder("r1-other-split") / "manifest.json");
  m["split"]["hash"] = "0000";
  std::ofstream(folder("r1-other-split") / "manifest.json") << m.dump(2);
  r = merge(r0 + " " + folder("r1-other-split").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("r1-other-split").string() + ": not a part of the same run as " + r0 +
                       ": split.hash: "),
            std::string::npos)
      << r.err;

  r = merge(r0 + " " + r1 + " " + r0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(r0 + ": shard 0/2 is also " + r0 + " (each shard once)"), std::string::npos)
      << r.err;

  r = merge(r1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("merge: shard 0 of 2 missing"), std::string::npos) << r.err;

  r = merge(r0 + " " + folder("r3").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("r3").string() + ": shard 1/3, but " + r0 + " is shard 0/2"),
            std::string::npos)
      << r.err;

  r = merge(r0 + " " + folder("whole").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("whole").string() + ": not a part of a sharded run"),
            std::string::npos)
      << r.err;

  fs::copy(folder("r1"), folder("r1-unfinished"), fs::copy_options::recursive);
  fs::remove(folder("r1-unfinished") / "summary.json");
  r = merge(r0 + " " + folder("r1-unfinished").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("r1-unfinished").string() + ": shard 1/2 is unfinished"),
            std::string::npos)
      << r.err;

  // Merged into another run's folder, or into a part: refused; into its own earlier merge: fine.
  r = merge(r0 + " " + r1, "v2part");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(folder("v2part").string() + ": already holds another run (scorer.mode: "),
            std::string::npos)
      << r.err;
  r = merge(r0 + " " + r1, "r1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(r1 + ": is the part folder of shard 1/2"), std::string::npos) << r.err;
  ASSERT_EQ(merge(r1 + " " + r0, "ok").exit_code, 0);
  r = merge(r0 + " " + r1, "ok");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(folder("whole"), folder("ok"));
  EXPECT_FALSE(fs::exists(folder("m")));

  r = eval("bad-shard", "--shard 2/2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shard: expected I/N with 0 <= I < N <= 100000 (shard I of N, counted "
                       "from 0), got '2/2'"),
            std::string::npos)
      << r.err;
}

TEST_F(ShardMergeCli, MpirunTwoRanksWriteTheUnshardedRun) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "mpirun is not installed (Debian: openmpi-bin)";
  }
  if (run("eval --help").out.find("not in this build: no MPI") != std::string::npos) {
    GTEST_SKIP() << "this s2sim was built without MPI";
  }
  ASSERT_EQ(eval("mpi-single", "--limit 5").exit_code, 0);
  // Root needs OpenMPI's consent; two ranks on a machine with fewer free cores need
  // --oversubscribe. Under ASan the ranks skip the leak check: OpenMPI's components leak at
  // MPI_Finalize and are unloaded before LeakSanitizer runs, so their reports cannot even be
  // attributed (the merge itself is leak-checked by the other tests of this suite).
  const std::string command =
      environment() +
      " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_rmaps_base_oversubscribe=1"
      " ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\""
      " mpirun -np 2 " +
      s2sim::cli_test::s2sim_binary() + " eval --mpi --split " + store() +
      " --policy constant_velocity --limit 5 --jobs 1 --progress none --out " +
      folder("mpi").string() + " >" + (*dir_ / "mpi.out").string() + " 2>" +
      (*dir_ / "mpi.err").string();
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << read_text(*dir_ / "mpi.out") << read_text(*dir_ / "mpi.err");
  EXPECT_NE(read_text(*dir_ / "mpi.out").find("(merged from 2 MPI ranks)"), std::string::npos);
  expect_same_run(folder("mpi-single"), folder("mpi"));
  EXPECT_EQ(read_json(folder("mpi") / "parts" / "1" / "manifest.json")["shard"]["index"], 1);
  EXPECT_EQ(score_rows(folder("mpi") / "parts" / "0") + score_rows(folder("mpi") / "parts" / "1"),
            5u);
}

// A remote Python policy's auxiliary outputs (aux/<token>.json, the BEV PNG) of every part
// reach the merged folder.
TEST_F(ShardMergeCli, AuxiliaryOutputsOfThePartsAreMerged) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  const std::string server =
      "--policy remote --policy-server 'env PYTHONPATH=" + std::string(S2SIM_SOURCE_DIR) +
      "/python:" + std::string(S2SIM_SOURCE_DIR) + "/tests/app " + S2SIM_PYTHON +
      " -m s2sim.serve remote_test_agents:AuxAgent --once'";
  std::string parts;
  for (const char* s : {"0", "1"}) {
    const std::string name = std::string("aux-") + s;
    const Result r = run("eval --split " + store() + " " + server +
                         " --limit 4 --jobs 2 --progress none --shard " + s + "/2 --out " +
                         folder(name).string());
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    parts += " " + folder(name).string();
  }
  const Result merged = run("merge" + parts + " --out " + folder("aux-merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder("aux-merged") / "aux")) {
    const fs::path name = entry.path().filename();
    const fs::path from =
        fs::exists(folder("aux-0") / "aux" / name) ? folder("aux-0") : folder("aux-1");
    EXPECT_EQ(read_text(entry.path()), read_text(from / "aux" / name)) << name;
    ++files;
  }
  EXPECT_EQ(files, 8u);  // 4 scenes, a JSON and a PNG each
}

// scripts/slurm_eval.sh with a stand-in `sbatch` that runs each job at once, array tasks one
// after the other (Slurm would run them in parallel and the merge after them: afterok).
TEST_F(ShardMergeCli, SlurmScriptRunsTheArrayAndTheMerge) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  const fs::path bin = *dir_ / "fake-slurm";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch")
      << "#!/bin/sh\n"
         "array= output= script=\n"
         "for a in \"$@\"; do case \"$a\" in\n"
         "  --array=*) array=${a#--array=} ;; --output=*) output=${a#--output=} ;;\n"
         "  --*) ;; *) script=$a ;; esac; done\n"
         "if [ -n \"$array\" ]; then\n"
         "  i=0; last=${array#0-}\n"
         "  while [ $i -le $last ]; do\n"
         "    SLURM_ARRAY_TASK_ID=$i \"$script\" > \"$(echo \"$output\" | sed \"s/%a/$i/\")\" 2>&1 "
         "|| exit 1\n"
         "    i=$((i + 1)); done\n"
         "else \"$script\" > \"$output\" 2>&1 || exit 1; fi\n"
         "echo 4242\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  ASSERT_EQ(eval("slurm-single", "--limit 5").exit_code, 0);
  const fs::path out = *dir_ / "slurm";
  const std::string command = "PATH=" + bin.string() + ":$PATH " + environment() + " " +
                              std::string(S2SIM_SOURCE_DIR) + "/scripts/slurm_eval.sh --shards 2 " +
                              "--out " + out.string() + " --s2sim " +
                              s2sim::cli_test::s2sim_binary() + " -- --split " + store() +
                              " --policy constant_velocity --limit 5 --jobs 2 --progress none >" +
                              (*dir_ / "slurm.out").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(*dir_ / "slurm.out");
  EXPECT_NE(read_text(*dir_ / "slurm.out").find("eval array 4242 (2 tasks), merge 4242"),
            std::string::npos)
      << read_text(*dir_ / "slurm.out");
  expect_same_run(folder("slurm-single"), out);
  EXPECT_EQ(read_json(out / "parts" / "1" / "manifest.json")["shard"]["count"], 2);
  // A resubmitted task resumes its part instead of refusing the existing folder.
  const std::string rerun = "env " + environment() + " SLURM_ARRAY_TASK_ID=1 " +
                            (out / "parts" / "logs" / "task.sh").string() + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(rerun.c_str()), 0);
  EXPECT_NE(read_text(out / "parts" / "1" / "run.log").find("resuming"), std::string::npos);
}

}  // namespace
