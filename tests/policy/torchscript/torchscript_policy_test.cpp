// The TorchScript policy plugin against the Python agent it exports: a random-init (untrained)
// Ego-Status MLP checkpoint is written and exported by the real CLIs, then the plugin's plans must
// equal EgoStatusMLPAgent.compute_trajectory's to 1e-5 on every pose. Plus the signature's extra
// inputs (a scripted probe module), concurrency, and every error path.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stdlib.h>

#include <s2sim/policy/plugin_abi.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::policy {
namespace {

namespace fs = std::filesystem;

const std::string kPlugin = std::string(S2SIM_BINARY_DIR) + "/plugins/torchscript_policy.so";
const std::string kHelper =
    std::string(S2SIM_SOURCE_DIR) + "/tests/policy/torchscript/python_poses.py";

// One temporary folder per test process, removed at exit.
struct WorkDir {
  fs::path path;
  WorkDir() {
    std::string tmpl = (fs::temp_directory_path() / "s2sim_torchscript_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    path = tmpl;
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& work() {
  static WorkDir dir;
  return dir.path;
}

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

// Runs Debian's Python with s2sim's package on the path; false (and the log) on failure.
::testing::AssertionResult python(const std::string& args) {
  const fs::path log = work() / "python.log";
  const std::string cmd = "cd " + quote(work().string()) +
                          " && PYTHONPATH=" + quote(std::string(S2SIM_SOURCE_DIR) + "/python") +
                          " OPENBLAS_NUM_THREADS=1 " + quote(S2SIM_PYTHON) + " " + args + " > " +
                          quote(log.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == 0) return ::testing::AssertionSuccess();
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return ::testing::AssertionFailure() << cmd << " exited with " << rc << ":\n" << text.str();
}

// The untrained MLP: `init --seed 3` and the exporter, through their command lines.
const std::string& mlp_module() {
  static const std::string path = [] {
    EXPECT_TRUE(python("-m s2sim.models.ego_status_mlp init --out ckpt --seed 3"));
    EXPECT_TRUE(python("-m s2sim.export_torchscript --checkpoint ckpt --out mlp.pt"));
    return (work() / "mlp.pt").string();
  }();
  return path;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

struct Case {
  double vx, vy, ax, ay;
  int command;
};

// Fixed observations: standing, slow and fast, braking and accelerating, every command.
const std::array<Case, 6> kCases = {{{0.0, 0.0, 0.0, 0.0, S2SIM_COMMAND_STRAIGHT},
                                     {5.2, 0.1, 0.3, -0.05, S2SIM_COMMAND_LEFT},
                                     {12.7, -0.4, -1.8, 0.2, S2SIM_COMMAND_RIGHT},
                                     {3.3, 0.0, 2.5, 0.0, S2SIM_COMMAND_UNKNOWN},
                                     {25.0, 1.5, -4.0, 0.9, S2SIM_COMMAND_STRAIGHT},
                                     {8.0, 0.0, 0.0, 0.0, S2SIM_COMMAND_LEFT}}};

Observation observation(const Case& c) {
  Observation obs;
  obs.scene_token = "torchscript";
  for (int f = 0; f < 4; ++f) {
    EgoStatus& e = obs.ego_history[f];
    const double t = (f - 3) * 0.5;
    e.pose = {t * c.vx, t * c.vy, 0.01 * (f - 3)};
    e.vx = c.vx - 0.1 * (3 - f);
    e.vy = c.vy;
    e.ax = c.ax + 0.2 * f;
    e.ay = c.ay;
  }
  obs.ego_history[3] = {{0.0, 0.0, 0.0}, c.vx, c.vy, c.ax, c.ay};
  obs.driving_command = {0.f, 0.f, 0.f, 0.f};
  obs.driving_command[c.command] = 1.f;
  return obs;
}

nlohmann::json observation_json(const Observation& obs) {
  nlohmann::json frames = nlohmann::json::array();
  for (const EgoStatus& e : obs.ego_history) {
    frames.push_back({e.pose.x, e.pose.y, e.pose.heading, e.vx, e.vy, e.ax, e.ay});
  }
  return {{"ego_history", frames},
          {"driving_command",
           {obs.driving_command[0], obs.driving_command[1], obs.driving_command[2],
            obs.driving_command[3]}}};
}

std::string load_error(const std::string& config) {
  try {
    load_plugin_policy(kPlugin, config);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TorchscriptPolicy, PlansEqualThePythonAgentOnEveryPose) {
  const std::string module = mlp_module();
  nlohmann::json inputs = nlohmann::json::array();
  for (const Case& c : kCases) inputs.push_back(observation_json(observation(c)));
  write_file(work() / "inputs.json", inputs.dump());
  ASSERT_TRUE(python(quote(kHelper) +
                     " poses --checkpoint ckpt --inputs inputs.json --out python_poses.json"));
  const nlohmann::json expected = read_json(work() / "python_poses.json");
  ASSERT_EQ(expected["single"].size(), kCases.size());

  auto policy = load_plugin_policy(kPlugin, "module=" + module);
  EXPECT_EQ(policy->info().name, "ego_status_mlp");
  double spread = 0.0;  // the poses differ between observations: the comparison is not vacuous
  for (std::size_t k = 0; k < kCases.size(); ++k) {
    const Plan plan = policy->plan(observation(kCases[k]));
    ASSERT_EQ(plan.poses.size(), 8u);
    EXPECT_DOUBLE_EQ(plan.interval_s, 0.5);
    const auto& single = expected["single"][k];
    const auto& batched = expected["batched"][k];
    ASSERT_EQ(single.size(), 24u);
    for (int i = 0; i < 8; ++i) {
      const double got[3] = {plan.poses[i].x, plan.poses[i].y, plan.poses[i].heading};
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(got[j], single[3 * i + j].get<double>(), 1e-5) << "case " << k << " pose " << i;
        EXPECT_NEAR(got[j], batched[3 * i + j].get<double>(), 1e-5)
            << "case " << k << " pose " << i;
        spread += std::abs(got[j] - expected["single"][0][3 * i + j].get<double>());
      }
    }
  }
  EXPECT_GT(spread, 1.0);
  // The sidecar records the checkpoint the Python agent reports.
  const nlohmann::json sidecar = read_json(module + ".json");
  EXPECT_EQ(sidecar["checkpoint_sha256"], expected["checkpoint_sha256"]);
  EXPECT_EQ(sidecar["trained"], false);
}

TEST(TorchscriptPolicy, DescribesItselfFromTheSidecar) {
  auto policy = load_plugin_policy(kPlugin, "module=" + mlp_module() + "\nthreads=1");
  const PolicyInfo& info = policy->info();
  EXPECT_EQ(info.name, "ego_status_mlp");
  EXPECT_EQ(info.abi_version, 2u);
  EXPECT_EQ(info.inputs, 0u);
  EXPECT_TRUE(info.thread_safe);
  EXPECT_TRUE(info.sensors.empty());  // ego status only: nothing is rendered for it
  EXPECT_EQ(info.source, kPlugin);
}

TEST(TorchscriptPolicy, ConcurrentPlansOnOneHandleEqualSerialOnes) {
  auto policy = load_plugin_policy(kPlugin, "module=" + mlp_module());
  std::vector<Plan> serial;
  for (const Case& c : kCases) serial.push_back(policy->plan(observation(c)));
  constexpr int kThreads = 4, kRounds = 20;
  std::vector<int> mismatches(kThreads, 0), failures(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r) {
        const std::size_t k = (t + r) % kCases.size();
        try {
          const Plan plan = policy->plan(observation(kCases[k]));
          for (int i = 0; i < 8; ++i) {
            if (std::abs(plan.poses[i].x - serial[k].poses[i].x) > 1e-9 ||
                std::abs(plan.poses[i].y - serial[k].poses[i].y) > 1e-9 ||
                std::abs(plan.poses[i].heading - serial[k].poses[i].heading) > 1e-9) {
              ++mismatches[t];
            }
          }
        } catch (const std::exception&) {
          ++failures[t];
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(mismatches[t], 0) << "thread " << t;
    EXPECT_EQ(failures[t], 0) << "thread " << t;
  }
}

TEST(TorchscriptPolicy, ExtraInputsArrivePassedInTheSidecarsOrder) {
  ASSERT_TRUE(python(quote(kHelper) + " probe --out probe.pt"));
  auto policy = load_plugin_policy(kPlugin, "module=" + (work() / "probe.pt").string());
  const PolicyInfo& info = policy->info();
  EXPECT_EQ(info.name, "probe");
  EXPECT_TRUE(info.sensors.transfuser_camera);
  EXPECT_TRUE(info.sensors.lidar_histogram);
  EXPECT_FALSE(info.sensors.bev_semantic);
  EXPECT_EQ(info.sensors.lidar_frames, 0);

  Observation obs = observation(kCases[2]);
  obs.ego_history[1].ay = 0.75;
  std::vector<std::uint8_t> rgb(256 * 1024 * 3);
  for (int row = 0; row < 256; ++row) {
    for (int col = 0; col < 1024; ++col) {
      for (int c = 0; c < 3; ++c)
        rgb[(row * 1024 + col) * 3 + c] = (row * 7 + col * 3 + c * 11) % 256;
    }
  }
  std::vector<float> histogram(256 * 256);
  double histogram_sum = 0.0;
  for (std::size_t i = 0; i < histogram.size(); ++i) {
    histogram[i] = static_cast<float>(i % 17) / 16.0f;
    histogram_sum += histogram[i];
  }
  // Without the targets it asked for, the plan fails with a reason (inputs in forward's order).
  const auto plan_error = [&] {
    try {
      policy->plan(obs);
    } catch (const PolicyError& e) {
      return std::string(e.what());
    }
    return std::string("planned without its inputs");
  };
  std::string err = plan_error();
  EXPECT_NE(err.find("no lidar_histogram (asked for with S2SIM_FEATURE_LIDAR_HISTOGRAM)"),
            std::string::npos)
      << err;
  obs.sensors.lidar_histogram = histogram;
  err = plan_error();
  EXPECT_NE(err.find("no transfuser_camera"), std::string::npos) << err;
  obs.sensors.transfuser_camera = rgb;

  const Plan plan = policy->plan(obs);
  ASSERT_EQ(plan.poses.size(), 8u);
  EXPECT_DOUBLE_EQ(plan.interval_s, 0.25);
  for (int f = 0; f < 4; ++f) {  // ego_history [1, 4, 7]: x, heading and ay of every frame
    EXPECT_FLOAT_EQ(plan.poses[f].x, static_cast<float>(obs.ego_history[f].pose.x)) << f;
    EXPECT_FLOAT_EQ(plan.poses[f].y, static_cast<float>(obs.ego_history[f].pose.heading)) << f;
    EXPECT_FLOAT_EQ(plan.poses[f].heading, static_cast<float>(obs.ego_history[f].ay)) << f;
  }
  EXPECT_NEAR(plan.poses[4].x, histogram_sum, 1e-6 * histogram_sum);
  EXPECT_FLOAT_EQ(plan.poses[4].y, histogram[10 * 256 + 20]);  // [x bin][y bin]
  EXPECT_DOUBLE_EQ(plan.poses[4].heading, 1256.0);             // shape [1, 1, 256, 256]
  // transfuser_camera [1, 3, 256, 1024] in 0..1, channels first.
  EXPECT_FLOAT_EQ(plan.poses[5].x, rgb[(5 * 1024 + 7) * 3 + 0] / 255.0f);
  EXPECT_FLOAT_EQ(plan.poses[5].y, rgb[(5 * 1024 + 7) * 3 + 2] / 255.0f);
  EXPECT_FLOAT_EQ(plan.poses[5].heading, rgb[(255 * 1024 + 1023) * 3 + 1] / 255.0f);
  // ego_status [1, 8]: vx, vy, ax, ay, command one-hot.
  EXPECT_FLOAT_EQ(plan.poses[6].x, static_cast<float>(kCases[2].vx));
  EXPECT_FLOAT_EQ(plan.poses[6].y, static_cast<float>(kCases[2].vy));
  EXPECT_FLOAT_EQ(plan.poses[6].heading, static_cast<float>(kCases[2].ax));
  EXPECT_DOUBLE_EQ(plan.poses[7].x, 0.0);  // command 1 (straight)
  EXPECT_DOUBLE_EQ(plan.poses[7].y, 1.0);  // command 2 (right)
  EXPECT_DOUBLE_EQ(plan.poses[7].heading, 0.0);
}

TEST(TorchscriptPolicy, MissingModuleAndBadConfigAreRefused) {
  std::string err = load_error("module=/nonexistent/policy.pt");
  EXPECT_NE(err.find("/nonexistent/policy.pt: cannot open the TorchScript module"),
            std::string::npos)
      << err;
  err = load_error("");
  EXPECT_NE(err.find("no module given"), std::string::npos) << err;
  err = load_error("module=x.pt\nspeed=3");
  EXPECT_NE(err.find("unknown config key 'speed' (known: module, threads)"), std::string::npos)
      << err;
  err = load_error("module=x.pt\nthreads=0");
  EXPECT_NE(err.find("expected threads=N with 1 <= N <= 64"), std::string::npos) << err;
}

TEST(TorchscriptPolicy, BadSidecarsAndModulesAreRefusedNamingTheFile) {
  const fs::path dir = work() / "bad";
  fs::create_directories(dir);
  const nlohmann::json good = read_json(mlp_module() + ".json");

  // A sidecar that declares 12 poses for a module returning 8: refused at load.
  fs::copy_file(mlp_module(), dir / "wrong.pt", fs::copy_options::overwrite_existing);
  nlohmann::json wrong = good;
  wrong["num_poses"] = 12;
  write_file(dir / "wrong.pt.json", wrong.dump());
  std::string err = load_error("module=" + (dir / "wrong.pt").string());
  EXPECT_NE(err.find((dir / "wrong.pt").string() +
                     ": forward returned a tensor of shape [1, 8, 3], but the sidecar " +
                     (dir / "wrong.pt.json").string() + " declares num_poses = 12"),
            std::string::npos)
      << err;

  fs::copy_file(mlp_module(), dir / "nosidecar.pt", fs::copy_options::overwrite_existing);
  err = load_error("module=" + (dir / "nosidecar.pt").string());
  EXPECT_NE(err.find((dir / "nosidecar.pt.json").string() + ": cannot open the module's sidecar"),
            std::string::npos)
      << err;

  fs::copy_file(mlp_module(), dir / "badjson.pt", fs::copy_options::overwrite_existing);
  write_file(dir / "badjson.pt.json", "{\"name\": \"x\",");
  err = load_error("module=" + (dir / "badjson.pt").string());
  EXPECT_NE(err.find((dir / "badjson.pt.json").string() + ": not valid JSON"), std::string::npos)
      << err;

  fs::copy_file(mlp_module(), dir / "nointerval.pt", fs::copy_options::overwrite_existing);
  nlohmann::json no_interval = good;
  no_interval.erase("interval_s");
  write_file(dir / "nointerval.pt.json", no_interval.dump());
  err = load_error("module=" + (dir / "nointerval.pt").string());
  EXPECT_NE(err.find("nointerval.pt.json: key 'interval_s' is missing"), std::string::npos) << err;

  nlohmann::json bad_input = good;
  bad_input["inputs"] = {"ego_status", "radar"};
  fs::copy_file(mlp_module(), dir / "radar.pt", fs::copy_options::overwrite_existing);
  write_file(dir / "radar.pt.json", bad_input.dump());
  err = load_error("module=" + (dir / "radar.pt").string());
  EXPECT_NE(err.find("radar.pt.json: key 'inputs' has unknown input 'radar'"), std::string::npos)
      << err;

  // A file that is not TorchScript: torch's own reason, after the file's name.
  write_file(dir / "garbage.pt", "not a zip archive");
  write_file(dir / "garbage.pt.json", good.dump());
  err = load_error("module=" + (dir / "garbage.pt").string());
  EXPECT_NE(err.find((dir / "garbage.pt").string() + ": cannot load the TorchScript module: "),
            std::string::npos)
      << err;

  // A sidecar declaring an extra input the module's forward does not take: torch's error text.
  nlohmann::json extra = good;
  extra["inputs"] = {"ego_status", "ego_history"};
  fs::copy_file(mlp_module(), dir / "extra.pt", fs::copy_options::overwrite_existing);
  write_file(dir / "extra.pt.json", extra.dump());
  err = load_error("module=" + (dir / "extra.pt").string());
  EXPECT_NE(err.find((dir / "extra.pt").string() + ": forward failed: "), std::string::npos) << err;
}

TEST(TorchscriptPolicy, NanWeightsFailThePlanWithNan) {
  ASSERT_FALSE(mlp_module().empty());
  ASSERT_TRUE(python(quote(kHelper) + " nan --checkpoint ckpt --work nan_ckpt --out nan.pt"));
  const std::string module = (work() / "nan.pt").string();
  auto policy = load_plugin_policy(kPlugin, "module=" + module);
  try {
    policy->plan(observation(kCases[1]));
    ADD_FAILURE() << "a NaN plan was accepted";
  } catch (const PolicyError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(module + ": forward returned NaN in pose 1"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace s2sim::policy
