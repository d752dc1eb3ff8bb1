// The CLI against a careless or hostile user (issue 16, "Bad input and safety"): -o on devices,
// links and its own input; results lost on a full standard output; option ranges; `rescore` with
// incomplete trajectories or into its own run; raw library errors turned into exit 2 naming the
// file. The real binary on a four-scene split generated in SetUpTestSuite (about a second).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using s2sim::cli_test::CommandResult;
using s2sim::cli_test::read_text;

const char* kCase =
    R"({"initial": {"x": 0, "y": 0, "heading": 0, "vx": 5, "vy": 0, "ax": 0, "ay": 0},)"
    R"( "poses": [[2.5, 0, 0], [5, 0, 0]], "interval": 0.5})";

const fs::path kScoringCase =
    fs::path(S2SIM_SHARED_DIR) / "reference/vectors/scoring_cases/008_nc_static_cone_half.json";

class CliSafety : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("s2sim-cli-safety-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "mini.yaml") << "name: mini\ntarget_scenes: 4\nwarmup_s: 20\n"
                                          "burst_scenes: 2\nlogs:\n  - map: grid3\n"
                                          "    seeds: [7]\n    duration_s: 30\n";
    std::ofstream(*dir_ / "case.json") << kCase;
    generate_ = new CommandResult(run("scenes generate --split " + (*dir_ / "mini.yaml").string() +
                                      " --jobs 1 --out " + dir_->string() + " --quiet"));
    eval_ =
        new CommandResult(run("eval --split " + store() +
                              " --policy constant_velocity --progress none --out " + run_dir()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete generate_;
    delete eval_;
    delete dir_;
  }
  void SetUp() override {
    ASSERT_EQ(generate_->exit_code, 0) << generate_->err;
    ASSERT_EQ(eval_->exit_code, 0) << eval_->err;
  }
  static CommandResult run(const std::string& args) {
    return s2sim::cli_test::run_s2sim(args, *dir_,
                                      "S2SIM_ROOT=" + std::string(S2SIM_SOURCE_DIR) +
                                          " S2SIM_CACHE_DIR=" + (*dir_ / "cache").string());
  }
  // `args` with standard output on /dev/full (through sh, as a user's redirection).
  static CommandResult run_to_full(const std::string& args) {
    const fs::path err = *dir_ / "full-stderr.txt";
    const int status =
        std::system(("S2SIM_ROOT=" + std::string(S2SIM_SOURCE_DIR) + " " +
                     s2sim::cli_test::s2sim_binary() + " " + args + " >/dev/full 2>" + err.string())
                        .c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = read_text(err);
    return r;
  }
  static std::string store() { return (*dir_ / "mini.sqlite").string(); }
  static std::string run_dir() { return (*dir_ / "run").string(); }
  static std::string first_token() {
    const json t = json::parse(read_text(fs::path(run_dir()) / "trajectories.json"));
    return t["trajectories"][0]["token"].get<std::string>();
  }
  static std::string copy_run(const std::string& name) {
    const fs::path copy = *dir_ / name;
    fs::remove_all(copy);
    fs::copy(run_dir(), copy, fs::copy_options::recursive);
    fs::remove(copy / "run.lock");
    return copy.string();
  }
  static fs::path* dir_;
  static CommandResult* generate_;
  static CommandResult* eval_;
};
fs::path* CliSafety::dir_ = nullptr;
CommandResult* CliSafety::generate_ = nullptr;
CommandResult* CliSafety::eval_ = nullptr;

// --- -o FILE (item 1) ---

TEST_F(CliSafety, OutputToDevNullLeavesTheDevice) {
  const CommandResult r = run("simulate -i " + (*dir_ / "case.json").string() + " -o /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(CliSafety, OutputToASymlinkWritesItsTarget) {
  fs::create_symlink("scores-target.json", *dir_ / "scores-link.json");
  const CommandResult r =
      run("score --case " + kScoringCase.string() + " -o " + (*dir_ / "scores-link.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(*dir_ / "scores-link.json"));
  const json out = json::parse(read_text(*dir_ / "scores-target.json"));
  EXPECT_TRUE(out.contains("score")) << out.dump();
}

TEST_F(CliSafety, OutputToAFifoIsReadByAThread) {
  const fs::path fifo = *dir_ / "export.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  const CommandResult r =
      run("scenes export " + store() + " " + first_token() + " --json -o " + fifo.string());
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(received)["token"], first_token());
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
}

TEST_F(CliSafety, OutputThatIsTheInputIsRefusedAndTheInputKept) {
  const std::string input = (*dir_ / "case.json").string();
  const CommandResult r = run("simulate -i " + input + " -o " + input);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: --output " + input + ": is the same file as --input " + input +
                       " (writing it would destroy the input)\n");
  EXPECT_EQ(read_text(input), kCase);

  const std::string before = read_text(store());
  const CommandResult e =
      run("scenes export-case " + store() + " " + first_token() + " -o " + store());
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.err.find("is the same file as split store " + store()), std::string::npos) << e.err;
  EXPECT_EQ(read_text(store()), before);
}

// --- standard output on a full disk (item 7) ---

TEST_F(CliSafety, AFullStandardOutputIsExitOne) {
  const std::string token = first_token();
  for (const std::string& args :
       {"simulate -i " + (*dir_ / "case.json").string(), "score --case " + kScoringCase.string(),
        "scenes export " + store() + " " + token + " --json", "scenes list " + store(),
        "scenes export-case " + store() + " " + token,
        "map info " + std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/straight.net.xml"}) {
    const CommandResult r = run_to_full(args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err, "s2sim: cannot write to standard output: No space left on device\n") << args;
  }
}

// --- option ranges (item 9) ---

TEST_F(CliSafety, UnknownSubcommandsAreNamed) {
  CommandResult r = run("bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: unknown subcommand 'bogus' (see s2sim --help)\n");
  r = run("scenes bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: unknown subcommand 'bogus' (see s2sim scenes --help)\n");
}

TEST_F(CliSafety, EvalOptionsOutOfRangeAreRefusedNamingTheOption) {
  const std::string eval = "eval --split " + store() +
                           " --policy constant_velocity --progress "
                           "none --out " +
                           (*dir_ / "never").string() + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"--plan-timeout inf", "--plan-timeout: expected a finite number in [0, 604800], got 'inf'"},
      {"--plan-timeout nan", "--plan-timeout: expected a finite number in [0, 604800], got 'nan'"},
      {"--plan-timeout 1e400",
       "--plan-timeout: expected a finite number in [0, 604800], got '1e400'"},
      {"--plan-timeout -1", "--plan-timeout: expected a finite number in [0, 604800], got '-1'"},
      {"--limit -1", "--limit: expected a whole number in [1, 9223372036854775807], got '-1'"},
      {"--limit 0", "--limit: expected a whole number in [1, 9223372036854775807], got '0'"},
      {"--seed -1", "--seed: expected a whole number in [0, 2^64-1], got '-1'"},
      {"--jobs -3", "--jobs: expected a whole number in [0, 4096], got '-3'"},
      {"--batch-wait-ms nan", "--batch-wait-ms: expected a finite number in [0, 10000], got 'nan'"},
      {"--trajectory-sampling 300x0.01",
       "s2sim: error: --trajectory-sampling 300x0.01: 300 poses, expected 1..256 (a policy's "
       "trajectory buffer holds 256 poses)"},
      {"--trajectory-sampling 8xinf",
       "s2sim: error: --trajectory-sampling 8xinf: the interval must be between 0.001 and 60 "
       "seconds"},
      {"--policy-config \"$(printf 'speed=1\\nextra=2')\"",
       "--policy-config: control character 0x0a at position 7 in 'speed=1...'"},
  };
  for (const auto& [option, message] : cases) {
    const CommandResult r = run(eval + option);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), message) << option;
  }
  EXPECT_FALSE(fs::exists(*dir_ / "never"));
  const CommandResult remote =
      run("eval --split " + store() +
          " --policy remote:unix:/nonexistent --trajectory-sampling 81x0.1");
  EXPECT_EQ(remote.exit_code, 2);
  EXPECT_NE(remote.err.find("81 poses, expected 1..80 (the remote-policy protocol carries at most "
                            "80 poses)"),
            std::string::npos)
      << remote.err;
}

