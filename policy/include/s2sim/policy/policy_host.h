#pragma once

// Serving an in-process policy (a built-in or a plugin) over the remote-policy protocol
// (docs/protocol.md): what `s2sim policy-host` does, and what `--isolate` runs in a child.

#include <functional>
#include <map>
#include <string>

#include <s2sim/policy/frame_socket.h>
#include <s2sim/policy/plan_validation.h>
#include <s2sim/policy/policy.h>

namespace s2sim::policy {

struct PolicyHostOptions {
  bool once = false;                // serve one connection, then return
  bool allow_non_loopback = false;  // --allow-remote
  int max_batch = 8;                // what the hello offers (1..1024)
  TrajectorySampling sampling;      // what the hello announces (informational)
  // The policy's configuration as the host was given it: a client hello whose non-empty config
  // differs is refused (the policy was made before any client connected).
  std::map<std::string, std::string> config;
  // Called once the listener is bound, with its address (the real port for tcp:...:0).
  std::function<void(const remote::Address&)> on_listening;
};

// Why `policy` cannot be served over the protocol, or "" if it can. Refused: the built-ins that
// read the scene's ground truth (`human`, `pdm_closed`: Observation::world is null remotely), the
// BEV semantic map input bit (S2SIM_INPUT_BEV_SEMANTIC_MAP: the protocol carries no map raster),
// and plugins asking for S2SIM_INPUT_PRIVILEGED_MAP: the protocol has no drivable-area query, so
// their in_drivable_area callback could only answer "outside". The built-in idm_lane_follow asks
// for the privileged map but reads only its centreline and stops, so it is served. The ABI v1
// camera and LiDAR bits are served: the host asks for the matching sensors (all eight NAVSIM
// cameras for S2SIM_INPUT_ALL_CAMERAS) and rebuilds Observation::images from them.
std::string unservable_reason(const PolicyInfo& info);

// Binds `address` (refusing a non-loopback TCP address unless allowed: InputError), then serves
// connections one after another (only one with `once`): hello, plan / reply, shutdown / bye. A
// policy that cannot be served is refused with an `error` to the client's hello (and InputError
// before binding, so a supervising s2sim sees the host exit before listening). Observations of a
// batch are planned concurrently when the policy is thread-safe, in order otherwise; a
// PolicyError or any exception becomes that observation's error. Returns 0 after a `shutdown`
// (with `once`), 1 if the client went away without one or broke the protocol.
int serve_policy(Policy& policy, const remote::Address& address, const PolicyHostOptions& options);

}  // namespace s2sim::policy
