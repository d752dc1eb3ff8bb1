// `s2sim eval` with remote policies as a user runs them: a Python policy server that s2sim starts
// and supervises (the constant-velocity agent of the s2sim package, which must reproduce the
// built-in's scores.csv byte for byte), servers that are SIGKILLed or hang mid-run (restarted,
// the scene retried; a scene that kills the server every time is invalid and the run goes on;
// --resume retries scenes lost to the server), a server that cannot start, and --isolate.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Result = s2sim::cli_test::CommandResult;
using s2sim::cli_test::read_text;

class RemoteEvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("s2sim-remote-eval-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "tiny.yaml")
        << "name: tiny\ntarget_scenes: 8\nwarmup_s: 20\nburst_scenes: 2\n"
           "logs:\n  - map: grid3\n    seeds: \"1\"\n    duration_s: 60\n";
    generate_ = new Result(run("scenes generate --split " + (*dir_ / "tiny.yaml").string() +
                               " --jobs 2 --out " + dir_->string() + " --quiet"));
    builtin_ = new Result(eval("constant_velocity", "builtin"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete generate_;
    delete builtin_;
    delete dir_;
  }
  static Result run(const std::string& args, const std::string& env = "") {
    return s2sim::cli_test::run_s2sim(args, *dir_,
                                      "S2SIM_ROOT=" + std::string(S2SIM_SOURCE_DIR) +
                                          " S2SIM_CACHE_DIR=" + (*dir_ / "cache").string() + " " +
                                          env);
  }
  static Result eval(const std::string& policy, const std::string& run_name,
                     const std::string& extra = "", const std::string& env = "") {
    return run("eval --split " + (*dir_ / "tiny.sqlite").string() + " --policy " + policy +
                   " --out " + (*dir_ / run_name).string() + " --progress none " + extra,
               env);
  }
  // A --policy-server command serving MODULE:CLASS with the package and the test agents.
  static std::string server(const std::string& agent) {
    return "--policy-server 'env PYTHONPATH=" + std::string(S2SIM_SOURCE_DIR) +
           "/python:" + std::string(S2SIM_SOURCE_DIR) + "/tests/app " + S2SIM_PYTHON +
           " -m s2sim.serve " + agent + " --once'";
  }
  static std::string file(const std::string& run_name, const std::string& name) {
    return read_text(*dir_ / run_name / name);
  }
  static json summary(const std::string& run_name) {
    return json::parse(file(run_name, "summary.json"));
  }
  static fs::path* dir_;
  static Result* generate_;
  static Result* builtin_;
};
fs::path* RemoteEvalCli::dir_ = nullptr;
Result* RemoteEvalCli::generate_ = nullptr;
Result* RemoteEvalCli::builtin_ = nullptr;

constexpr const char* kConstantVelocity = "s2sim.examples.constant_velocity:ConstantVelocityAgent";

TEST_F(RemoteEvalCli, PythonConstantVelocityScoresExactlyLikeTheBuiltIn) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->err;
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  for (const char* jobs : {"1", "6"}) {
    const std::string name = std::string("python-j") + jobs;
    const Result r =
        eval("remote", name, server(kConstantVelocity) + " --jobs " + jobs + " --batch-wait-ms 5");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(file(name, "scores.csv"), file("builtin", "scores.csv")) << name;
    EXPECT_EQ(file(name, "trajectories.json"), file("builtin", "trajectories.json")) << name;
    EXPECT_EQ(summary(name)["valid"], summary("builtin")["valid"]);
  }
  const json manifest = json::parse(file("python-j6", "manifest.json"));
  const json& remote = manifest["policy"]["remote"];
  EXPECT_EQ(remote["protocol"], 1);
  EXPECT_EQ(remote["address_kind"], "unix");
  EXPECT_EQ(remote["isolated"], false);
  EXPECT_EQ(remote["max_batch"], 32);
  EXPECT_NE(remote["server_command"].get<std::string>().find("s2sim.serve"), std::string::npos);
  EXPECT_EQ(manifest["policy"]["name"], "constant_velocity");
}

TEST_F(RemoteEvalCli, AServerKilledMidRunIsRestartedAndTheSceneRetried) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const std::string marker = (*dir_ / "killed-once.marker").string();
  const Result r = eval("remote", "killed-once", server("remote_test_agents:KillOnceAgent"),
                        "S2SIM_TEST_MARKER=" + marker);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(marker));  // the server really died once
  EXPECT_EQ(file("killed-once", "scores.csv"), file("builtin", "scores.csv"));
  EXPECT_NE(file("killed-once", "run.log").find("restart"), std::string::npos)
      << file("killed-once", "run.log") << r.err;
}