TEST_F(CliSafety, OtherNumericOptionsRefuseNonsense) {
  const std::string net = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/straight.net.xml";
  const std::pair<std::string, std::string> cases[] = {
      {"rescore " + run_dir() + " --scorer navsim-v2 --jobs -1",
       "--jobs: expected a whole number in [0, 4096], got '-1'"},
      {"scenes generate --split " + (*dir_ / "mini.yaml").string() + " --jobs -2",
       "--jobs: expected a whole number in [0, 4096], got '-2'"},
      {"map check " + net + " --step nan",
       "--step: expected a finite number in [0.05, 100], got 'nan'"},
      {"map check " + net + " --worst -1",
       "--worst: expected a whole number in [0, 1000000], got '-1'"},
      {"map query " + net + " nan 0", "x: expected a finite number in [-1e+09, 1e+09], got 'nan'"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), message) << args;
  }
}

// --- rescore (item 8) ---

TEST_F(CliSafety, RescoreRefusesTrajectoriesMissingScenesOrNamingUnknownOnes) {
  const std::string missing = copy_run("missing");
  json t = json::parse(read_text(fs::path(missing) / "trajectories.json"));
  const std::string dropped = t["trajectories"][0]["token"];
  t["trajectories"].erase(0);
  std::ofstream(fs::path(missing) / "trajectories.json") << t.dump();
  CommandResult r = run("rescore " + missing + " --scorer navsim-v2 --progress none");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: " + missing + "/trajectories.json: no trajectory for scene " +
                       dropped + " of the run (4 scenes in scores.csv, 3 in trajectories.json)\n");
  EXPECT_FALSE(fs::exists(fs::path(missing) / "rescore-navsim-v2"));

  const std::string unknown = copy_run("unknown");
  t = json::parse(read_text(fs::path(unknown) / "trajectories.json"));
  json extra = t["trajectories"][0];
  extra["token"] = "0123456789abcdef";
  t["trajectories"].push_back(extra);
  std::ofstream(fs::path(unknown) / "trajectories.json") << t.dump();
  r = run("rescore " + unknown + " --scorer navsim-v2 --progress none");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: " + unknown +
                       "/trajectories.json: scene 0123456789abcdef is not a scene of the run (4 "
                       "scenes in scores.csv, 5 in trajectories.json)\n");
}

