// Reads and checks a scenario file (see scenario_definition.hpp).
#include "vtol/scenario/scenario_definition.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "vtol/common/paths.hpp"

namespace vtol::scenario {

namespace {

std::string existing_file(const ConfigNode& node, const std::string& key) {
  const std::string path = config_path(node.get_string(key));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) node.fail(key, "no such file: " + path);
  return path;
}

GroupQualityBounds parse_group_quality(const ConfigNode& n) {
  n.allow_only({"max_pre_failure_tv_per_s", "max_post_recovery_tv_per_s", "max_tv_ratio", "max_spread", "max_on_limit_fraction"});
  GroupQualityBounds b;
  const auto optional_in = [&](const char* key, double lo, double hi, std::optional<double>& out) {
    if (n.has(key)) out = n.get_double_in(key, lo, hi);
  };
  optional_in("max_pre_failure_tv_per_s", 0.0, 1e6, b.max_pre_failure_tv_per_s);
  optional_in("max_post_recovery_tv_per_s", 0.0, 1e6, b.max_post_recovery_tv_per_s);
  optional_in("max_tv_ratio", 0.0, 1e6, b.max_tv_ratio);
  optional_in("max_spread", 0.0, 1e6, b.max_spread);
  optional_in("max_on_limit_fraction", 0.0, 1.0, b.max_on_limit_fraction);
  return b;
}

CommandQualityCriteria parse_command_quality(const ConfigNode& n) {
  n.allow_only({"pre_failure_start_s", "limit_tolerance_fraction", "rotors", "tilts", "surfaces"});
  CommandQualityCriteria c;
  if (n.has("pre_failure_start_s")) c.pre_failure_start_s = n.get_double_in("pre_failure_start_s", 0.0, 3600.0);
  if (n.has("limit_tolerance_fraction")) c.limit_tolerance_fraction = n.get_double_in("limit_tolerance_fraction", 0.0, 0.1);
  for (int g = 0; g < kActuatorGroupCount; ++g) {
    const char* name = group_name(static_cast<ActuatorGroup>(g));
    if (n.has(name)) c.groups[g] = parse_group_quality(n[name]);
  }
  return c;
}

ScenarioCriteria parse_criteria(const ConfigNode& n) {
  n.allow_only({"max_attitude_error_deg", "max_altitude_loss_m", "max_cross_track_m", "max_final_position_error_m",
                 "max_recovery_time_s", "require_mission_complete", "settle_band_fraction", "settle_window_s", "settle_smoothing_s",
                 "settled_attitude_error_deg", "recovery_window_end_s", "settle_min_thrust_fraction", "settle_min_airspeed_mps",
                 "command_quality"});
  ScenarioCriteria c;
  c.max_attitude_error_deg = n.get_double_in("max_attitude_error_deg", 0.1, 180.0);
  c.max_altitude_loss_m = n.get_double_in("max_altitude_loss_m", 0.0, 1e4);
  c.max_cross_track_m = n.get_double_in("max_cross_track_m", 0.0, 1e4);
  c.max_final_position_error_m = n.get_double_in("max_final_position_error_m", 0.0, 1e4);
  if (n.has("max_recovery_time_s")) c.max_recovery_time_s = n.get_positive("max_recovery_time_s");
  c.require_mission_complete = n.get_bool_or("require_mission_complete", true);
  if (n.has("settle_band_fraction")) c.settle_band_fraction = n.get_double_in("settle_band_fraction", 1e-4, 0.5);
  if (n.has("settle_window_s")) c.settle_window_s = n.get_double_in("settle_window_s", 0.1, 60.0);
  if (n.has("settle_smoothing_s")) c.settle_smoothing_s = n.get_double_in("settle_smoothing_s", 0.0, 10.0);
  if (n.has("settled_attitude_error_deg")) {
    c.settled_attitude_error_deg = n.get_double_in("settled_attitude_error_deg", 0.1, c.max_attitude_error_deg);
  }
  if (n.has("recovery_window_end_s")) c.recovery_window_end_s = n.get_positive("recovery_window_end_s");
  if (n.has("settle_min_thrust_fraction")) c.settle_min_thrust_fraction = n.get_double_in("settle_min_thrust_fraction", 0.0, 0.5);
  if (n.has("settle_min_airspeed_mps")) c.settle_min_airspeed_mps = n.get_double_in("settle_min_airspeed_mps", 0.0, 100.0);
  if (n.has("command_quality")) c.command_quality = parse_command_quality(n["command_quality"]);
  return c;
}

ScenarioFiles parse_files(const ConfigNode& n) {
  const std::vector<std::string> keys = {"vehicle", "plant", "sensors", "controller", "allocation", "identification", "detection"};
  n.allow_only(keys);
  ScenarioFiles f;
  std::string* fields[] = {&f.vehicle, &f.plant, &f.sensors, &f.controller, &f.allocation, &f.identification, &f.detection};
  for (std::size_t i = 0; i < keys.size(); ++i) *fields[i] = n.has(keys[i]) ? existing_file(n, keys[i]) : config_path(*fields[i]);
  return f;
}

// Only the parts of the sim file the mission has to agree with; the plant reads the rest.
void read_sim_start(const ConfigNode& root, const std::string& sim_file, ScenarioDefinition& out) {
  const ConfigNode sim = ConfigNode::load_file(sim_file);
  out.sim_duration_s = sim.get_positive("duration_s");
  const ConfigNode initial = sim["initial"];
  const std::string trim = initial.get_string_or("trim", "none");
  if (initial.get_bool_or("on_ground", false)) {
    out.start = StartRegime::kOnGround;
  } else if (trim == "hover") {
    out.start = StartRegime::kHover;
  } else if (trim == "cruise") {
    out.start = StartRegime::kCruise;
  }
  const control::WaypointAction first = out.mission.waypoints.front().action;
  const bool takeoff = first == control::WaypointAction::kTakeoff;
  const bool wing_borne = first == control::WaypointAction::kCruise || first == control::WaypointAction::kBackTransition;
  if (takeoff != (out.start == StartRegime::kOnGround)) {
    root.fail("mission", takeoff ? "starts with takeoff but the sim file does not start on the ground"
                                 : "the sim file starts on the ground: the mission must start with takeoff");
  }
  if (out.start == StartRegime::kCruise && !wing_borne) root.fail("mission", "the sim file starts in cruise: the first waypoint must be wing-borne (cruise or back_transition)");
  if (out.start == StartRegime::kHover && wing_borne) root.fail("mission", "the sim file starts in hover: the first waypoint must be rotor-borne");
}

}  // namespace

ScenarioDefinition parse_scenario_definition(const ConfigNode& root) {
  root.allow_only({"name", "description", "sim", "duration_s", "files", "mission", "criteria"});
  ScenarioDefinition d;
  d.source_file = root.file();
  d.name = root.get_string("name");
  if (d.name.empty()) root.fail("name", "must not be empty");
  d.description = root.get_string("description");
  d.sim_file = existing_file(root, "sim");
  if (root.has("duration_s")) d.duration_s = root.get_double_in("duration_s", 0.1, 3600.0);
  if (root.has("files")) {
    d.files = parse_files(root["files"]);
  } else {
    d.files = parse_files(ConfigNode::parse("{}", root.file()));
  }
  d.mission = control::parse_mission(root["mission"]);
  d.criteria = parse_criteria(root["criteria"]);
  read_sim_start(root, d.sim_file, d);
  return d;
}

ScenarioDefinition load_scenario_definition(const std::string& path) {
  return parse_scenario_definition(ConfigNode::load_file(path));
}

std::string scenario_file_for(const std::string& name) { return config_path("config/scenarios/" + name + ".yaml"); }

}  // namespace vtol::scenario
