// The remote-policy client against real server processes: a scriptable fake server
// (fake_server.py) and `s2sim policy-host`. Batching, restarts after a SIGKILL or a hang,
// retries, giving up, malformed replies, start failures, shutdown without leftovers.

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/policy/builtin_policies.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/policy/policy_config.h>
#include <s2sim/policy/policy_host.h>
#include <s2sim/policy/remote_policy.h>
#include <s2sim/sensors/camera_rig.h>
#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sim/input_error.h>

#include "../../app/cli_run.h"

namespace s2sim::policy {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kFakeServer =
    std::string(S2SIM_SOURCE_DIR) + "/tests/policy/remote/fake_server.py";
const std::string kS2sim = std::string(S2SIM_BINARY_DIR) + "/bin/s2sim";
const std::string kPluginDir = std::string(S2SIM_BINARY_DIR) + "/test_plugins";

class RemotePolicyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "s2sim-remote-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // The fake server, started by the client directly (execv).
  RemotePolicyOptions fake(std::vector<std::string> flags) const {
    RemotePolicyOptions o;
    o.server_argv = {S2SIM_PYTHON, kFakeServer,        "--address",
                     "{address}",  "--state",          (dir_ / "state").string(),
                     "--log",      log_path().string()};
    o.server_argv.insert(o.server_argv.end(), flags.begin(), flags.end());
    o.start_timeout_s = 30.0;
    o.plan_timeout_s = 20.0;
    return o;
  }

  fs::path log_path() const { return dir_ / "server.log"; }

  std::vector<std::string> log_lines(const std::string& prefix) const {
    std::vector<std::string> lines;
    std::ifstream in(log_path());
    for (std::string line; std::getline(in, line);) {
      if (line.rfind(prefix, 0) == 0) lines.push_back(line);
    }
    return lines;
  }

  // The pids of every server process started so far.
  std::vector<pid_t> started_pids() const {
    std::vector<pid_t> pids;
    for (const std::string& line : log_lines("start ")) {
      pids.push_back(static_cast<pid_t>(std::stol(line.substr(6))));
    }
    return pids;
  }

  fs::path dir_;
};

Observation observation(int i) {
  Observation obs;
  obs.scene_token = "scene-" + std::to_string(i);
  obs.timestamp_us = 1000 * i;
  for (int k = 0; k < 4; ++k) obs.ego_history[k].vx = i;
  obs.driving_command = {0.f, 1.f, 0.f, 0.f};
  return obs;
}

// The fake server's answer for observation(i).
void expect_answer_of(const Plan& plan, int i) {
  ASSERT_EQ(plan.poses.size(), 8u);
  EXPECT_DOUBLE_EQ(plan.interval_s, 0.5);
  EXPECT_DOUBLE_EQ(plan.poses[0].y, i);
  EXPECT_DOUBLE_EQ(plan.poses[7].x, 4.0 * i);
}