TEST_F(RemoteEvalCli, AServerThatHangsMissesItsDeadlineAndIsRestarted) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const std::string marker = (*dir_ / "hung-once.marker").string();
  const Result r =
      eval("remote", "hung-once", server("remote_test_agents:HangOnceAgent") + " --plan-timeout 3",
           "S2SIM_TEST_MARKER=" + marker);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(marker));
  EXPECT_EQ(file("hung-once", "scores.csv"), file("builtin", "scores.csv"))
      << file("hung-once", "run.log") << file("hung-once", "summary.json") << r.err;
}

TEST_F(RemoteEvalCli, ASceneThatKillsTheServerTwiceIsInvalidAndResumeRetriesIt) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const json trajectories = json::parse(file("builtin", "trajectories.json"));
  const std::string token = trajectories["trajectories"][2]["token"];
  const std::string agent = server("remote_test_agents:KillOnTokenAgent");
  const Result r = eval("remote", "killer", agent, "S2SIM_TEST_KILL_TOKEN=" + token);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json s = summary("killer");
  EXPECT_EQ(s["invalid"], 1);
  ASSERT_EQ(s["invalid_scenes"].size(), 1u);
  EXPECT_EQ(s["invalid_scenes"][0]["token"], token);
  const std::string reason = s["invalid_scenes"][0]["reason"];
  EXPECT_NE(reason.find("policy server"), std::string::npos) << reason;
  EXPECT_EQ(s["valid"].get<int>() + 1, summary("builtin")["valid"].get<int>());

  // The scene was lost to the server, not answered by the policy: --resume plans it again.
  const Result resumed = eval("remote", "killer", agent + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_EQ(file("killer", "scores.csv"), file("builtin", "scores.csv"));
  EXPECT_EQ(summary("killer")["timing"]["resumed_scenes"],
            summary("builtin")["scenes"].get<int>() - 1);
}

TEST_F(RemoteEvalCli, AServerThatCannotStartStopsTheRunWithItsCommand) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->err;
  const Result r = eval("remote", "no-server", "--policy-server 'exit 3'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("exit 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("status 3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(*dir_ / "no-server" / "scores.csv"));
}

TEST_F(RemoteEvalCli, RemoteOptionsAreCheckedBeforeAnythingRuns) {
  ASSERT_EQ(generate_->exit_code, 0) << generate_->err;
  Result r = eval("constant_velocity", "bad1", "--policy-server 'true'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--policy-server: use it with --policy remote"), std::string::npos) << r.err;
  r = eval("remote", "bad2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give the server's address"), std::string::npos) << r.err;
  r = eval("human", "bad3", "--isolate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("runs in-process only"), std::string::npos) << r.err;
  r = eval("remote:tcp:10.1.2.3:5000", "bad4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--allow-remote"), std::string::npos) << r.err;
}

TEST_F(RemoteEvalCli, AnIsolatedBuiltInScoresExactlyLikeTheInProcessOne) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const Result r = eval("constant_velocity", "isolated", "--isolate --jobs 3");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(file("isolated", "scores.csv"), file("builtin", "scores.csv"));
  const json manifest = json::parse(file("isolated", "manifest.json"));
  EXPECT_EQ(manifest["policy"]["remote"]["isolated"], true);
}

// A plugin that crashes the process on one scene, isolated: only that scene is lost (retried once
// in a fresh child, then invalid), whatever the way of dying, exit(0) included.
TEST_F(RemoteEvalCli, AnIsolatedPluginThatCrashesCostsOnlyItsScene) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const json trajectories = json::parse(file("builtin", "trajectories.json"));
  const std::string token = trajectories["trajectories"][5]["token"];
  const std::string plugin = std::string(S2SIM_TEST_PLUGIN_DIR) + "/libcrashing_policy.so";
  // segv: signal 11, or 6 under AddressSanitizer (abort_on_error), which catches it first.
  const std::pair<const char*, const char*> modes[] = {{"segv", "died (signal "},
                                                       {"abort", "died (signal 6) twice"},
                                                       {"exit0", "exited with status 0 twice"}};
  for (const auto& [mode, reason] : modes) {
    const std::string name = std::string("crash-") + mode;
    const Result r = eval(
        plugin, name,
        "--isolate --policy-config mode=" + std::string(mode) + " --policy-config token=" + token);
    ASSERT_EQ(r.exit_code, 0) << mode << r.out << r.err;
    const json s = summary(name);
    EXPECT_EQ(s["invalid"], 1) << mode;
    ASSERT_EQ(s["invalid_scenes"].size(), 1u) << mode;
    EXPECT_EQ(s["invalid_scenes"][0]["token"], token);
    const std::string why = s["invalid_scenes"][0]["reason"];
    EXPECT_NE(why.find(reason), std::string::npos) << mode << ": " << why;
    EXPECT_NE(why.find("twice while planning this scene"), std::string::npos) << why;
  }
  // In-process, the same plugin takes the whole run down.
  const Result in_process =
      eval(plugin, "crash-in-process", "--policy-config mode=abort --policy-config token=" + token);
  EXPECT_NE(in_process.exit_code, 0);
  EXPECT_FALSE(fs::exists(*dir_ / "crash-in-process" / "scores.csv"));
}

