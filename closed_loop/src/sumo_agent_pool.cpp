#include "s2sim/closed_loop/sumo_agent_pool.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/policy/frame_socket.h>
#include <s2sim/scenarios/episode_store.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/sim/binary_fields.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::closed_loop {

// The worker is a fork of this process running the same binary, so trivially copyable structs
// (EgoState, AgentState) cross the socket as their bytes.
static_assert(std::is_trivially_copyable_v<sim::EgoState>);
static_assert(std::is_trivially_copyable_v<AgentState>);

namespace {

enum class Message : std::uint8_t {
  kStart = 1,  // scene bytes, log bytes ("" = the scene's own log)
  kStep,       // the ego now
  kEnd,
  kAgents,  // reply: [unrestored objects, on start] and the agents now
  kInputError,
  kError,
  kSpawn,  // to the zygote: a new worker
};

// A reply that does not parse is a bug of this file, not bad input.
void check_read(const sim::BinaryReader& r) {
  if (!r.ok()) throw std::runtime_error("sumo agents worker: malformed message");
}

// Messages are frames of the policy protocol's socket (policy/frame_socket.h): the kind, then
// the payload. No deadline: a worker may take as long as SUMO takes, and one that dies closes
// its end.
constexpr double kNoDeadline = -1.0;
constexpr std::size_t kMaxMessageBytes = std::size_t{1} << 31;

// false: the other end has gone.
bool send_message(policy::remote::FrameSocket& socket, Message kind, std::string_view payload) {
  std::vector<std::uint8_t> frame(1 + payload.size());
  frame[0] = static_cast<std::uint8_t>(kind);
  if (!payload.empty()) std::memcpy(frame.data() + 1, payload.data(), payload.size());
  try {
    socket.send_frame(frame, kNoDeadline);
    return true;
  } catch (const policy::remote::ConnectionError&) {
    return false;
  }
}

bool receive_message(policy::remote::FrameSocket& socket, Message& kind, std::string& payload) {
  try {
    const std::vector<std::uint8_t> frame = socket.receive_frame(kMaxMessageBytes, kNoDeadline);
    kind = static_cast<Message>(frame[0]);
    payload.assign(reinterpret_cast<const char*>(frame.data()) + 1, frame.size() - 1);
    return true;
  } catch (const policy::remote::ConnectionError&) {
    return false;
  }
}

std::string agents_reply(const BackgroundAgents& agents, bool with_unrestored) {
  sim::BinaryWriter b;
  if (with_unrestored) {
    const std::vector<UnrestoredObject> unrestored = agents.unrestored();
    b.pod(static_cast<std::uint32_t>(unrestored.size()));
    for (const UnrestoredObject& u : unrestored) {
      b.str(u.token);
      b.str(u.reason);
    }
  }
  const std::span<const AgentState> now = agents.current();
  b.pods(std::vector<AgentState>(now.begin(), now.end()));
  return b.take();
}

// SUMO ends the process with exit() on some errors. The worker says so itself: the handlers
// it inherited from the parent would otherwise speak for it (the evaluation's unexpected-exit
// guard blames a policy).
void report_worker_exit(int status, void*) {
  char line[192];
  const int n = std::snprintf(line, sizeof line,
                              "s2sim: SUMO called exit(%d) in the sumo agents worker process (pid "
                              "%d); the episode it was running is lost\n",
                              status, static_cast<int>(::getpid()));
  if (n > 0) {
    [[maybe_unused]] const ssize_t written =
        ::write(STDERR_FILENO, line, static_cast<std::size_t>(n));
  }
  ::_exit(1);
}

// The worker's loop: one episode's SumoAgents at a time, until the parent closes the socket.
[[noreturn]] void serve(int fd, const SumoWorldLookup& lookup) {
  ::on_exit(report_worker_exit, nullptr);  // runs before the inherited handlers
  policy::remote::FrameSocket socket(fd);
  std::unique_ptr<scenarios::Scene> scene;
  std::unique_ptr<scenarios::EpisodeLog> log;
  std::unique_ptr<SumoAgents> agents;
  Message kind{};
  std::string payload;
  while (receive_message(socket, kind, payload)) {
    Message reply = Message::kAgents;
    std::string body;
    try {
      sim::BinaryReader r(payload);
      if (kind == Message::kStart) {
        agents.reset();
        const std::string_view scene_bytes = r.view64();
        const std::string_view log_bytes = r.view64();
        check_read(r);
        scene = std::make_unique<scenarios::Scene>(
            scenarios::decode_scene(scene_bytes, "sumo agents worker"));
        log = std::make_unique<scenarios::EpisodeLog>(
            log_bytes.empty() ? scenarios::episode_log_of_scene(*scene)
                              : scenarios::decode_episode_log(log_bytes, scene->token));
        const SumoEpisodeWorld world = lookup(*scene);
        agents = std::make_unique<SumoAgents>(*scene, *log, *world.map, *world.config);
        body = agents_reply(*agents, true);
      } else if (kind == Message::kStep && agents) {
        const auto ego = r.pod<sim::EgoState>();
        check_read(r);
        agents->step(ego);
        body = agents_reply(*agents, false);
      } else if (kind == Message::kEnd) {
        agents.reset();
        continue;  // no reply
      } else {
        throw std::runtime_error("unexpected message " +
                                 std::to_string(static_cast<std::uint32_t>(kind)));
      }
    } catch (const InputError& e) {
      agents.reset();
      reply = Message::kInputError;
      body = e.what();
    } catch (const std::exception& e) {
      agents.reset();
      reply = Message::kError;
      body = e.what();
    }
    if (!send_message(socket, reply, body)) break;
  }
  agents.reset();
  socket.close();
  // Not exit(): the parent's atexit handlers and static destructors are not the worker's.
  ::_exit(0);
}

// A pid with room for one descriptor (SCM_RIGHTS): what the zygote sends for each new worker.
// Built in place: the header points into the object.
struct DescriptorMessage {
  explicit DescriptorMessage(pid_t* pid) : data{pid, sizeof *pid} {
    header.msg_iov = &data;
    header.msg_iovlen = 1;
    header.msg_control = control;
    header.msg_controllen = sizeof control;
  }
  DescriptorMessage(const DescriptorMessage&) = delete;
  DescriptorMessage& operator=(const DescriptorMessage&) = delete;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  iovec data;
  msghdr header{};
};

bool send_descriptor(int socket, int fd, pid_t pid) {
  DescriptorMessage m(&pid);
  cmsghdr* c = CMSG_FIRSTHDR(&m.header);
  c->cmsg_level = SOL_SOCKET;
  c->cmsg_type = SCM_RIGHTS;
  c->cmsg_len = CMSG_LEN(sizeof(int));
  std::memcpy(CMSG_DATA(c), &fd, sizeof fd);
  ssize_t n;
  do {
    n = ::sendmsg(socket, &m.header, MSG_NOSIGNAL);
  } while (n < 0 && errno == EINTR);
  return n == static_cast<ssize_t>(sizeof pid);
}

bool receive_descriptor(int socket, int& fd, pid_t& pid) {
  DescriptorMessage m(&pid);
  ssize_t n;
  do {
    n = ::recvmsg(socket, &m.header, MSG_CMSG_CLOEXEC);
  } while (n < 0 && errno == EINTR);
  const cmsghdr* c = CMSG_FIRSTHDR(&m.header);
  if (n != static_cast<ssize_t>(sizeof pid) || !c || c->cmsg_type != SCM_RIGHTS) return false;
  std::memcpy(&fd, CMSG_DATA(c), sizeof fd);
  return true;
}

// The zygote: a single-threaded copy of the evaluating process, forked before its threads
// work, that forks a worker for each request and hands back the worker's socket. Forking a
// replacement worker from the multi-threaded evaluator itself could copy a lock some other
// thread holds.
[[noreturn]] void run_zygote(int control_fd, const SumoWorldLookup& lookup) {
  ::signal(SIGCHLD, SIG_IGN);  // workers are reaped by the kernel
  policy::remote::FrameSocket control(control_fd);
  Message request{};
  std::string unused;
  while (receive_message(control, request, unused)) {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) break;
    const pid_t zygote = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != zygote) ::_exit(0);
      control.close();
      ::close(sv[0]);
      serve(sv[1], lookup);
    }
    const bool sent = pid > 0 && send_descriptor(control.fd(), sv[0], pid);
    ::close(sv[0]);
    ::close(sv[1]);
    if (!sent) break;
  }
  ::_exit(0);
}

}  // namespace