std::string plan_error(Policy& policy, const Observation& obs) {
  try {
    policy.plan(obs);
  } catch (const PolicyError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string start_error(const RemotePolicyOptions& o) {
  try {
    make_remote_policy(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool process_gone(pid_t pid) {
  return ::kill(pid, 0) == -1 && errno == ESRCH;
}

TEST_F(RemotePolicyTest, HelloFillsInfoAndSendsConfig) {
  RemotePolicyOptions o = fake({});
  o.config = {{"checkpoint", "/weights/a.pt"}, {"temperature", "0.5"}};
  auto policy = make_remote_policy(o);
  const PolicyInfo& info = policy->info();
  EXPECT_EQ(info.name, "fake");
  EXPECT_TRUE(info.thread_safe);
  EXPECT_TRUE(info.own_deadline);
  EXPECT_EQ(info.inputs, 0u);
  EXPECT_TRUE(info.sensors.empty());
  ASSERT_TRUE(info.remote);
  EXPECT_EQ(info.remote->address_kind, "unix");
  EXPECT_EQ(info.remote->protocol, 1);
  EXPECT_EQ(info.remote->max_batch, 8);
  EXPECT_EQ(info.remote->checkpoint_path, "/weights/fake.pt");
  std::string sha;
  for (int i = 0; i < 32; ++i) sha += "ab";
  EXPECT_EQ(info.remote->checkpoint_sha256, sha);
  EXPECT_TRUE(info.remote->isolated);
  EXPECT_NE(info.remote->server_command.find("fake_server.py --address {address}"),
            std::string::npos);
  EXPECT_EQ(info.source, info.remote->server_command);
  expect_answer_of(policy->plan(observation(3)), 3);
  EXPECT_EQ(log_lines("hello "),
            std::vector<std::string>{"hello checkpoint=/weights/a.pt temperature=0.5"});
}

TEST_F(RemotePolicyTest, ShellCommandGetsTheAddressInItsEnvironment) {
  RemotePolicyOptions o;
  o.server_command = std::string(S2SIM_PYTHON) + " " + kFakeServer + " --log " +
                     log_path().string();  // no --address: S2SIM_POLICY_ADDRESS
  o.start_timeout_s = 30.0;
  auto policy = make_remote_policy(o);
  EXPECT_FALSE(policy->info().remote->isolated);
  EXPECT_EQ(policy->info().remote->server_command, o.server_command);
  EXPECT_EQ(policy->info().source, o.server_command);
  expect_answer_of(policy->plan(observation(2)), 2);
  const auto starts = log_lines("start ");
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_NE(starts[0].find(" unix:/"), std::string::npos) << starts[0];
}

TEST_F(RemotePolicyTest, BatchesConcurrentCallsAndAnswersEachCaller) {
  RemotePolicyOptions o = fake({"--sleep-ms", "100"});
  o.batch_wait_ms = 50.0;
  auto policy = make_remote_policy(o);
  constexpr int kThreads = 8, kRounds = 3;
  std::vector<std::thread> threads;
  std::atomic<int> right{0};
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r) {
        const int i = t * 10 + r;
        const Plan plan = policy->plan(observation(i));
        if (plan.poses.size() == 8 && plan.poses[0].y == i) ++right;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(right.load(), kThreads * kRounds);
  int largest = 0, observations = 0;
  for (const std::string& line : log_lines("plan ")) {
    std::istringstream in(line.substr(5));
    int n = 0, size = 0;
    in >> n >> size;
    largest = std::max(largest, size);
    observations += size;
  }
  EXPECT_EQ(observations, kThreads * kRounds);
  EXPECT_GT(largest, 1);
  EXPECT_LE(largest, 8);
}

TEST_F(RemotePolicyTest, RespectsTheServersMaxBatch) {
  RemotePolicyOptions o = fake({"--sleep-ms", "50", "--max-batch", "2"});
  o.batch_wait_ms = 50.0;
  auto policy = make_remote_policy(o);
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t) {
    threads.emplace_back([&, t] { expect_answer_of(policy->plan(observation(t)), t); });
  }
  for (auto& th : threads) th.join();
  for (const std::string& line : log_lines("plan ")) {
    std::istringstream in(line.substr(5));
    int n = 0, size = 0;
    in >> n >> size;
    EXPECT_LE(size, 2) << line;
  }
}

TEST_F(RemotePolicyTest, KilledServerIsRestartedAndInFlightObservationsRetried) {
  RemotePolicyOptions o = fake({"--die-at", "2", "--sleep-ms", "20"});
  o.batch_wait_ms = 10.0;
  auto policy = make_remote_policy(o);
  std::vector<std::thread> threads;
  std::atomic<int> right{0};
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int r = 0; r < 4; ++r) {
        const int i = t * 10 + r;
        try {
          const Plan plan = policy->plan(observation(i));
          if (plan.poses[0].y == i) ++right;
        } catch (const std::exception& e) {
          ADD_FAILURE() << e.what();
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(right.load(), 32);
  const auto pids = started_pids();
  ASSERT_EQ(pids.size(), 2u);
  EXPECT_TRUE(process_gone(pids[0]));
}

TEST_F(RemotePolicyTest, ObservationKillingTheServerTwiceFailsAloneWithTheReason) {
  RemotePolicyOptions o = fake({"--die-on-token", "scene-3", "--max-batch", "1"});
  auto policy = make_remote_policy(o);
  std::vector<std::thread> threads;
  std::vector<std::string> errors(8);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      try {
        const Plan plan = policy->plan(observation(t));
        if (plan.poses[0].y != t) errors[t] = "wrong answer";
      } catch (const PolicyError& e) {
        errors[t] = e.what();
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 8; ++t) {
    if (t == 3) {
      EXPECT_EQ(errors[t], "policy server died (signal 9) twice while planning this scene");
    } else {
      EXPECT_EQ(errors[t], "") << "scene " << t;
    }
  }
  // The server still works afterwards. (The restart after the second death happens when the
  // next observation comes, which for scene 3 planned last is only this one.)
  expect_answer_of(policy->plan(observation(9)), 9);
  EXPECT_EQ(started_pids().size(), 3u);
}

TEST_F(RemotePolicyTest, HungServerMissesTheDeadlineAndIsRestarted) {
  RemotePolicyOptions o = fake({"--hang-at", "1"});
  o.plan_timeout_s = 1.0;
  auto policy = make_remote_policy(o);
  const auto begin = Clock::now();
  expect_answer_of(policy->plan(observation(4)), 4);
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - begin).count(), 1.0);
  const auto pids = started_pids();
  ASSERT_EQ(pids.size(), 2u);
  EXPECT_TRUE(process_gone(pids[0]));
}

TEST_F(RemotePolicyTest, HangingTwiceFailsWithTheDeadlineReason) {
  RemotePolicyOptions o = fake({"--hang-at", "1", "--hang-at", "2"});
  o.plan_timeout_s = 0.5;
  auto policy = make_remote_policy(o);
  EXPECT_EQ(plan_error(*policy, observation(1)),
            "policy server did not reply within 0.5 s (--plan-timeout) twice while planning this "
            "scene");
  expect_answer_of(policy->plan(observation(2)), 2);
}

TEST_F(RemotePolicyTest, GivesUpAfterTheRestartsAndThenFailsFast) {
  RemotePolicyOptions o = fake({"--die-on-token", "scene-5"});
  o.max_restarts = 1;
  auto policy = make_remote_policy(o);
  expect_answer_of(policy->plan(observation(1)), 1);
  EXPECT_EQ(plan_error(*policy, observation(5)),
            "policy server died (signal 9) twice while planning this scene");
  const std::string gave_up =
      "policy server: gave up after 1 restart: policy server died (signal 9)";
  EXPECT_EQ(plan_error(*policy, observation(2)), gave_up);
  const auto begin = Clock::now();
  for (int i = 0; i < 20; ++i) EXPECT_EQ(plan_error(*policy, observation(i)), gave_up);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - begin).count(), 0.5);
  EXPECT_EQ(started_pids().size(), 2u);
}

TEST_F(RemotePolicyTest, ZeroRestartsGivesUpOnTheFirstFailure) {
  RemotePolicyOptions o = fake({"--die-at", "1"});
  o.max_restarts = 0;
  auto policy = make_remote_policy(o);
  EXPECT_EQ(plan_error(*policy, observation(1)),
            "policy server: gave up after 0 restarts: policy server died (signal 9)");
  EXPECT_EQ(started_pids().size(), 1u);
}

TEST_F(RemotePolicyTest, MalformedRepliesCostTheirObservationsOnly) {
  // Request numbers count retries: 4 wrong-id -> retried as 5, 6 garbage -> 7, 8 short -> 9,
  // 10 not-map -> 11.
  RemotePolicyOptions o = fake({"--reply-at", "1:nan", "--reply-at", "2:result-error", "--reply-at",
                                "3:error", "--reply-at", "4:wrong-id", "--reply-at", "6:garbage",
                                "--reply-at", "8:short", "--reply-at", "10:not-map"});
  o.max_restarts = 4;
  auto policy = make_remote_policy(o);
  const std::string nan = plan_error(*policy, observation(1));
  EXPECT_NE(nan.find("scene-1"), std::string::npos) << nan;
  EXPECT_NE(nan.find("poses"), std::string::npos) << nan;
  EXPECT_EQ(plan_error(*policy, observation(2)), "no route for this scene");
  EXPECT_EQ(plan_error(*policy, observation(3)), "model raised: CUDA OOM");
  EXPECT_EQ(started_pids().size(), 1u);  // per-observation failures keep the server
  for (int i = 4; i <= 7; ++i) expect_answer_of(policy->plan(observation(i)), i);
  EXPECT_EQ(started_pids().size(), 5u);  // each malformed whole reply restarted it
  expect_answer_of(policy->plan(observation(8)), 8);
}

// An `error` naming no request while a reply is awaited breaks the protocol: the server is
// restarted and the observation retried.
TEST_F(RemotePolicyTest, ErrorWithoutIdIsAMalformedReplyAndIsRetried) {
  auto policy = make_remote_policy(fake({"--reply-at", "1:error-no-id"}));
  expect_answer_of(policy->plan(observation(1)), 1);
  EXPECT_EQ(started_pids().size(), 2u);
  auto twice =
      make_remote_policy(fake({"--reply-at", "3:error-no-id", "--reply-at", "4:error-no-id"}));
  const std::string why = plan_error(*twice, observation(1));
  EXPECT_NE(why.find("server error without a request id"), std::string::npos) << why;
  EXPECT_NE(why.find("fake server: fatal, closing twice while planning this scene"),
            std::string::npos)
      << why;
}

TEST_F(RemotePolicyTest, MalformedReplyTwiceNamesTheProblem) {
  RemotePolicyOptions o = fake({"--reply-at", "1:wrong-id", "--reply-at", "2:wrong-id"});
  auto policy = make_remote_policy(o);
  const std::string why = plan_error(*policy, observation(1));
  EXPECT_EQ(why.rfind("policy server sent a malformed reply: ", 0), 0u) << why;
  EXPECT_NE(why.find("twice while planning this scene"), std::string::npos) << why;
}

TEST_F(RemotePolicyTest, ServerExitingBeforeListeningIsAnInputErrorWithItsStatus) {
  RemotePolicyOptions o = fake({"--exit-before-listen", "2"});
  const std::string why = start_error(o);
  EXPECT_EQ(
      why.rfind("policy server exited with status 2 before listening: " + std::string(S2SIM_PYTHON),
                0),
      0u)
      << why;
  RemotePolicyOptions shell;
  shell.server_command = "exit 3";
  EXPECT_EQ(start_error(shell), "policy server exited with status 3 before listening: exit 3");
  RemotePolicyOptions missing;
  missing.server_argv = {"/nonexistent/policy-server", "{address}"};
  EXPECT_EQ(start_error(missing),
            "policy server exited with status 127 before listening: /nonexistent/policy-server "
            "{address}");
}

TEST_F(RemotePolicyTest, SlowStartIsWaitedForUpToTheStartTimeout) {
  {
    RemotePolicyOptions o = fake({"--slow-start", "1"});
    auto policy = make_remote_policy(o);
    expect_answer_of(policy->plan(observation(6)), 6);
  }

  RemotePolicyOptions impatient = fake({"--slow-start", "30"});
  impatient.start_timeout_s = 0.5;
  const auto begin = Clock::now();
  const std::string why = start_error(impatient);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - begin).count(), 5.0);
  EXPECT_NE(why.find("did not accept a connection"), std::string::npos) << why;
  EXPECT_NE(why.find("within 0.5 s (--policy-server-start-timeout)"), std::string::npos) << why;
  for (const pid_t pid : started_pids()) EXPECT_TRUE(process_gone(pid)) << pid;
}

