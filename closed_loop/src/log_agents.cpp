#include <string_view>
#include <vector>

#include "s2sim/closed_loop/background_agents.h"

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
  return mode == AgentsMode::kLog ? "log" : "idm";
}

}  // namespace s2sim::closed_loop
