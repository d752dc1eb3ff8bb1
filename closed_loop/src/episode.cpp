#include "s2sim/closed_loop/episode.h"

namespace s2sim::closed_loop {

const char* infraction_kind_name(InfractionKind kind) {
  switch (kind) {
    case InfractionKind::kAtFaultCollision:
      return "at_fault_collision";
    case InfractionKind::kCollision:
      return "collision";
    case InfractionKind::kOffDrivableArea:
      return "off_drivable_area";
    case InfractionKind::kAgainstTraffic:
      return "against_traffic";
    case InfractionKind::kSpeeding:
      return "speeding";
  }
  return "unknown";
}

}  // namespace s2sim::closed_loop
