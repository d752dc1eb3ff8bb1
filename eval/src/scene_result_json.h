#pragma once

#include <nlohmann/json.hpp>

#include <s2sim/eval/open_loop.h>

namespace s2sim::eval {

// A scene's persisted result (journal line, rescore input): everything but the simulated states.
// Doubles are written with round-trip precision, so reading gives the same bits back.
nlohmann::ordered_json scene_result_json(const SceneResult& result);
// Throws InputError naming `source` and the field.
SceneResult parse_scene_result(const nlohmann::json& j, const std::string& source);

}  // namespace s2sim::eval
