#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/sim/input_error.h>

#include "s2sim/closed_loop/background_agents.h"
#include "s2sim/closed_loop/episode_view.h"

namespace s2sim::closed_loop {
namespace {

class LogAgents final : public BackgroundAgents {
 public:
  explicit LogAgents(const scenarios::EpisodeLog& log) : log_(log) { load(); }

  std::span<const AgentState> current() const override { return current_; }

  void step(const sim::EgoState&) override {
    ++sample_;
    load();
  }

 private:
  void load() {
    current_.clear();
    if (sample_ >= log_.num_samples()) return;
    for (std::size_t i = 0; i < log_.objects.size(); ++i) {
      const scenarios::ObjectSample& s = log_.objects[i].samples[static_cast<std::size_t>(sample_)];
      if (!s.present) continue;
      current_.push_back({static_cast<std::uint32_t>(i), {s.x, s.y, s.heading}, s.vx, s.vy});
    }
  }

  const scenarios::EpisodeLog& log_;
  int sample_ = scenarios::kCurrentSample;
  std::vector<AgentState> current_;
};

}  // namespace

std::unique_ptr<BackgroundAgents> make_log_agents(const scenarios::EpisodeLog& log) {
  return std::make_unique<LogAgents>(log);
}

std::string_view agents_mode_name(AgentsMode mode) {
  switch (mode) {
    case AgentsMode::kLog:
      return "log";
    case AgentsMode::kIdm:
      return "idm";
    case AgentsMode::kSumo:
      return "sumo";
  }
  return "?";
}

AgentsMode parse_agents_mode(std::string_view name) {
  if (name == "log") return AgentsMode::kLog;
  if (name == "idm") return AgentsMode::kIdm;
  if (name == "sumo") return AgentsMode::kSumo;
  throw InputError("--agents: '" + std::string(name) + "' is not one of log, idm, sumo");
}

std::unique_ptr<BackgroundAgents> make_background_agents(AgentsMode mode,
                                                         const scenarios::EpisodeLog& log,
                                                         const maps::Map& map) {
  if (mode == AgentsMode::kLog) return make_log_agents(log);
  if (mode == AgentsMode::kSumo) {
    throw std::invalid_argument("make_background_agents: sumo agents come from make_sumo_agents");
  }
  return make_idm_agents(log, map, ego_state_of_sample(log.ego.at(scenarios::kCurrentSample)));
}

}  // namespace s2sim::closed_loop