struct SumoAgentPool::Worker {
  pid_t pid = -1;
  policy::remote::FrameSocket socket;
  bool dead = false;

  // The reply to a request; throws for an error reply or a worker that has gone.
  std::string request(Message kind, const std::string& payload) {
    Message reply{};
    std::string body;
    if (dead || !send_message(socket, kind, payload) || !receive_message(socket, reply, body)) {
      dead = true;
      // SUMO's own assertions abort the process (Debian builds SUMO with them), so a scene can
      // end its worker: that scene's episode is lost, the next one gets a new worker.
      throw InputError(
          "the sumo agents worker process (pid " + std::to_string(pid) +
          ") ended during the episode: SUMO aborted, exited or crashed (its message is "
          "on stderr); a new worker takes the next episode");
    }
    if (reply == Message::kInputError) throw InputError(body);
    if (reply == Message::kError) throw std::runtime_error("sumo agents worker: " + body);
    return body;
  }
};

// Agents whose SUMO runs in a worker: a copy of the worker's answer after each step.
class PooledSumoAgents final : public BackgroundAgents {
 public:
  PooledSumoAgents(SumoAgentPool& pool, SumoAgentPool::Worker* worker,
                   const scenarios::Scene& scene, const scenarios::EpisodeLog* log)
      : pool_(pool), worker_(worker) {
    sim::BinaryWriter b;
    b.str64(scenarios::encode_scene(scene));
    b.str64(log ? scenarios::encode_episode_log(*log) : std::string());
    try {
      const std::string body = worker_->request(Message::kStart, b.take());
      sim::BinaryReader r(body);
      const std::uint32_t n = r.count(8);
      for (std::uint32_t i = 0; i < n; ++i) {
        UnrestoredObject u;
        u.token = r.str();
        u.reason = r.str();
        unrestored_.push_back(std::move(u));
      }
      current_ = r.pods<AgentState>();
      check_read(r);
    } catch (...) {
      pool_.release(worker_);
      throw;
    }
  }