TEST_F(RemotePolicyTest, RefusedHelloAndOtherProtocolVersionsAreInputErrors) {
  EXPECT_EQ(start_error(fake({"--refuse-hello"})),
            "policy server refused the hello: fake server refuses: no checkpoint given");
  EXPECT_EQ(start_error(fake({"--protocol", "2"})),
            "policy server: server speaks protocol 2; s2sim speaks 1");
  for (const pid_t pid : started_pids()) EXPECT_TRUE(process_gone(pid)) << pid;
}

TEST_F(RemotePolicyTest, NonLoopbackAddressesNeedPermission) {
  RemotePolicyOptions o;
  o.address = "tcp:10.1.2.3:5000";
  EXPECT_EQ(start_error(o),
            "remote policy address tcp:10.1.2.3:5000 is not on the loopback interface; the "
            "protocol has no authentication or encryption (pass --allow-remote to use it anyway)");
  RemotePolicyOptions bad;
  bad.address = "carrier-pigeon:5";
  EXPECT_EQ(start_error(bad).rfind("remote policy address: ", 0), 0u);
  RemotePolicyOptions none;
  EXPECT_EQ(start_error(none), "remote policy: no address to connect to");
  RemotePolicyOptions nobody;
  nobody.address = "unix:" + (dir_ / "nobody.sock").string();
  nobody.start_timeout_s = 0.3;
  EXPECT_EQ(start_error(nobody).rfind("cannot connect to the policy server at unix:", 0), 0u);
}

