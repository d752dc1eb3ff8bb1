// A policy behind the remote-policy protocol (docs/protocol.md, "What s2sim does around it"):
// one dispatcher thread batches the plan() calls of all evaluation threads, talks to the server
// and, when the server dies, hangs, closes the connection or sends a malformed reply, restarts it
// (a server s2sim started) or reconnects (one it did not), retrying the observations in flight
// once.

#include "s2sim/policy/remote_policy.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/policy/frame_socket.h>
#include <s2sim/policy/remote_protocol.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/version.h>

extern char** environ;

namespace s2sim::policy {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// Seconds as the messages print them: "60 s", "2.5 s".
std::string seconds_text(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t pos = text.find(from); pos != std::string::npos;
       pos = text.find(from, pos + to.size())) {
    text.replace(pos, from.size(), to);
  }
}

// What a wait status says, for messages: "exited with status 2", "died (signal 9)".
std::string status_text(int status, bool through_shell) {
  if (WIFSIGNALED(status)) return "died (signal " + std::to_string(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    // /bin/sh reports a command killed by signal n as status 128 + n.
    if (through_shell && code > 128 && code < 128 + 65) {
      return "died (signal " + std::to_string(code - 128) + ")";
    }
    return "exited with status " + std::to_string(code);
  }
  return "stopped";
}

// A failure of the conversation that costs the connection (and restarts a started server).
struct ConversationFailure {
  std::string reason;
};

// True while a process of group pgid is alive (not a zombie). /bin/sh -c runs the server as its
// child, and reaping the shell does not mean the server's sockets are closed yet: a restarted
// server's client could otherwise connect to the dying server's listener.
bool group_alive(pid_t pgid) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    std::string stat;
    if (!std::getline(in, stat)) continue;
    // "pid (comm) state ppid pgrp ...": comm may hold spaces and parentheses.
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    char state = 0;
    long ppid = 0, pgrp = 0;
    if (!(rest >> state >> ppid >> pgrp)) continue;
    if (pgrp == pgid && state != 'Z' && state != 'X') return true;
  }
  return false;
}

