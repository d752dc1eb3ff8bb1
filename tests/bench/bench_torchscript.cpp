// Milliseconds per plan of the TorchScript plugin hosting NAVSIM's Ego-Status MLP (a random-init,
// untrained checkpoint written and exported once per run with Debian's Python; nothing trained):
//   OPENBLAS_NUM_THREADS=1 build/tests/bench/bench_torchscript
// Each iteration is one Policy::plan through the C ABI: marshalling, tensor building, forward
// (1 intra-op thread), shape and NaN checks. The threaded variant plans on one handle from 2
// threads at once (thread_safe = 1), as an evaluation with 2 workers does.
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <s2sim/policy/plugin_abi.h>
#include <s2sim/policy/plugin_policy.h>

namespace {

namespace fs = std::filesystem;
using s2sim::policy::Observation;
using s2sim::policy::Policy;

struct Setup {
  fs::path dir;
  std::unique_ptr<Policy> policy;
  Setup() {
    std::string tmpl = (fs::temp_directory_path() / "s2sim_bench_torchscript_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    dir = tmpl;
    const std::string env = "cd '" + dir.string() + "' && PYTHONPATH='" +
                            std::string(S2SIM_SOURCE_DIR) + "/python' '" + S2SIM_PYTHON + "' ";
    for (const std::string args : {"-m s2sim.models.ego_status_mlp init --out ckpt --seed 0",
                                   "-m s2sim.export_torchscript --checkpoint ckpt --out mlp.pt"}) {
      const std::string cmd = env + args + " > /dev/null";
      if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
    }
    policy = s2sim::policy::load_plugin_policy(
        std::string(S2SIM_BINARY_DIR) + "/plugins/torchscript_policy.so",
        "module=" + (dir / "mlp.pt").string());
  }
  ~Setup() {
    policy.reset();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

Observation observation() {
  Observation obs;
  obs.scene_token = "bench";
  obs.ego_history[3].vx = 8.3;
  obs.ego_history[3].ax = -0.4;
  obs.driving_command = {0.f, 1.f, 0.f, 0.f};
  return obs;
}

void BM_TorchscriptEgoMlpPlan(benchmark::State& state) {
  Policy& policy = *setup().policy;
  const Observation obs = observation();
  for (auto _ : state) benchmark::DoNotOptimize(policy.plan(obs));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TorchscriptEgoMlpPlan)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TorchscriptEgoMlpPlan)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(2);

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 0);  // before libtorch's OpenBLAS starts its threads
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