TEST_F(RemotePolicyTest, DestructorShutsTheServerDownAndLeavesNothing) {
  fs::path socket_dir;
  {
    auto policy = make_remote_policy(fake({}));
    expect_answer_of(policy->plan(observation(1)), 1);
    const auto starts = log_lines("start ");
    ASSERT_EQ(starts.size(), 1u);
    const std::string address = starts[0].substr(starts[0].find(" unix:") + 6);
    socket_dir = fs::path(address).parent_path();
    EXPECT_TRUE(fs::exists(socket_dir));
  }
  const auto pids = started_pids();
  ASSERT_EQ(pids.size(), 1u);
  EXPECT_TRUE(process_gone(pids[0]));
  EXPECT_FALSE(fs::exists(socket_dir));
}

TEST_F(RemotePolicyTest, ServerIgnoringShutdownGetsSigterm) {
  const auto begin = Clock::now();
  {
    auto policy = make_remote_policy(fake({"--ignore-shutdown"}));
    expect_answer_of(policy->plan(observation(1)), 1);
  }
  const double took = std::chrono::duration<double>(Clock::now() - begin).count();
  EXPECT_GE(took, 5.0);
  EXPECT_LT(took, 9.0);
  for (const pid_t pid : started_pids()) EXPECT_TRUE(process_gone(pid));
}

