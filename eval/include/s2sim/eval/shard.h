#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <s2sim/scenarios/scene_store.h>

namespace s2sim::eval {

// One part of a run split over machines or MPI ranks (`s2sim eval --shard I/N`); count 0 = the
// whole run, unsharded.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 0;
};

// Parses "I/N" (0 <= I < N, 1 <= N <= 100000). `option` names the flag in the InputError.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

// "I/N".
std::string shard_name(const Shard& shard);

// The shard each scene of a selection (in split order) belongs to. A driven sequence (log, ego)
// is never split: NAVSIM v2's extended comfort pairs consecutive scenes of one sequence, and a
// shard that held only half of it would score EC differently from the unsharded run. Sequences,
// numbered in order of their first scene, go round-robin: sequence k to shard k mod N.
std::vector<std::size_t> shard_assignment(const std::vector<scenarios::SceneSummary>& scenes,
                                          std::size_t count);

// The scenes of `shard` in split order; all scenes when the shard's count is 0.
std::vector<scenarios::SceneSummary> scenes_of_shard(
    const std::vector<scenarios::SceneSummary>& scenes, const Shard& shard);

}  // namespace s2sim::eval
