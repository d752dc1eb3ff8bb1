#pragma once

// A policy served by another process over the remote-policy protocol (docs/protocol.md): a
// running server (`--policy remote:ADDRESS`), one s2sim starts and supervises
// (`--policy-server "COMMAND"`), or an in-process policy isolated in a child (`--isolate`).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <s2sim/policy/policy.h>

namespace s2sim::policy {

struct RemotePolicyOptions {
  // Where the server listens: "unix:PATH" or "tcp:HOST:PORT". With a server command and no
  // address, s2sim picks a Unix socket in a fresh temporary folder.
  std::string address;
  // Started with /bin/sh -c, "{address}" replaced and S2SIM_POLICY_ADDRESS set; empty: connect to
  // a server that is already running.
  std::string server_command;
  // Started directly (execv, no shell) instead of server_command; used by --isolate.
  std::vector<std::string> server_argv;
  std::map<std::string, std::string> config;  // sent in the client hello
  double plan_timeout_s = 60.0;               // per request; <= 0: none
  double start_timeout_s = 120.0;             // until a started server accepts a connection
  int max_restarts = 3;                       // restarts (or reconnects) per run
  double batch_wait_ms = 2.0;                 // how long a batch may wait to fill
  bool allow_non_loopback = false;
  // Told about restarts and reconnects (besides the warning on stderr), e.g. for the run's log.
  // Called from the dispatcher thread.
  std::function<void(const std::string&)> on_event;
};

// Connects (starting the server first if asked), exchanges hellos and returns the policy; its
// info() has thread_safe and own_deadline set and `remote` filled in. plan() may be called from
// many threads: calls are batched up to the server's max_batch. A call the server could not
// answer (it died or hung twice, or restarts are used up) throws PolicyUnavailable; a failure
// the server reported for the observation throws PolicyError. Throws InputError when the server
// cannot be started or reached, refuses the hello, or speaks another protocol version.
std::unique_ptr<Policy> make_remote_policy(const RemotePolicyOptions& options);

}  // namespace s2sim::policy