TEST_F(RemotePolicyTest, ServerIgnoringSigtermGetsSigkill) {
  const auto begin = Clock::now();
  {
    auto policy = make_remote_policy(fake({"--ignore-shutdown", "--ignore-sigterm"}));
    expect_answer_of(policy->plan(observation(1)), 1);
  }
  const double took = std::chrono::duration<double>(Clock::now() - begin).count();
  EXPECT_GE(took, 10.0);
  EXPECT_LT(took, 14.0);
  for (const pid_t pid : started_pids()) EXPECT_TRUE(process_gone(pid));
}

// A server s2sim did not start: a broken connection is reconnected, not restarted.
TEST_F(RemotePolicyTest, PlainAddressReconnects) {
  const std::string address = "unix:" + (dir_ / "fake.sock").string();
  const pid_t server = ::fork();
  ASSERT_GE(server, 0);
  if (server == 0) {
    const std::string log = log_path().string();
    ::execl(S2SIM_PYTHON, S2SIM_PYTHON, kFakeServer.c_str(), "--address", address.c_str(), "--log",
            log.c_str(), "--reply-at", "1:garbage", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  {
    RemotePolicyOptions o;
    o.address = address;
    o.start_timeout_s = 30.0;
    auto policy = make_remote_policy(o);
    EXPECT_EQ(policy->info().source, "remote:unix");
    EXPECT_EQ(policy->info().remote->server_command, "");
    EXPECT_FALSE(policy->info().remote->isolated);
    expect_answer_of(policy->plan(observation(7)), 7);
    EXPECT_EQ(log_lines("hello").size(), 2u);  // reconnected once
    EXPECT_EQ(log_lines("start").size(), 1u);
  }
  // After `bye` the server exits by itself.
  int status = 0;
  ASSERT_EQ(::waitpid(server, &status, 0), server);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// The reference server (python/s2sim) against this client: concurrent callers, each answered as
// the built-in constant_velocity would answer it.
TEST_F(RemotePolicyTest, ReferencePythonServerAnswersLikeTheBuiltin) {
  RemotePolicyOptions o;
  o.server_argv = {"/usr/bin/env", "PYTHONPATH=" + std::string(S2SIM_SOURCE_DIR) + "/python",
                   S2SIM_PYTHON,   "-m",
                   "s2sim.serve",  "s2sim.examples.constant_velocity:ConstantVelocityAgent",
                   "--address",    "{address}",
                   "--once"};
  o.start_timeout_s = 60.0;
  o.batch_wait_ms = 20.0;
  auto remote = make_remote_policy(o);
  PolicyConfig config = PolicyConfig::parse({}, "constant_velocity");
  auto local = make_builtin_policy("constant_velocity", config);
  std::vector<std::thread> threads;
  std::atomic<int> same{0};
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      Observation obs = observation(t + 1);
      obs.ego_history[3].vy = 0.125 * t;
      const Plan a = remote->plan(obs), b = local->plan(obs);
      bool equal = a.poses.size() == b.poses.size() && a.interval_s == b.interval_s;
      for (std::size_t k = 0; equal && k < a.poses.size(); ++k) {
        equal = a.poses[k].x == b.poses[k].x && a.poses[k].y == b.poses[k].y &&
                a.poses[k].heading == b.poses[k].heading;
      }
      if (equal) ++same;
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(same.load(), 8);
}

// ---- s2sim policy-host ------------------------------------------------------------------------

RemotePolicyOptions host(std::vector<std::string> args) {
  RemotePolicyOptions o;
  o.server_argv = {kS2sim, "policy-host"};
  o.server_argv.insert(o.server_argv.end(), args.begin(), args.end());
  for (const char* a : {"--address", "{address}", "--once"}) o.server_argv.emplace_back(a);
  o.start_timeout_s = 60.0;
  o.plan_timeout_s = 60.0;
  return o;
}

TEST_F(RemotePolicyTest, PolicyHostServesABuiltinExactlyAsInProcess) {
  RemotePolicyOptions o =
      host({"--policy", "constant_velocity", "--policy-config", "num_poses=10"});
  o.config = {{"num_poses", "10"}};
  auto remote = make_remote_policy(o);
  EXPECT_EQ(remote->info().name, "constant_velocity");
  EXPECT_TRUE(remote->info().remote->isolated);
  PolicyConfig config = PolicyConfig::parse({"num_poses=10"}, "constant_velocity");
  auto local = make_builtin_policy("constant_velocity", config);
  for (int i = 0; i < 3; ++i) {
    Observation obs = observation(i + 1);
    obs.ego_history[3].vy = 0.25 * i;
    const Plan a = remote->plan(obs), b = local->plan(obs);
    ASSERT_EQ(a.poses.size(), 10u);
    ASSERT_EQ(a.poses.size(), b.poses.size());
    EXPECT_EQ(a.interval_s, b.interval_s);
    for (std::size_t k = 0; k < a.poses.size(); ++k) {
      EXPECT_EQ(a.poses[k].x, b.poses[k].x);
      EXPECT_EQ(a.poses[k].y, b.poses[k].y);
      EXPECT_EQ(a.poses[k].heading, b.poses[k].heading);
    }
  }
}

TEST_F(RemotePolicyTest, PolicyHostRefusesADifferentConfigInTheHello) {
  RemotePolicyOptions o = host({"--policy", "constant_velocity"});
  o.config = {{"num_poses", "4"}};
  const std::string why = start_error(o);
  EXPECT_NE(why.find("policy server refused the hello: s2sim policy-host serves "
                     "'constant_velocity' with the config it was started with"),
            std::string::npos)
      << why;
}

TEST_F(RemotePolicyTest, PolicyHostPassesPluginErrorsPerObservation) {
  auto policy = make_remote_policy(
      host({"--policy", kPluginDir + "/libmisbehaving.so", "--policy-config", "mode=error"}));
  EXPECT_EQ(policy->info().name, "misbehaving");
  EXPECT_EQ(plan_error(*policy, observation(1)),
            "plugin returned error 1: planner diverged on scene scene-1");
  auto throwing = make_remote_policy(
      host({"--policy", kPluginDir + "/libmisbehaving.so", "--policy-config", "mode=throw"}));
  EXPECT_EQ(plan_error(*throwing, observation(1)), "plugin threw an exception: out of cheese");
  auto nan = make_remote_policy(
      host({"--policy", kPluginDir + "/libmisbehaving.so", "--policy-config", "mode=nan"}));
  EXPECT_EQ(plan_error(*nan, observation(1)), "policy returned a non-finite value in pose 3");
}

TEST_F(RemotePolicyTest, IsolatedCrashCostsOnlyTheObservationInFlight) {
  RemotePolicyOptions o =
      host({"--policy", kPluginDir + "/libcrashing_policy.so", "--policy-config", "mode=abort",
            "--policy-config", "token=scene-2"});
  o.config = {{"mode", "abort"}, {"token", "scene-2"}};
  auto policy = make_remote_policy(o);
  EXPECT_EQ(policy->info().name, "crashing");
  EXPECT_EQ(policy->plan(observation(1)).poses.size(), 8u);
  EXPECT_EQ(plan_error(*policy, observation(2)),
            "policy server died (signal 6) twice while planning this scene");
  EXPECT_EQ(policy->plan(observation(3)).poses.size(), 8u);

  RemotePolicyOptions exits =
      host({"--policy", kPluginDir + "/libcrashing_policy.so", "--policy-config", "mode=exit",
            "--policy-config", "token=scene-2"});
  auto exiting = make_remote_policy(exits);
  EXPECT_EQ(plan_error(*exiting, observation(2)),
            "policy server exited with status 3 twice while planning this scene");
}

TEST_F(RemotePolicyTest, PolicyHostRefusesWhatItCannotServe) {
  const std::string human = start_error(host({"--policy", "human"}));
  EXPECT_EQ(human.rfind("policy server exited with status 2 before listening: ", 0), 0u) << human;

  const auto cli = cli_test::run_s2sim(
      "policy-host --policy pdm_closed --address unix:" + (dir_ / "x.sock").string(), dir_);
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_NE(cli.err.find("the built-in 'pdm_closed' reads the scene's ground truth directly"),
            std::string::npos)
      << cli.err;

  const auto remote = cli_test::run_s2sim(
      "policy-host --policy constant_velocity --address tcp:10.1.2.3:5000 --once", dir_);
  EXPECT_EQ(remote.exit_code, 2);
  EXPECT_NE(remote.err.find("--allow-remote"), std::string::npos) << remote.err;

  const auto bad =
      cli_test::run_s2sim("policy-host --policy constant_velocity --address nope", dir_);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--address: "), std::string::npos) << bad.err;

  // A plugin asking for the privileged map (and so the drivable-area query) is refused; the
  // built-in idm_lane_follow, which reads only the centreline, is served.
  auto map_plugin = load_plugin_policy(kPluginDir + "/libcrashing_policy.so", "inputs=32\n");
  EXPECT_NE(unservable_reason(map_plugin->info()).find("drivable-area query"), std::string::npos);
  auto objects_plugin = load_plugin_policy(kPluginDir + "/libcrashing_policy.so", "inputs=16\n");
  EXPECT_EQ(unservable_reason(objects_plugin->info()), "");
  auto bev_plugin = load_plugin_policy(kPluginDir + "/libcrashing_policy.so", "inputs=8\n");
  EXPECT_NE(unservable_reason(bev_plugin->info()).find("S2SIM_INPUT_BEV_SEMANTIC_MAP"),
            std::string::npos);
  PolicyConfig none = PolicyConfig::parse({}, "idm_lane_follow");
  EXPECT_EQ(unservable_reason(make_builtin_policy("idm_lane_follow", none)->info()), "");
}

TEST_F(RemotePolicyTest, PolicyHostAnnouncesV1CameraBitsAsSensorsAndPrivilegedBits) {
  auto policy = make_remote_policy(
      host({"--policy", kPluginDir + "/libcrashing_policy.so", "--policy-config", "inputs=19"}));
  // 19 = front camera | all cameras | privileged objects.
  const PolicyInfo& info = policy->info();
  EXPECT_EQ(info.inputs, 16u);
  for (std::size_t c = 0; c < 8; ++c) EXPECT_EQ(info.sensors.camera_frames[c], 0x8) << c;
  EXPECT_FALSE(info.sensors.lidar_histogram);
}

// Without --once the host serves one client after another, here over loopback TCP.
TEST_F(RemotePolicyTest, PolicyHostServesClientsOneAfterAnotherOverTcp) {
  int port = 0;
  {
    auto probe = remote::FrameListener::bind(remote::parse_address("tcp:127.0.0.1:0"));
    port = probe.address().port;
  }
  ASSERT_GT(port, 0);
  const std::string address = "tcp:127.0.0.1:" + std::to_string(port);
  const pid_t server = ::fork();
  ASSERT_GE(server, 0);
  if (server == 0) {
    ::execl(kS2sim.c_str(), kS2sim.c_str(), "policy-host", "--policy", "constant_velocity",
            "--address", address.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int client = 0; client < 2; ++client) {
    RemotePolicyOptions o;
    o.address = address;
    o.start_timeout_s = 30.0;
    auto policy = make_remote_policy(o);
    EXPECT_EQ(policy->info().source, "remote:tcp");
    EXPECT_EQ(policy->info().remote->address_kind, "tcp");
    EXPECT_EQ(policy->info().name, "constant_velocity");
    const Plan plan = policy->plan(observation(2 + client));
    ASSERT_EQ(plan.poses.size(), 8u);
    EXPECT_NEAR(plan.poses[0].x, 0.5 * (2 + client), 1e-6);
  }
  int status = 0;
  EXPECT_EQ(::waitpid(server, &status, WNOHANG), 0);  // still serving
  ::kill(server, SIGTERM);
  ASSERT_EQ(::waitpid(server, &status, 0), server);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
}

TEST_F(RemotePolicyTest, PolicyHostRebuildsV1ImagesFromTheProtocolsCameras) {
  auto policy = make_remote_policy(
      host({"--policy", kPluginDir + "/libcrashing_policy.so", "--policy-config", "inputs=1"}));
  EXPECT_EQ(policy->info().inputs, 0u);
  EXPECT_EQ(policy->info().sensors.camera_frames[0], 0x8);
  sensors::CameraCalibration calibration;
  calibration.name = "cam_f0";
  calibration.width_px = 4;
  calibration.height_px = 2;
  calibration.intrinsics = {2, 0, 2, 0, 2, 1, 0, 0, 1};
  calibration.rotation_cam_to_ego = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  Observation obs = observation(1);
  sensors::RenderedCamera camera;
  camera.camera = 0;
  camera.frame = 3;
  camera.calibration = &calibration;
  camera.image.width = 4;
  camera.image.height = 2;
  camera.image.rgb.assign(4 * 2 * 3, 0);
  camera.image.rgb[0] = 77;
  obs.sensors.cameras.push_back(camera);
  const Plan plan = policy->plan(obs);
  ASSERT_EQ(plan.poses.size(), 8u);
  EXPECT_EQ(plan.poses[0].y, 1.0);  // one image
  EXPECT_EQ(plan.poses[1].y, 4.0);
  EXPECT_EQ(plan.poses[2].y, 2.0);
  EXPECT_EQ(plan.poses[3].y, 77.0);
  EXPECT_EQ(plan.poses[4].y, 1.0);  // named cam_f0
}

}  // namespace
}  // namespace s2sim::policy
