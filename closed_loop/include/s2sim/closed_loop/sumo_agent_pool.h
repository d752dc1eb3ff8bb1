#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sys/types.h>

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/closed_loop/sumo_agents.h>

namespace s2sim::policy::remote {
class FrameSocket;
}

namespace s2sim::closed_loop {

// What a worker needs besides the scene and its log to start an episode's sumo agents: the map
// and the log's SUMO configuration, valid while the worker lives.
struct SumoEpisodeWorld {
  const maps::Map* map = nullptr;
  const SumoAgentsConfig* config = nullptr;
};

// Called in a worker process for each episode's scene; throws InputError when the scene's log
// cannot be driven by SUMO (no SUMO configuration for it).
using SumoWorldLookup = std::function<SumoEpisodeWorld(const scenarios::Scene& scene)>;

// `sumo` agents for episodes run on several threads. libsumo allows one simulation per process,
// so each of `processes` forked worker processes owns one SumoSession at a time; the agents that
// agents_for() returns are a handle on a worker: each step sends the ego to it and reads back
// the agents (docs/closed_loop.md, "sumo agents"). Episodes are independent of the worker that
// runs them (SUMO starts anew for each), so results do not depend on the number of processes.
//
// The constructor forks a zygote process, which must therefore happen while no other thread of
// the process holds a lock (before parallel work starts); the zygote forks the workers, now and
// whenever one has to be replaced, so they inherit the process's memory (loaded maps) and run
// `lookup` there. Errors: an InputError in a worker (SUMO rejects the ego, a scene without a log)
// is rethrown as an InputError by agents_for() or step(); so is a worker that ends during an
// episode (SUMO's assertions abort the process on some states): that episode is lost, the worker
// is replaced for the next one. Any other error in a worker is a std::runtime_error. Workers end
// when the pool does, or when the evaluating process dies.
class SumoAgentPool {
 public:
  SumoAgentPool(int processes, SumoWorldLookup lookup);
  ~SumoAgentPool();
  SumoAgentPool(const SumoAgentPool&) = delete;
  SumoAgentPool& operator=(const SumoAgentPool&) = delete;

  // The sumo agents of an episode on `scene` and `log` (nullptr: the scene's own log, made in the
  // worker). Blocks until a worker is free; the worker is busy until the agents are destroyed.
  std::unique_ptr<BackgroundAgents> agents_for(const scenarios::Scene& scene,
                                               const scenarios::EpisodeLog* log);

  int processes() const { return static_cast<int>(workers_.size()); }

  struct Worker;  // one process and its socket

 private:
  friend class PooledSumoAgents;
  void release(Worker* worker);
  void spawn(Worker& worker);  // a new process for `worker` (closing its old socket)

  pid_t zygote_pid_ = -1;
  std::unique_ptr<policy::remote::FrameSocket> zygote_;  // requests for new workers
  std::vector<std::unique_ptr<Worker>> workers_;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<Worker*> idle_;
};

}  // namespace s2sim::closed_loop