// Auxiliary outputs in a reply reach the run folder (aux/<token>.json and the BEV prediction as a
// PNG) and the replay, which outlines the detected box on its t0 frame.
TEST_F(RemoteEvalCli, AuxiliaryOutputsAreKeptAndDrawnInReplays) {
  ASSERT_EQ(builtin_->exit_code, 0) << builtin_->err;
  const Result r = eval("remote", "aux", server("remote_test_agents:AuxAgent"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(file("aux", "scores.csv"), file("builtin", "scores.csv"));
  const json trajectories = json::parse(file("builtin", "trajectories.json"));
  const std::string token = trajectories["trajectories"][0]["token"];
  const json aux = json::parse(read_text(*dir_ / "aux" / "aux" / (token + ".json")));
  EXPECT_EQ(aux["format"], "s2sim-aux/1");
  EXPECT_EQ(aux["boxes"], json::parse("[[10.0, 0.0, 0.0, 4.5, 2.0]]"));
  const cv::Mat bev =
      cv::imread((*dir_ / "aux" / "aux" / aux["bev_semantic"].get<std::string>()).string(),
                 cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bev.rows, 128);
  ASSERT_EQ(bev.cols, 256);
  EXPECT_EQ(cv::countNonZero(bev), 16 * 256);
  EXPECT_EQ(bev.at<std::uint8_t>(15, 100), 1);
  EXPECT_EQ(bev.at<std::uint8_t>(16, 100), 0);

  // The detected box is drawn in the replay of the run that has it, not in one that has none.
  const auto predicted_pixels = [&](const std::string& run_name) {
    const Result replay = run("replay " + (*dir_ / run_name).string() + " " + token + " --out " +
                              (*dir_ / (run_name + "-replay")).string());
    EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
    const cv::Mat frame =
        cv::imread((*dir_ / (run_name + "-replay") / (token + "_000.png")).string());
    EXPECT_FALSE(frame.empty()) << run_name;
    cv::Mat mask;
    cv::inRange(frame, cv::Scalar(255, 230, 0), cv::Scalar(255, 230, 0), mask);
    return cv::countNonZero(mask);
  };
  EXPECT_GT(predicted_pixels("aux"), 40);
  EXPECT_EQ(predicted_pixels("builtin"), 0);
}

// The same (untrained, random-init) Ego-Status MLP weights served from Python and run in-process
// through the TorchScript plugin: the same scores, and the manifest names the weights.
TEST_F(RemoteEvalCli, TheEgoStatusMlpScoresAlikeRemoteAndInTorchScript) {
  const fs::path plugin = fs::path(S2SIM_BINARY_DIR) / "plugins" / "torchscript_policy.so";
  if (!fs::exists(plugin)) GTEST_SKIP() << "built without S2SIM_WITH_TORCH";
  ASSERT_EQ(generate_->exit_code, 0) << generate_->err;
  const std::string python =
      "PYTHONPATH=" + std::string(S2SIM_SOURCE_DIR) + "/python " + S2SIM_PYTHON + " -m ";
  const fs::path ckpt = *dir_ / "mlp", module = *dir_ / "mlp.pt";
  ASSERT_EQ(std::system((python + "s2sim.models.ego_status_mlp init --seed 7 --out " +
                         ckpt.string() + " >/dev/null")
                            .c_str()),
            0);
  ASSERT_EQ(std::system((python + "s2sim.export_torchscript --checkpoint " + ckpt.string() +
                         " --out " + module.string() + " >/dev/null")
                            .c_str()),
            0);
  const Result remote = eval("remote", "mlp-remote",
                             server("s2sim.models.ego_status_mlp:EgoStatusMLPAgent") +
                                 " --policy-config checkpoint=" + ckpt.string() + " --jobs 4");
  ASSERT_EQ(remote.exit_code, 0) << remote.out << remote.err;
  const Result local = eval(plugin.string(), "mlp-torchscript",
                            "--policy-config module=" + module.string(), "OPENBLAS_NUM_THREADS=1");
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;
  EXPECT_EQ(file("mlp-remote", "scores.csv"), file("mlp-torchscript", "scores.csv"));
  const json manifest = json::parse(file("mlp-remote", "manifest.json"));
  EXPECT_EQ(manifest["policy"]["name"], "ego_status_mlp");
  const std::string sha = read_text(ckpt / "sha256").substr(0, 64);
  EXPECT_EQ(manifest["policy"]["remote"]["checkpoint"]["sha256"], sha);
  EXPECT_EQ(manifest["policy"]["remote"]["max_batch"], 64);
}

}  // namespace
