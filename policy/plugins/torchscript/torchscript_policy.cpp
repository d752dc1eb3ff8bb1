// torchscript_policy: runs a TorchScript driving policy in-process (libtorch 1.13, CPU).
//
// Config ("key=value" lines, from --policy-config):
//   module=PATH   required: a TorchScript file (torch.jit.save), e.g. written by
//                 `python3 -m s2sim.export_torchscript --checkpoint DIR --out PATH`
//   threads=N     intra-op threads per planning thread (default 1; 1..64)
//
// Next to the module, PATH.json (the "sidecar") describes it:
//   {"format": "s2sim-torchscript-policy", "signature": 1, "name": "ego_status_mlp",
//    "num_poses": 8, "interval_s": 0.5, "inputs": ["ego_status"], "checkpoint_sha256": "..."}
// name, num_poses (1..80) and interval_s (> 0) are required; inputs defaults to ["ego_status"];
// other keys are informational.
//
// Module signature, version 1 (B = batch, always 1 here; all float32, current rear-axle frame):
//   forward(<inputs in the sidecar's order>) -> Tensor[B, num_poses, 3]  (x, y, heading)
//     or a tuple whose first element is that tensor (auxiliary outputs are ignored).
//   Input names:
//     ego_status         Tensor[B, 8]: velocity (vx, vy), acceleration (ax, ay) and the driving
//                        command one-hot (left, straight, right, unknown) of the current frame.
//                        NAVSIM's Ego-Status MLP order (not TransFuser's).
//     ego_history        Tensor[B, 4, 7]: per history frame, oldest first (t = -1.5 .. 0 s):
//                        x, y, heading (relative to now), vx, vy, ax, ay.
//     transfuser_camera  Tensor[B, 3, 256, 1024] in 0..1: TransFuser's stitched l0 | f0 | r0 RGB
//                        (asks s2sim for S2SIM_FEATURE_TRANSFUSER_CAMERA).
//     lidar_histogram    Tensor[B, 1, 256, 256]: TransFuser's LiDAR histogram, [x bin][y bin]
//                        (asks s2sim for S2SIM_FEATURE_LIDAR_HISTOGRAM).
//
// At create the module is loaded, frozen modules are used as they are, and two forwards on zero
// inputs check the output shape against the sidecar (and warm up the profiling executor). Every
// failure (missing or unreadable file, bad sidecar, wrong output shape, NaN or infinite output, a
// torch exception) is reported through last_error with the file's name; nothing is thrown across
// the C ABI. plan() runs under c10::InferenceMode and may run concurrently on one handle
// (thread_safe = 1): a TorchScript module's forward is re-entrant and holds no per-call state.
//
// Threads: at::set_num_threads(threads) is applied once in every thread that plans (the OpenMP
// thread count is per thread). at::set_num_interop_threads is never called (it may be called only
// once per process). If OPENBLAS_NUM_THREADS is unset, OpenBLAS is told to use `threads` threads
// too; on a machine shared by several planning threads set OPENBLAS_NUM_THREADS=1.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <nlohmann/json.hpp>
#include <torch/script.h>

#include <s2sim/policy/plugin_abi.h>