TEST_F(CliSafety, RescoreIntoTheRunFolderItselfIsRefused) {
  const std::string scores = read_text(fs::path(run_dir()) / "scores.csv");
  for (const std::string& out : {run_dir(), run_dir() + "/", run_dir() + "/."}) {
    const CommandResult r = run("rescore " + run_dir() + " --scorer navsim-v2 --out " + out);
    EXPECT_EQ(r.exit_code, 2) << out;
    EXPECT_NE(r.err.find("--out " + out + ": is the run folder " + run_dir() + " itself"),
              std::string::npos)
        << r.err;
  }
  // Another run folder is refused too: its scores.csv is its own manifest's.
  const std::string other = copy_run("other");
  const CommandResult r = run("rescore " + run_dir() + " --scorer navsim-v2 --out " + other);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a run folder (it has a manifest.json)"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(fs::path(run_dir()) / "scores.csv"), scores);
  // The default folder works.
  const CommandResult ok = run("rescore " + run_dir() + " --scorer navsim-v2 --progress none");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(fs::path(run_dir()) / "rescore-navsim-v2" / "scores.csv"));
}

// --- raw library errors (item 11) ---

TEST_F(CliSafety, AManifestThatIsAnArrayIsExitTwoNamingTheFile) {
  const std::string bad = copy_run("array-manifest");
  std::ofstream(fs::path(bad) / "manifest.json") << "[]";
  const std::string manifest = bad + "/manifest.json";
  for (const std::string& args : {"report " + bad + " --out " + (*dir_ / "report").string(),
                                  "rescore " + bad + " --scorer navsim-v2"}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, "s2sim: error: " + manifest + ": expected an object, got array\n") << args;
  }
  const CommandResult resume =
      run("eval --split " + store() +
          " --policy constant_velocity --progress none --resume --out " + bad);
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_NE(resume.err.find(bad), std::string::npos) << resume.err;
  EXPECT_EQ(resume.err.find("type_error"), std::string::npos) << resume.err;
}

TEST_F(CliSafety, MapRenderWithoutAnImageExtensionIsRefusedBeforeLoading) {
  const CommandResult r =
      run("map render " + std::string(S2SIM_SOURCE_DIR) +
          "/tests/data/maps/straight.net.xml --out " + (*dir_ / "noext").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: --out " + (*dir_ / "noext").string() +
                       ": unknown image format, use .png or .jpg\n");
  EXPECT_FALSE(fs::exists(*dir_ / "noext"));
}

TEST_F(CliSafety, AnUnreadableDataFolderIsNamed) {
  // Root reads any folder, so a link loop stands in for "cannot be searched" (the same
  // std::filesystem_error, ELOOP instead of EACCES).
  fs::create_symlink("data-loop", *dir_ / "data-loop");
  const std::string data = (*dir_ / "data-loop").string();
  for (const std::string& args : {"scenes list mini --data " + data,
                                  "eval --split mini --policy constant_velocity --data " + data,
                                  "score --split mini --token x --data " + data}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, "s2sim: error: --data " + data +
                         ": cannot read the folder (Too many levels of symbolic links)\n")
        << args;
  }
}

}  // namespace
