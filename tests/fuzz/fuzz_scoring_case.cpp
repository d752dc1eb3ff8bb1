// Scoring cases (scoring/src/scoring_case.cpp, what `s2sim score --case` reads), then scoring
// the case's trajectory with the scorer versions the case allows, as `score` does.

#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/scoring_case.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::scoring;
  const std::string path = s2sim::fuzz::write_input(data, size, "case.json");
  try {
    const ScoringCase sc = read_scoring_case(path);
    for (ScorerVersion version : {ScorerVersion::kNavsimV1, ScorerVersion::kNavsimV2}) {
      if (sc.prepared_for && *sc.prepared_for != version) continue;
      const SceneScorer scorer(sc.context, version);
      (void)scorer.score(sc.trajectory);
    }
  } catch (const s2sim::InputError&) {
  }
  return 0;
}