namespace {

constexpr int kSignatureVersion = 1;
constexpr int kMaxPoses = 80;

// Errors of the calls made by this thread (create with a NULL handle, plan on any handle): the
// caller reads last_error right after the failing call on the same thread, and a thread-safe
// plugin must not let one thread's error overwrite another's.
thread_local std::string g_error;

enum class Input { kEgoStatus, kEgoHistory, kTransfuserCamera, kLidarHistogram };

struct InputName {
  const char* name;
  Input input;
};
constexpr InputName kInputs[] = {{"ego_status", Input::kEgoStatus},
                                 {"ego_history", Input::kEgoHistory},
                                 {"transfuser_camera", Input::kTransfuserCamera},
                                 {"lidar_histogram", Input::kLidarHistogram}};

struct TorchPolicy {
  std::string module_path;
  std::string sidecar_path;
  std::string name;
  int num_poses = 8;
  double interval_s = 0.5;
  int threads = 1;
  std::vector<Input> inputs;
  uint32_t targets = 0;  // S2simTarget bits the inputs need
  torch::jit::Module module;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// The message of an exception without libtorch's C++ backtrace.
std::string what(const std::exception& e) {
  if (const auto* c10 = dynamic_cast<const c10::Error*>(&e)) {
    return c10->what_without_backtrace();
  }
  return e.what();
}

std::string shape_string(const at::Tensor& t) {
  std::ostringstream s;
  s << '[';
  for (int64_t i = 0; i < t.dim(); ++i) s << (i ? ", " : "") << t.size(i);
  s << ']';
  return s.str();
}

void apply_threads(int threads) {
  thread_local int applied = 0;
  if (applied == threads) return;
  at::set_num_threads(threads);
  applied = threads;
}

// Reads the sidecar; returns "" or the error.
std::string read_sidecar(TorchPolicy& p) {
  std::ifstream in(p.sidecar_path);
  if (!in) {
    return p.sidecar_path +
           ": cannot open the module's sidecar JSON (written next to the module by "
           "`python3 -m s2sim.export_torchscript`)";
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    return p.sidecar_path + ": not valid JSON: " + e.what();
  }
  if (!j.is_object()) return p.sidecar_path + ": expected a JSON object";
  const auto bad = [&](const std::string& key, const std::string& want) {
    return p.sidecar_path + ": key '" + key + "' " + want;
  };
  if (j.contains("signature")) {
    if (!j["signature"].is_number_integer() || j["signature"].get<int>() != kSignatureVersion) {
      return bad("signature", "is " + j["signature"].dump() + ", this plugin speaks signature " +
                                  std::to_string(kSignatureVersion));
    }
  }
  if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty()) {
    return bad("name", "is missing or not a non-empty string");
  }
  p.name = j["name"].get<std::string>();
  if (!j.contains("num_poses") || !j["num_poses"].is_number_integer() ||
      j["num_poses"].get<int64_t>() < 1 || j["num_poses"].get<int64_t>() > kMaxPoses) {
    return bad("num_poses", "is missing or not an integer in 1.." + std::to_string(kMaxPoses));
  }
  p.num_poses = j["num_poses"].get<int>();
  if (!j.contains("interval_s") || !j["interval_s"].is_number() ||
      !(j["interval_s"].get<double>() > 0.0) || !std::isfinite(j["interval_s"].get<double>())) {
    return bad("interval_s", "is missing or not a positive number");
  }
  p.interval_s = j["interval_s"].get<double>();
  p.inputs.clear();
  if (!j.contains("inputs")) {
    p.inputs.push_back(Input::kEgoStatus);
  } else {
    if (!j["inputs"].is_array() || j["inputs"].empty()) {
      return bad("inputs", "must be a non-empty list of input names");
    }
    for (const auto& v : j["inputs"]) {
      const std::string n = v.is_string() ? v.get<std::string>() : v.dump();
      bool found = false;
      for (const auto& known : kInputs) {
        if (n != known.name) continue;
        for (Input seen : p.inputs) {
          if (seen == known.input) return bad("inputs", "names '" + n + "' twice");
        }
        p.inputs.push_back(known.input);
        found = true;
      }
      if (!found) {
        return bad("inputs", "has unknown input '" + n +
                                 "' (known: ego_status, ego_history, transfuser_camera, "
                                 "lidar_histogram)");
      }
    }
  }
  p.targets = 0;
  for (Input in : p.inputs) {
    if (in == Input::kTransfuserCamera) p.targets |= S2SIM_FEATURE_TRANSFUSER_CAMERA;
    if (in == Input::kLidarHistogram) p.targets |= S2SIM_FEATURE_LIDAR_HISTOGRAM;
  }
  return "";
}

// Builds forward's arguments from an observation (or zeros when obs is NULL); "" or the error.
std::string make_inputs(const TorchPolicy& p, const S2simObservation* obs,
                        std::vector<torch::jit::IValue>& args) {
  args.clear();
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  for (Input in : p.inputs) {
    switch (in) {
      case Input::kEgoStatus: {
        at::Tensor t = torch::zeros({1, 8}, f32);
        if (obs) {
          if (obs->num_history < 1 || !obs->ego_history) return "observation has no ego history";
          const S2simEgoStatus& now = obs->ego_history[obs->num_history - 1];
          float* d = t.data_ptr<float>();
          d[0] = static_cast<float>(now.velocity_mps[0]);
          d[1] = static_cast<float>(now.velocity_mps[1]);
          d[2] = static_cast<float>(now.acceleration_mps2[0]);
          d[3] = static_cast<float>(now.acceleration_mps2[1]);
          for (int i = 0; i < 4; ++i) d[4 + i] = obs->driving_command[i];
        }
        args.emplace_back(std::move(t));
        break;
      }
      case Input::kEgoHistory: {
        at::Tensor t = torch::zeros({1, 4, 7}, f32);
        if (obs) {
          if (obs->num_history != 4 || !obs->ego_history) {
            return "ego_history needs 4 history frames, the observation has " +
                   std::to_string(obs->num_history);
          }
          float* d = t.data_ptr<float>();
          for (int f = 0; f < 4; ++f) {
            const S2simEgoStatus& e = obs->ego_history[f];
            const double v[7] = {e.pose.x,
                                 e.pose.y,
                                 e.pose.heading,
                                 e.velocity_mps[0],
                                 e.velocity_mps[1],
                                 e.acceleration_mps2[0],
                                 e.acceleration_mps2[1]};
            for (int k = 0; k < 7; ++k) d[f * 7 + k] = static_cast<float>(v[k]);
          }
        }
        args.emplace_back(std::move(t));
        break;
      }
      case Input::kTransfuserCamera: {
        if (!obs) {
          args.emplace_back(torch::zeros({1, 3, 256, 1024}, f32));
          break;
        }
        if (!obs->targets || !obs->targets->transfuser_camera) {
          return "the observation has no transfuser_camera (asked for with "
                 "S2SIM_FEATURE_TRANSFUSER_CAMERA)";
        }
        // from_blob does not copy; .to(kFloat32) does, so the const input is never written.
        at::Tensor rgb = torch::from_blob(const_cast<uint8_t*>(obs->targets->transfuser_camera),
                                          {1, 256, 1024, 3}, torch::kUInt8);
        args.emplace_back(rgb.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0f).contiguous());
        break;
      }
      case Input::kLidarHistogram: {
        if (!obs) {
          args.emplace_back(torch::zeros({1, 1, 256, 256}, f32));
          break;
        }
        if (!obs->targets || !obs->targets->lidar_histogram) {
          return "the observation has no lidar_histogram (asked for with "
                 "S2SIM_FEATURE_LIDAR_HISTOGRAM)";
        }
        args.emplace_back(torch::from_blob(const_cast<float*>(obs->targets->lidar_histogram),
                                           {1, 1, 256, 256}, torch::kFloat32)
                              .clone());
        break;
      }
    }
  }
  return "";
}