void wait_for_group_exit(pid_t pgid) {
  // SIGKILLed processes are gone within milliseconds; the bound is for an unreaped or
  // uninterruptible one, which must not hang the run.
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (group_alive(pgid) && Clock::now() < until) {
    ::kill(-pgid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// A process s2sim started: its own process group, reaped exactly once.
class ServerProcess {
 public:
  ServerProcess() = default;
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  ~ServerProcess() { kill_now(); }

  // argv[0] is the program (for /bin/sh: "/bin/sh", "-c", command).
  void start(const std::vector<std::string>& argv, const std::string& address) {
    // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
    std::vector<std::string> env_strings;
    for (char** e = environ; e && *e; ++e) {
      if (std::strncmp(*e, "S2SIM_POLICY_ADDRESS=", 21) != 0) env_strings.emplace_back(*e);
    }
    env_strings.push_back("S2SIM_POLICY_ADDRESS=" + address);
    std::vector<char*> envp, args;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> argv_copy = argv;
    for (auto& s : argv_copy) args.push_back(s.data());
    args.push_back(nullptr);
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0)
      throw InputError(std::string("cannot start the policy server: fork: ") +
                       std::strerror(errno));
    if (pid == 0) {
      ::setpgid(0, 0);
      // A clean slate: no blocked signals (threads of s2sim may block some), default actions.
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      for (const int sig : {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD}) {
        ::signal(sig, SIG_DFL);
      }
      // The server's stdout goes where its stderr goes (s2sim's stderr): s2sim's stdout carries
      // the run's table.
      ::dup2(STDERR_FILENO, STDOUT_FILENO);
      ::execve(args[0], args.data(), envp.data());
      static const char kMessage[] = "s2sim: cannot execute the policy server\n";
      [[maybe_unused]] auto n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also in the parent, so kill(-pid) works right away
    pid_ = pid;
    status_.reset();
  }

  bool running() const { return pid_ > 0 && !status_; }
  pid_t pid() const { return pid_; }

  // The wait status if the process has exited (reaping it), else nullopt.
  std::optional<int> poll() {
    if (pid_ <= 0) return status_;
    if (status_) return status_;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      status_ = status;
      // Whatever the server left behind in its group goes too.
      ::kill(-pid_, SIGKILL);
      wait_for_group_exit(pid_);
    }
    return status_;
  }

  // Waits up to timeout_s for the process to exit by itself.
  std::optional<int> wait_for(double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      if (auto s = poll()) return s;
      if (Clock::now() >= until) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  void signal_group(int sig) {
    if (running()) ::kill(-pid_, sig);
  }

  // SIGKILL to the whole group, reap the leader and wait for the rest of the group to be gone.
  void kill_now() {
    if (!running()) return;
    ::kill(-pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    status_ = status;
    wait_for_group_exit(pid_);
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

class RemotePolicy final : public Policy {
 public:
  explicit RemotePolicy(const RemotePolicyOptions& o) : options_(o) {
    if (!o.server_argv.empty() && !o.server_command.empty()) {
      throw InputError("remote policy: give a server command or a server argv, not both");
    }
    started_ = !o.server_argv.empty() || !o.server_command.empty();
    std::string address_text = o.address;
    if (address_text.empty()) {
      if (!started_) throw InputError("remote policy: no address to connect to");
      std::string pattern = (fs::temp_directory_path() / "s2sim-policy-XXXXXX").string();
      if (!::mkdtemp(pattern.data())) {
        throw InputError("cannot make a folder for the policy server's socket in " +
                         fs::temp_directory_path().string() + ": " + std::strerror(errno));
      }
      temp_dir_ = pattern;
      address_text = "unix:" + (fs::path(temp_dir_) / "policy.sock").string();
    }
    try {
      address_ = remote::parse_address(address_text);
    } catch (const std::invalid_argument& e) {
      cleanup_temp_dir();
      throw InputError(std::string("remote policy address: ") + e.what());
    }
    if (!remote::is_loopback(address_) && !o.allow_non_loopback) {
      cleanup_temp_dir();
      throw InputError("remote policy address " + address_.text() +
                       " is not on the loopback interface; the protocol has no authentication or "
                       "encryption (pass --allow-remote to use it anyway)");
    }
    if (started_) {
      if (!o.server_argv.empty()) {
        argv_ = o.server_argv;
        for (std::string& a : argv_) replace_all(a, "{address}", address_.text());
        for (std::size_t i = 0; i < o.server_argv.size(); ++i) {
          command_text_ += (i ? " " : "") + o.server_argv[i];
        }
      } else {
        std::string command = o.server_command;
        replace_all(command, "{address}", address_.text());
        argv_ = {"/bin/sh", "-c", command};
        command_text_ = o.server_command;
      }
    }
    try {
      connect_and_greet(/*first=*/true);
    } catch (...) {
      server_.kill_now();
      cleanup_temp_dir();
      throw;
    }
    first_hello_ = hello_;
    max_batch_ = std::max(1, hello_.max_batch);

    info_.name = hello_.policy;
    info_.abi_version = 2;
    info_.inputs = hello_.inputs;
    info_.thread_safe = true;
    info_.own_deadline = true;
    info_.sensors = hello_.sensors;
    info_.source = started_ ? command_text_ : "remote:" + kind_text();
    RemotePolicyInfo remote;
    remote.address_kind = kind_text();
    remote.protocol = hello_.protocol;
    remote.server_command = command_text_;
    remote.max_batch = hello_.max_batch;
    remote.checkpoint_path = hello_.checkpoint_path;
    remote.checkpoint_sha256 = hello_.checkpoint_sha256;
    remote.isolated = !o.server_argv.empty();
    info_.remote = remote;

    dispatcher_ = std::thread([this] { dispatch_loop(); });
  }

  ~RemotePolicy() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    queue_cv_.notify_all();
    if (dispatcher_.joinable()) dispatcher_.join();
    // SIGTERM 5 s and SIGKILL 10 s after the shutdown was sent, the wait for the bye included.
    const auto shutdown_sent = Clock::now();
    const auto left_until = [&](double s) {
      return std::max(0.0, s - std::chrono::duration<double>(Clock::now() - shutdown_sent).count());
    };
    if (socket_.is_open()) {
      try {
        socket_.send_frame(remote::encode_shutdown(), 2.0);
        remote::decode_bye(socket_.receive_frame(remote::kMaxReplyFrameBytes, left_until(5.0)));
      } catch (const std::exception& e) {
        spdlog::debug("policy server: no bye after shutdown: {}", e.what());
      }
      socket_.close();
    }
    if (started_ && server_.running()) {
      if (!server_.wait_for(left_until(5.0))) {
        spdlog::warn("policy server did not exit 5 s after shutdown; sending SIGTERM");
        server_.signal_group(SIGTERM);
        if (!server_.wait_for(left_until(10.0))) {
          spdlog::warn("policy server did not exit 10 s after shutdown; sending SIGKILL");
          server_.kill_now();
        }
      }
    }
    server_.kill_now();
    cleanup_temp_dir();
  }

  const PolicyInfo& info() const override { return info_; }

  Plan plan(const Observation& observation) override {
    auto call = std::make_shared<Call>();
    call->observation = &observation;
    {
      std::unique_lock lock(mutex_);
      if (!gave_up_message_.empty()) throw PolicyUnavailable(gave_up_message_);
      if (stopping_) throw PolicyUnavailable("policy server: the run is shutting down");
      queue_.push_back(call);
    }
    queue_cv_.notify_one();
    std::unique_lock lock(mutex_);
    done_cv_.wait(lock, [&] { return call->done; });
    if (call->plan) return std::move(*call->plan);
    if (call->unavailable) throw PolicyUnavailable(call->error);
    throw PolicyError(call->error);
  }

 private:
  struct Call {
    const Observation* observation = nullptr;
    bool done = false;  // guarded by mutex_
    std::optional<Plan> plan;
    std::string error;
    bool unavailable = false;   // the server could not be asked (not the policy's answer)
    std::string first_failure;  // dispatcher only: why the first attempt failed
  };
  using CallPtr = std::shared_ptr<Call>;

  std::string kind_text() const {
    return address_.kind == remote::Address::Kind::kUnix ? "unix" : "tcp";
  }

  void cleanup_temp_dir() {
    if (temp_dir_.empty()) return;
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);
    temp_dir_.clear();
  }

  void complete(const CallPtr& call, std::optional<Plan> plan, std::string error,
                bool unavailable = false) {
    {
      std::lock_guard lock(mutex_);
      call->plan = std::move(plan);
      call->error = std::move(error);
      call->unavailable = unavailable;
      call->done = true;
    }
    done_cv_.notify_all();
  }

  // Starts the server (if s2sim supervises it), connects and exchanges hellos. Throws InputError.
  void connect_and_greet(bool first) {
    socket_.close();
    const double patience = std::max(0.0, options_.start_timeout_s);
    const auto until = Clock::now() + std::chrono::duration<double>(patience);
    if (started_) {
      server_.kill_now();
      server_.start(argv_, address_.text());
      while (true) {
        if (const auto status = server_.poll()) {
          throw InputError("policy server " + status_text(*status, options_.server_argv.empty()) +
                           " before listening: " + command_text_);
        }
        const double left = std::chrono::duration<double>(until - Clock::now()).count();
        if (left <= 0) {
          server_.kill_now();
          throw InputError("policy server did not accept a connection on " + address_.text() +
                           " within " + seconds_text(patience) +
                           " (--policy-server-start-timeout): " + command_text_);
        }
        try {
          socket_ = remote::FrameSocket::connect(address_, std::min(left, 0.1));
          break;
        } catch (const remote::ConnectionError&) {
          // Not listening yet.
        }
      }
    } else {
      try {
        socket_ = remote::FrameSocket::connect(address_, patience);
      } catch (const remote::ConnectionError& e) {
        throw InputError("cannot connect to the policy server at " + address_.text() + ": " +
                         e.what());
      }
    }
    // The hello may take as long as loading the model does: the start timeout bounds it.
    const double hello_timeout =
        std::max(1.0, std::chrono::duration<double>(until - Clock::now()).count());
    remote::ClientHello client;
    client.client = std::string("s2sim ") + kVersion;
    client.config = options_.config;
    remote::ServerHello hello;
    try {
      socket_.send_frame(remote::encode_client_hello(client), hello_timeout);
      hello = remote::decode_server_hello(
          socket_.receive_frame(remote::kMaxReplyFrameBytes, hello_timeout));
    } catch (const remote::ServerRefused& e) {
      socket_.close();
      throw InputError(std::string("policy server refused the hello: ") + e.what());
    } catch (const remote::DeadlineExceeded&) {
      socket_.close();
      throw InputError("policy server did not answer the hello within " +
                       seconds_text(hello_timeout) + " on " + address_.text());
    } catch (const remote::ConnectionError& e) {
      socket_.close();
      std::string why = e.what();
      if (started_) {
        if (const auto status = server_.wait_for(0.5)) {
          why = status_text(*status, options_.server_argv.empty());
        }
      }
      throw InputError("policy server failed during the hello: " + why);
    } catch (const remote::ProtocolError& e) {
      socket_.close();
      const std::string what = e.what();
      // decode_server_hello refuses another protocol version itself.
      if (what.find("speaks protocol") != std::string::npos) {
        throw InputError("policy server: " + what);
      }
      throw InputError("policy server sent a malformed hello: " + what);
    }
    if (hello.protocol != remote::kProtocolVersion) {
      socket_.close();
      throw InputError("policy server speaks protocol version " + std::to_string(hello.protocol) +
                       ", this s2sim speaks version " + std::to_string(remote::kProtocolVersion));
    }
    if (!first && (hello.policy != first_hello_.policy || hello.inputs != first_hello_.inputs ||
                   !(hello.sensors == first_hello_.sensors))) {
      socket_.close();
      throw InputError("policy server changed its hello after a restart (policy '" + hello.policy +
                       "', was '" + first_hello_.policy + "')");
    }
    hello_ = std::move(hello);
    next_id_ = 1;
  }

  void dispatch_loop() {
    while (true) {
      std::vector<CallPtr> batch;
      {
        std::unique_lock lock(mutex_);
        queue_cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;  // stopping
        // Give the batch a moment to fill.
        const auto until = Clock::now() + std::chrono::duration<double, std::milli>(
                                              std::max(0.0, options_.batch_wait_ms));
        queue_cv_.wait_until(lock, until, [&] {
          return stopping_ || queue_.size() >= static_cast<std::size_t>(max_batch_);
        });
        while (!queue_.empty() && batch.size() < static_cast<std::size_t>(max_batch_)) {
          batch.push_back(std::move(queue_.front()));
          queue_.pop_front();
        }
      }
      process(std::move(batch));
    }
  }

  std::string gave_up_text() const {
    return "policy server: gave up after " + std::to_string(restarts_used_) +
           (restarts_used_ == 1 ? " restart: " : " restarts: ") + last_reason_;
  }

  void give_up() {
    std::lock_guard lock(mutex_);
    gave_up_message_ = gave_up_text();
  }

  // Brings the connection back (restarting a started server), at most max_restarts times per
  // run. False once they are used up.
  bool recover() {
    while (true) {
      if (restarts_used_ >= options_.max_restarts) {
        give_up();
        return false;
      }
      ++restarts_used_;
      const std::string event = fmt::format("{}; {} ({} of {})", last_reason_,
                                            started_ ? "restarting it" : "reconnecting",
                                            restarts_used_, options_.max_restarts);
      spdlog::warn("{}", event);
      if (options_.on_event) options_.on_event(event);
      try {
        connect_and_greet(/*first=*/false);
        return true;
      } catch (const std::exception& e) {
        last_reason_ = e.what();
        server_.kill_now();
      }
    }
  }

  // Why the conversation broke, looking at the server process when it was a connection error.
  std::string connection_reason(const remote::ConnectionError& e) {
    if (started_) {
      // The socket closes while the process exits: give the exit a moment to be reaped.
      if (const auto status = server_.wait_for(0.5)) {
        return "policy server " + status_text(*status, options_.server_argv.empty());
      }
    }
    return std::string("policy server connection failed: ") + e.what();
  }

  void drop_connection() {
    socket_.close();
    if (started_) server_.kill_now();
  }

  void process(std::vector<CallPtr> batch) {
    while (!batch.empty()) {
      if (!socket_.is_open() && !recover()) {
        const std::string message = gave_up_text();
        for (const CallPtr& call : batch) complete(call, std::nullopt, message, true);
        return;
      }
      try {
        exchange(batch);
        return;
      } catch (const ConversationFailure& failure) {
        last_reason_ = failure.reason;
        drop_connection();
      }
      std::vector<CallPtr> retry;
      for (const CallPtr& call : batch) {
        if (call->first_failure.empty()) {
          call->first_failure = last_reason_;
          retry.push_back(call);
        } else if (call->first_failure == last_reason_) {
          complete(call, std::nullopt, last_reason_ + " twice while planning this scene", true);
        } else {
          complete(call, std::nullopt,
                   last_reason_ + " on the retry (first attempt: " + call->first_failure + ")",
                   true);
        }
      }
      batch = std::move(retry);
      if (batch.size() > 1) {
        // Retried one at a time, so the scene that broke the server cannot take the other
        // scenes of its batch down with it a second time.
        for (const CallPtr& call : batch) process({call});
        return;
      }
    }
  }

  // One plan / reply exchange for the batch; completes every call, or throws
  // ConversationFailure (the connection is then unusable).
  void exchange(const std::vector<CallPtr>& batch) {
    std::vector<const Observation*> observations;
    std::vector<std::string> tokens;
    for (const CallPtr& call : batch) {
      observations.push_back(call->observation);
      tokens.push_back(call->observation->scene_token);
    }
    const std::uint64_t id = next_id_++;
    const std::vector<std::uint8_t> payload = remote::encode_plan(id, observations, hello_.inputs);
    const bool deadline = options_.plan_timeout_s > 0;
    const double timeout = deadline ? options_.plan_timeout_s : -1.0;
    const auto sent = Clock::now();
    const std::string late =
        "policy server did not reply within " + seconds_text(timeout) + " (--plan-timeout)";
    std::vector<std::uint8_t> frame;
    try {
      socket_.send_frame(payload, timeout);
      double left = -1.0;
      if (deadline) {
        left = timeout - std::chrono::duration<double>(Clock::now() - sent).count();
        if (left <= 0) throw ConversationFailure{late};
      }
      frame = socket_.receive_frame(remote::kMaxReplyFrameBytes, left);
    } catch (const remote::DeadlineExceeded&) {
      throw ConversationFailure{late};
    } catch (const remote::ConnectionError& e) {
      throw ConversationFailure{connection_reason(e)};
    }
    remote::Reply reply;
    try {
      reply = remote::decode_reply(frame, id, tokens);
    } catch (const remote::ServerRefused& e) {
      // The request failed as a whole; the connection stays usable (unless the error named no
      // request, which only a server that is closing sends).
      if (!e.id) socket_.close();
      if (e.id && *e.id != id) {
        throw ConversationFailure{"policy server sent an error for request " +
                                  std::to_string(*e.id) + " while request " + std::to_string(id) +
                                  " was in flight"};
      }
      for (const CallPtr& call : batch) complete(call, std::nullopt, e.what());
      return;
    } catch (const remote::ProtocolError& e) {
      throw ConversationFailure{std::string("policy server sent a malformed reply: ") + e.what()};
    }
    if (reply.results.size() != batch.size()) {
      throw ConversationFailure{"policy server sent " + std::to_string(reply.results.size()) +
                                " results for " + std::to_string(batch.size()) + " observations"};
    }
    for (std::size_t i = 0; i < batch.size(); ++i) {
      remote::PlanResult& r = reply.results[i];
      if (r.plan) {
        r.plan->aux = std::move(r.aux);
        complete(batch[i], std::move(r.plan), "");
      } else {
        complete(batch[i], std::nullopt, r.error.empty() ? "policy server gave no plan" : r.error);
      }
    }
  }

  RemotePolicyOptions options_;
  bool started_ = false;
  std::string temp_dir_;
  remote::Address address_;
  std::vector<std::string> argv_;
  std::string command_text_;
  PolicyInfo info_;

  // Dispatcher state (and the constructor / destructor, when it is not running).
  ServerProcess server_;
  remote::FrameSocket socket_;
  remote::ServerHello hello_, first_hello_;
  std::uint64_t next_id_ = 1;
  int max_batch_ = 1;
  int restarts_used_ = 0;
  std::string last_reason_;

  std::mutex mutex_;
  std::condition_variable queue_cv_, done_cv_;
  std::deque<CallPtr> queue_;
  bool stopping_ = false;
  std::string gave_up_message_;
  std::thread dispatcher_;
};

}  // namespace

std::unique_ptr<Policy> make_remote_policy(const RemotePolicyOptions& options) {
  return std::make_unique<RemotePolicy>(options);
}

}  // namespace s2sim::policy
