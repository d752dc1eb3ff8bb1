// The remote-policy protocol on loopback (docs/protocol.md): what one observation with a
// 1920x1080 camera costs to encode, and the full round trip (encode, send, the server's decode
// and reply, decode) per observation against an in-process C++ server and against the Python
// reference server (`python3 -m s2sim.serve`), for batches of 1, 8 and 32.
//
//   build/tests/bench/bench_remote --benchmark_min_time=2s
//
// Target: protocol overhead per observation with one 1920x1080 camera on loopback <= 10 ms.

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/policy/frame_socket.h>
#include <s2sim/policy/remote_protocol.h>

extern char** environ;

namespace s2sim::policy::remote {
namespace {

sensors::CameraCalibration front_camera() {
  sensors::CameraCalibration c;
  c.name = "cam_f0";
  c.width_px = 1920;
  c.height_px = 1080;
  c.intrinsics = {1545.0, 0.0, 960.0, 0.0, 1545.0, 560.0, 0.0, 0.0, 1.0};
  c.distortion = {-0.356, 0.173, -0.00045, 0.00012, -0.047};
  c.rotation_cam_to_ego = {0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0};
  c.translation_cam_to_ego_m = {1.64, 0.01, 1.51};
  return c;
}

// One observation as a camera policy gets it: ego history, command and cam_f0 at frame 3.
struct Scene {
  sensors::CameraCalibration calibration = front_camera();
  Observation obs;
  Scene() {
    obs.scene_token = "0123456789abcdef";
    obs.timestamp_us = 1625000000000000;
    for (int i = 0; i < 4; ++i) {
      EgoStatus& e = obs.ego_history[static_cast<std::size_t>(i)];
      e.pose = {-1.5 * 8.0 + 4.0 * i, 0.0, 0.0};
      e.vx = 8.0;
    }
    obs.ego_history[3].pose = {};
    obs.driving_command = {0.f, 1.f, 0.f, 0.f};
    sensors::RenderedCamera cam;
    cam.camera = 0;
    cam.frame = 3;
    cam.calibration = &calibration;
    cam.image.width = 1920;
    cam.image.height = 1080;
    cam.image.rgb.resize(1920u * 1080u * 3u);
    std::uint32_t x = 1;
    for (auto& b : cam.image.rgb) {
      x = x * 1664525u + 1013904223u;
      b = static_cast<std::uint8_t>(x >> 24);
    }
    obs.sensors.cameras.push_back(std::move(cam));
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_EncodePlan(benchmark::State& state) {
  const Observation* batch[] = {&scene().obs};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> payload = encode_plan(1, batch, 0);
    bytes = payload.size();
    benchmark::DoNotOptimize(payload.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["frame_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_EncodePlan)->Unit(benchmark::kMillisecond);

void BM_DecodePlan(benchmark::State& state) {
  const Observation* batch[] = {&scene().obs};
  const std::vector<std::uint8_t> payload = encode_plan(1, batch, 0);
  for (auto _ : state) {
    PlanRequest request = decode_plan(payload);
    benchmark::DoNotOptimize(request.observations.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * payload.size()));
}
BENCHMARK(BM_DecodePlan)->Unit(benchmark::kMillisecond);

// The client side of a conversation: hello, then plan/reply pairs, then shutdown.
class Client {
 public:
  Client(const Address& address, double connect_timeout_s) {
    socket_ = FrameSocket::connect(address, connect_timeout_s);
    ClientHello hello;
    hello.client = "bench_remote";
    socket_.send_frame(encode_client_hello(hello), 10.0);
    server_ = decode_server_hello(socket_.receive_frame(kMaxReplyFrameBytes, 60.0));
  }
  const ServerHello& server() const { return server_; }

  // One plan/reply exchange; false if a result has no plan.
  bool plan(std::span<const Observation* const> batch, std::span<const std::string> tokens) {
    socket_.send_frame(encode_plan(++id_, batch, 0), 60.0);
    const Reply reply = decode_reply(socket_.receive_frame(kMaxReplyFrameBytes, 60.0), id_, tokens);
    for (const PlanResult& r : reply.results) {
      if (!r.plan) {
        error_ = r.error;
        return false;
      }
    }
    return true;
  }
  const std::string& error() const { return error_; }

  void shutdown() {
    socket_.send_frame(encode_shutdown(), 10.0);
    decode_bye(socket_.receive_frame(kMaxReplyFrameBytes, 10.0));
    socket_.close();
  }

 private:
  FrameSocket socket_;
  ServerHello server_;
  std::uint64_t id_ = 0;
  std::string error_;
};

double process_cpu_s() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Batches of `n` copies of the scene (one Observation, n pointers).
void run_round_trips(benchmark::State& state, Client& client) {
  const auto n = static_cast<std::size_t>(state.range(0));
  if (n > static_cast<std::size_t>(client.server().max_batch)) {
    state.SkipWithError("the server's max_batch is smaller than the batch");
    return;
  }
  const std::vector<const Observation*> batch(n, &scene().obs);
  const std::vector<std::string> tokens(n, scene().obs.scene_token);
  const double cpu_start = process_cpu_s();
  for (auto _ : state) {
    if (!client.plan(batch, tokens)) {
      state.SkipWithError(("the server returned no plan: " + client.error()).c_str());
      return;
    }
  }
  const double cpu = process_cpu_s() - cpu_start;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  // CPU of this whole process (client and, for the C++ server, the server thread) per
  // observation: what the round trip costs on an idle machine.
  state.counters["cpu_ms_per_observation"] =
      cpu * 1e3 / static_cast<double>(state.iterations() * n);
  state.counters["ms_per_observation"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n) / 1e3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

std::string bench_socket_path(const char* what) {
  return "/tmp/s2sim_bench_remote_" + std::to_string(::getpid()) + "_" + what + ".sock";
}

// An in-process C++ server: decodes every plan and answers a constant 8-pose plan.
void serve_constant(FrameListener& listener) {
  try {
    FrameSocket s = listener.accept(30.0);
    decode_client_hello(s.receive_frame(kMaxRequestFrameBytes, 30.0));
    ServerHello hello;
    hello.policy = "bench_constant";
    hello.sensors.camera_frames[0] = sensors::kCurrentFrameMask;
    hello.max_batch = kMaxBatch;
    s.send_frame(encode_server_hello(hello), 10.0);
    Plan constant;
    for (int i = 1; i <= 8; ++i) constant.poses.push_back({4.0 * i, 0.0, 0.0});
    for (;;) {
      const std::vector<std::uint8_t> frame = s.receive_frame(kMaxRequestFrameBytes, 60.0);
      if (message_type(frame) == "shutdown") {
        s.send_frame(encode_bye(), 10.0);
        return;
      }
      const PlanRequest request = decode_plan(frame);
      Reply reply;
      reply.id = request.id;
      reply.results.resize(request.observations.size());
      for (PlanResult& r : reply.results) r.plan = constant;
      s.send_frame(encode_reply(reply), 60.0);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench server: %s\n", e.what());
  }
}

void BM_RoundTripCppServer(benchmark::State& state) {
  const Address address = parse_address("unix:" + bench_socket_path("cpp"));
  FrameListener listener = FrameListener::bind(address);
  std::thread server([&] { serve_constant(listener); });
  {
    Client client(address, 10.0);
    run_round_trips(state, client);
    client.shutdown();
  }
  server.join();
}
BENCHMARK(BM_RoundTripCppServer)
    ->Arg(1)
    ->Arg(8)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// `S2SIM_PYTHON -m s2sim.serve ... --once` as a child process.
class PythonServer {
 public:
  explicit PythonServer(const std::string& address) {
    const std::string python_dir = std::string(S2SIM_SOURCE_DIR) + "/python";
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
      if (std::string_view(*e).starts_with("PYTHONPATH=")) continue;
      env.emplace_back(*e);
    }
    const char* old = std::getenv("PYTHONPATH");
    env.push_back("PYTHONPATH=" + python_dir + (old && *old ? ":" + std::string(old) : ""));
    const std::vector<std::string> args = {
        S2SIM_PYTHON,  "-m",
        "s2sim.serve", "s2sim.examples.constant_velocity:ConstantVelocityAgent",
        "--address",   address,
        "--once"};
    std::vector<char*> argv, envp;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    if (::posix_spawn(&pid_, S2SIM_PYTHON, nullptr, nullptr, argv.data(), envp.data()) != 0) {
      pid_ = -1;
    }
  }
  bool started() const { return pid_ > 0; }
  ~PythonServer() {
    if (pid_ <= 0) return;
    for (int i = 0; i < 50; ++i) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t pid_ = -1;
};

void BM_RoundTripPythonServer(benchmark::State& state) {
  if (!std::filesystem::exists(std::filesystem::path(S2SIM_SOURCE_DIR) / "python" / "s2sim")) {
    state.SkipWithError("no python/s2sim in the source tree");
    return;
  }
  const std::string path = bench_socket_path("python");
  const Address address = parse_address("unix:" + path);
  PythonServer server(address.text());
  if (!server.started()) {
    state.SkipWithError("cannot start " S2SIM_PYTHON);
    return;
  }
  try {
    Client client(address, 60.0);
    run_round_trips(state, client);
    client.shutdown();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}
BENCHMARK(BM_RoundTripPythonServer)
    ->Arg(1)
    ->Arg(8)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace s2sim::policy::remote

BENCHMARK_MAIN();