// Runs forward and checks its output; poses gets num_poses * 3 doubles. "" or the error.
std::string run(TorchPolicy& p, const S2simObservation* obs, bool check_finite,
                std::vector<double>& poses) {
  std::vector<torch::jit::IValue> args;
  if (std::string err = make_inputs(p, obs, args); !err.empty()) return p.module_path + ": " + err;
  torch::jit::IValue result;
  try {
    result = p.module.forward(std::move(args));
  } catch (const std::exception& e) {
    return p.module_path + ": forward failed: " + what(e);
  }
  if (result.isTuple()) {
    const auto& elements = result.toTupleRef().elements();
    if (elements.empty()) return p.module_path + ": forward returned an empty tuple";
    result = elements[0];
  }
  if (!result.isTensor()) {
    return p.module_path + ": forward returned " + result.tagKind() +
           ", expected Tensor[B, num_poses, 3] or a tuple starting with one";
  }
  at::Tensor out = result.toTensor();
  if (out.dim() != 3 || out.size(0) != 1 || out.size(1) != p.num_poses || out.size(2) != 3) {
    return p.module_path + ": forward returned a tensor of shape " + shape_string(out) +
           ", but the sidecar " + p.sidecar_path +
           " declares num_poses = " + std::to_string(p.num_poses) + ", so [1, " +
           std::to_string(p.num_poses) + ", 3] was expected";
  }
  if (!out.is_floating_point()) {
    return p.module_path + ": forward returned a tensor of type " +
           std::string(c10::toString(out.scalar_type())) + ", expected a floating-point one";
  }
  out = out.to(torch::kFloat64).contiguous();
  const double* d = out.data_ptr<double>();
  poses.assign(d, d + 3 * p.num_poses);
  if (check_finite) {
    for (int i = 0; i < 3 * p.num_poses; ++i) {
      if (!std::isfinite(poses[i])) {
        return p.module_path + ": forward returned " + (std::isnan(poses[i]) ? "NaN" : "infinite") +
               " in pose " + std::to_string(i / 3) + " (x, y, heading)[" + std::to_string(i % 3) +
               "]";
      }
    }
  }
  return "";
}

