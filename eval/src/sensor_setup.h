#pragma once
// How a run renders sensors for its policy: what the policy needs, with which rig (and the rig
// file's hash, so a resumed run notices an edited rig).

#include <string>

#include <nlohmann/json.hpp>

#include <s2sim/policy/policy.h>
#include <s2sim/sensors/sensor_suite.h>

namespace s2sim::eval {

struct SensorSetup {
  sensors::SensorRequest request;
  sensors::SensorSettings settings;
  std::string rig_sha256;
};

// `rig`: a bundled rig name or a YAML path. Throws InputError for a bad rig or sensors the policy
// asks for that the rig cannot give.
SensorSetup sensor_setup(const std::string& rig, bool distortion, const policy::PolicyInfo& info);

// The manifest's "sensors" section (only runs whose policy asks for sensors have one).
nlohmann::ordered_json sensors_manifest(const SensorSetup& sensors);

}  // namespace s2sim::eval