  ~PooledSumoAgents() override {
    if (!worker_->dead) send_message(worker_->socket, Message::kEnd, {});
    pool_.release(worker_);
  }

  std::span<const AgentState> current() const override { return current_; }
  void step(const sim::EgoState& ego_now) override {
    sim::BinaryWriter b;
    b.pod(ego_now);
    const std::string body = worker_->request(Message::kStep, b.take());
    sim::BinaryReader r(body);
    current_ = r.pods<AgentState>();
    check_read(r);
  }
  std::vector<UnrestoredObject> unrestored() const override { return unrestored_; }

 private:
  SumoAgentPool& pool_;
  SumoAgentPool::Worker* worker_;
  std::vector<AgentState> current_;
  std::vector<UnrestoredObject> unrestored_;
};

SumoAgentPool::SumoAgentPool(int processes, SumoWorldLookup lookup) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw std::runtime_error(std::string("sumo agents: socketpair: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  zygote_pid_ = ::fork();
  if (zygote_pid_ < 0) {
    ::close(sv[0]);
    ::close(sv[1]);
    throw std::runtime_error(std::string("sumo agents: fork: ") + std::strerror(errno));
  }
  if (zygote_pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(0);
    // Interrupts are the parent's to handle: it ends the workers by closing their sockets.
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    // The parent's descriptors (a remote policy's socket, the run folder's files) are not the
    // workers': holding them open would hide their closing.
    ::close_range(3, static_cast<unsigned>(sv[1]) - 1, 0);
    ::close_range(static_cast<unsigned>(sv[1]) + 1, ~0U, 0);
    run_zygote(sv[1], lookup);
  }
  ::close(sv[1]);
  zygote_ = std::make_unique<policy::remote::FrameSocket>(sv[0]);
  for (int i = 0; i < std::max(1, processes); ++i) {
    auto w = std::make_unique<Worker>();
    spawn(*w);
    idle_.push_back(w.get());
    workers_.push_back(std::move(w));
  }
}

SumoAgentPool::~SumoAgentPool() {
  for (const auto& w : workers_) {
    w->socket.close();  // the worker reads EOF and exits
  }
  zygote_->close();  // so does the zygote
  if (zygote_pid_ > 0) ::waitpid(zygote_pid_, nullptr, 0);
}

void SumoAgentPool::spawn(Worker& worker) {
  worker.socket.close();
  worker.dead = false;
  int fd = -1;
  pid_t pid = -1;
  if (!send_message(*zygote_, Message::kSpawn, {}) || !receive_descriptor(zygote_->fd(), fd, pid)) {
    throw std::runtime_error("sumo agents: the process that starts the workers has gone");
  }
  worker.socket = policy::remote::FrameSocket(fd);
  worker.pid = pid;
}

std::unique_ptr<BackgroundAgents> SumoAgentPool::agents_for(const scenarios::Scene& scene,
                                                            const scenarios::EpisodeLog* log) {
  Worker* worker = nullptr;
  {
    std::unique_lock lock(mutex_);
    freed_.wait(lock, [&] { return !idle_.empty(); });
    worker = idle_.back();
    idle_.pop_back();
    if (worker->dead) {
      try {
        spawn(*worker);
      } catch (...) {
        idle_.push_back(worker);
        throw;
      }
    }
  }
  return std::make_unique<PooledSumoAgents>(*this, worker, scene, log);
}

void SumoAgentPool::release(Worker* worker) {
  {
    const std::lock_guard lock(mutex_);
    idle_.push_back(worker);
  }
  freed_.notify_one();
}

}  // namespace s2sim::closed_loop