// Parses config and loads the module; "" or the error.
std::string init(TorchPolicy& p, const char* config) {
  std::istringstream lines(config ? config : "");
  std::string line;
  while (std::getline(lines, line)) {
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    const std::string key = trim(line.substr(0, eq));
    const std::string value = eq == std::string::npos ? "" : trim(line.substr(eq + 1));
    if (key == "module" && eq != std::string::npos && !value.empty()) {
      p.module_path = value;
    } else if (key == "threads") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1 || n > 64) {
        return "config line '" + line + "': expected threads=N with 1 <= N <= 64";
      }
      p.threads = static_cast<int>(n);
    } else if (key == "module") {
      return "config line '" + line + "': expected module=PATH";
    } else {
      return "unknown config key '" + key + "' (known: module, threads)";
    }
  }
  if (p.module_path.empty()) {
    return "no module given: pass --policy-config module=PATH (a TorchScript file)";
  }
  p.sidecar_path = p.module_path + ".json";
  if (!std::ifstream(p.module_path)) return p.module_path + ": cannot open the TorchScript module";
  if (std::string err = read_sidecar(p); !err.empty()) return err;

  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) {
    using SetThreads = void (*)(int);
    if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
      set(p.threads);
    }
  }
  apply_threads(p.threads);
  c10::InferenceMode guard;
  try {
    p.module = torch::jit::load(p.module_path, torch::kCPU);
    p.module.eval();
  } catch (const std::exception& e) {
    return p.module_path + ": cannot load the TorchScript module: " + what(e);
  }
  // Two forwards on zero inputs: the output shape must match the sidecar, and the profiling
  // executor has specialised the graph before the first timed plan.
  std::vector<double> poses;
  for (int i = 0; i < 2; ++i) {
    if (std::string err = run(p, nullptr, false, poses); !err.empty()) return err;
  }
  return "";
}

void* ts_create(const char* config) {
  g_error.clear();
  try {
    auto p = std::make_unique<TorchPolicy>();
    if (std::string err = init(*p, config); !err.empty()) {
      g_error = err;
      return nullptr;
    }
    return p.release();
  } catch (const std::exception& e) {
    g_error = what(e);
  } catch (...) {
    g_error = "unknown exception while loading the TorchScript policy";
  }
  return nullptr;
}

int32_t ts_describe(void* handle, S2simPolicyInfo* info) {
  const auto* p = static_cast<const TorchPolicy*>(handle);
  info->name = p->name.c_str();
  info->abi_version = S2SIM_POLICY_ABI_VERSION;
  info->inputs = 0;
  info->thread_safe = 1;
  info->sensors = S2simSensorRequest{};
  info->sensors.targets = p->targets;
  return S2SIM_OK;
}

int32_t ts_plan(void* handle, const S2simObservation* obs, S2simTrajectory* out) {
  auto* p = static_cast<TorchPolicy*>(handle);
  g_error.clear();
  try {
    if (!obs || !out || !out->poses || out->capacity < static_cast<uint32_t>(p->num_poses)) {
      g_error = p->module_path + ": no observation or a trajectory buffer smaller than " +
                std::to_string(p->num_poses) + " poses";
      return S2SIM_ERROR;
    }
    apply_threads(p->threads);
    c10::InferenceMode guard;
    std::vector<double> poses;
    if (std::string err = run(*p, obs, true, poses); !err.empty()) {
      g_error = err;
      return S2SIM_ERROR;
    }
    for (int i = 0; i < p->num_poses; ++i) {
      out->poses[i].x = poses[3 * i];
      out->poses[i].y = poses[3 * i + 1];
      out->poses[i].heading = poses[3 * i + 2];
    }
    out->num_poses = static_cast<uint32_t>(p->num_poses);
    out->interval_s = p->interval_s;
    return S2SIM_OK;
  } catch (const std::exception& e) {
    g_error = p->module_path + ": " + what(e);
  } catch (...) {
    g_error = p->module_path + ": unknown exception";
  }
  return S2SIM_ERROR;
}

const char* ts_last_error(void* /*handle*/) {
  return g_error.c_str();
}

void ts_destroy(void* handle) {
  try {
    delete static_cast<TorchPolicy*>(handle);
  } catch (...) {
  }
}

const S2simPolicyApi kApi = {S2SIM_POLICY_API_HEADER, ts_create, ts_describe, ts_plan,
                             ts_last_error,           ts_destroy};

}  // namespace

extern "C" S2SIM_POLICY_EXPORT const S2simPolicyApi* s2sim_policy_entry(void) {
  return &kApi;
}
