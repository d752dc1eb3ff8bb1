#include "scene_result_json.h"

#include <cmath>

#include <s2sim/scoring/aggregation.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

namespace s2sim::eval {
namespace {

namespace ji = json_input;

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json scene_result_json(const SceneResult& r) {
  nlohmann::ordered_json j;
  j["token"] = r.token;
  j["valid"] = r.valid;
  if (!r.reason.empty()) j["reason"] = r.reason;
  if (r.lost) j["lost"] = true;
  j["interval_s"] = r.interval_s;
  nlohmann::ordered_json poses = nlohmann::ordered_json::array();
  for (const sim::Pose2& p : r.poses) poses.push_back({p.x, p.y, p.heading});
  j["poses"] = std::move(poses);
  if (r.valid) {
    nlohmann::ordered_json scores;
    for (const auto& f : scoring::sub_score_fields()) {
      scores[std::string(f.name)] = number_or_null(r.scores.*f.member);
    }
    j["scores"] = std::move(scores);
    j["human_filtered"] = r.human_filtered;
  }
  j["plan_s"] = r.plan_seconds;
  return j;
}

SceneResult parse_scene_result(const nlohmann::json& j, const std::string& source) {
  SceneResult r;
  r.token = ji::string_value(ji::field(j, "token", source), source + ".token");
  const nlohmann::json& valid = ji::field(j, "valid", source);
  if (!valid.is_boolean()) throw InputError(source + ".valid: expected true or false");
  r.valid = valid.get<bool>();
  if (ji::has_field(j, "reason")) r.reason = ji::string_value(j["reason"], source + ".reason");
  if (ji::has_field(j, "lost")) {
    if (!j["lost"].is_boolean()) throw InputError(source + ".lost: expected true or false");
    r.lost = j["lost"].get<bool>();
  }
  r.interval_s = ji::finite_number(ji::field(j, "interval_s", source), source + ".interval_s");
  r.poses = ji::pose_list(ji::field(j, "poses", source), source + ".poses");
  if (r.valid) {
    const std::string sp = source + ".scores";
    const nlohmann::json& scores = ji::field(j, "scores", source);
    for (const auto& f : scoring::sub_score_fields()) {
      const nlohmann::json& v = ji::field(scores, f.name, sp);
      r.scores.*f.member =
          v.is_null() ? std::nan("") : ji::finite_number(v, sp + "." + std::string(f.name));
    }
    for (const auto& name :
         ji::array_value(ji::field(j, "human_filtered", source), source + ".human_filtered")) {
      r.human_filtered.push_back(ji::string_value(name, source + ".human_filtered[]"));
    }
  }
  if (ji::has_field(j, "plan_s"))
    r.plan_seconds = ji::finite_number(j["plan_s"], source + ".plan_s");
  return r;
}

}  // namespace s2sim::eval
