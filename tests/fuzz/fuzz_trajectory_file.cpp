// Trajectory files (scoring/src/trajectory_file.cpp, `s2sim score --trajectory`). What parses
// is written back and must parse to the same poses.

#include <s2sim/scoring/trajectory_file.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::scoring;
  const std::string path = s2sim::fuzz::write_input(data, size, "trajectory.json");
  RelativeTrajectory trajectory;
  try {
    trajectory = read_trajectory_file(path);
  } catch (const s2sim::InputError&) {
    return 0;
  }
  const RelativeTrajectory again =
      parse_trajectory(trajectory_file_json(trajectory), "trajectory (written again)");
  if (again.interval_s != trajectory.interval_s || again.poses.size() != trajectory.poses.size()) {
    s2sim::fuzz::property_violated("trajectory file round trip");
  }
  for (std::size_t i = 0; i < again.poses.size(); ++i) {
    const auto& a = again.poses[i];
    const auto& b = trajectory.poses[i];
    if (a.x != b.x || a.y != b.y || a.heading != b.heading) {
      s2sim::fuzz::property_violated("trajectory file round trip (a pose changed)");
    }
  }
  return 0;
}
