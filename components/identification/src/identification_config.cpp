// Reads config/identification/*.yaml into IdentificationConfig (see the header).
#include "vtol/identification/identification_config.hpp"

#include <algorithm>
#include <initializer_list>
#include <vector>

namespace vtol::identification {

namespace {

// The keys every residual path has (trigger and fit); `extra` are the block's own.
ResidualConfig parse_residual(const ConfigNode& r, const std::string& block, std::vector<std::string> extra) {
  std::vector<std::string> keys = {"window_s", "force_scale_n", "moment_scale_nm", "baseline_time_constant_s",
                                   "baseline_delay_s", "trigger_threshold", "trigger_persistence_s", "fit_window_s",
                                   "max_fit_window_s", "min_explained_fraction", "min_confidence",
                                   "lock_range_margin_rad", "loss_efficiency_margin", "rearm_hold_s", "wind_hypotheses", "resume_after_dropped_fit", "further_fault"};
  keys.insert(keys.end(), extra.begin(), extra.end());
  r.allow_only(keys);
  ResidualConfig rc;
  rc.block = block;
  // The ring buffers of the residual hold at most 1 s of 250 Hz samples (wrench_residual.hpp).
  rc.window_s = r.get_double_in("window_s", 0.008, 1.0);
  rc.force_scale_n = r.get_vector3("force_scale_n");
  rc.moment_scale_nm = r.get_vector3("moment_scale_nm");
  if (!(rc.force_scale_n.minCoeff() > 0.0) || !rc.force_scale_n.allFinite()) r.fail("force_scale_n", "every entry must be positive");
  if (!(rc.moment_scale_nm.minCoeff() > 0.0) || !rc.moment_scale_nm.allFinite()) r.fail("moment_scale_nm", "every entry must be positive");
  rc.baseline_time_constant_s = r.get_positive("baseline_time_constant_s");
  rc.baseline_delay_s = r.get_double_in("baseline_delay_s", 0.0, 1.0);
  rc.trigger_threshold = r.get_positive("trigger_threshold");
  rc.trigger_persistence_s = r.get_positive("trigger_persistence_s");
  rc.fit_window_s = r.get_positive("fit_window_s");
  rc.max_fit_window_s = r.get_positive("max_fit_window_s");
  if (rc.max_fit_window_s < rc.fit_window_s) r.fail("max_fit_window_s", "must be at least fit_window_s");
  rc.min_explained_fraction = r.get_double_in("min_explained_fraction", 0.0, 1.0);
  rc.min_confidence = r.get_double_in("min_confidence", 0.0, 1.0);
  rc.lock_range_margin_rad = r.get_double_in("lock_range_margin_rad", 0.0, 1.0);
  rc.loss_efficiency_margin = r.get_double_in("loss_efficiency_margin", 0.0, 1.0);
  rc.rearm_hold_s = r.get_double_in("rearm_hold_s", 0.0, 60.0);
  rc.wind_hypotheses = r.get_bool("wind_hypotheses");
  rc.resume_after_dropped_fit = r.get_bool("resume_after_dropped_fit");
  const ConfigNode f = r["further_fault"];
  f.allow_only({"fit_window_s", "min_explained_fraction", "min_confidence"});
  rc.further_fault.fit_window_s = f.get_positive("fit_window_s");
  if (rc.further_fault.fit_window_s < rc.fit_window_s || rc.further_fault.fit_window_s > rc.max_fit_window_s) {
    f.fail("fit_window_s", "must lie between the block's fit_window_s and max_fit_window_s");
  }
  rc.further_fault.min_explained_fraction = f.get_double_in("min_explained_fraction", rc.min_explained_fraction, 1.0);
  rc.further_fault.min_confidence = f.get_double_in("min_confidence", rc.min_confidence, 1.0);
  return rc;
}

}  // namespace

IdentificationConfig parse_identification_config(const ConfigNode& root) {
  root.allow_only({"feedback", "residual", "hover_residual", "alarms"});
  IdentificationConfig c;
  c.source_file = root.file();
  const ConfigNode feedback = root["feedback"];
  feedback.allow_only({"rotor_loss", "servo_lock"});

  const ConfigNode rl = feedback["rotor_loss"];
  rl.allow_only({"min_expected_thrust_n", "max_thrust_ratio", "lost_below_ratio", "persistence_s", "value_update"});
  c.rotor_loss.min_expected_thrust_n = rl.get_positive("min_expected_thrust_n");
  c.rotor_loss.max_thrust_ratio = rl.get_double_in("max_thrust_ratio", 0.01, 0.99);
  c.rotor_loss.lost_below_ratio = rl.get_double_in("lost_below_ratio", 0.0, 0.99);
  if (c.rotor_loss.lost_below_ratio > c.rotor_loss.max_thrust_ratio) rl.fail("lost_below_ratio", "must not exceed max_thrust_ratio");
  c.rotor_loss.persistence_s = rl.get_positive("persistence_s");
  c.rotor_loss.value_update = rl.get_double_in("value_update", 1e-4, 1.0);

  const ConfigNode sl = feedback["servo_lock"];
  sl.allow_only({"min_disagreement_rad", "persistence_s", "value_update_rad", "value_time_constant_s"});
  c.servo_lock.min_disagreement_rad = sl.get_positive("min_disagreement_rad");
  c.servo_lock.persistence_s = sl.get_positive("persistence_s");
  c.servo_lock.value_update_rad = sl.get_positive("value_update_rad");
  c.servo_lock.value_time_constant_s = sl.get_positive("value_time_constant_s");

  c.residual = parse_residual(root["residual"], "residual", {"min_airspeed_mps", "aero_fade_start_mps", "aero_fade_full_mps", "wind_time_constant_s"});
  const ConfigNode r = root["residual"];
  ResidualConfig& rc = c.residual;
  rc.min_airspeed_mps = r.get_positive("min_airspeed_mps");
  rc.aero_fade_start_mps = r.get_double_in("aero_fade_start_mps", 0.0, 100.0);
  rc.aero_fade_full_mps = r.get_double_in("aero_fade_full_mps", 0.0, 100.0);
  if (rc.aero_fade_full_mps <= rc.aero_fade_start_mps) r.fail("aero_fade_full_mps", "must exceed aero_fade_start_mps");
  rc.wind_time_constant_s = r.get_double_in("wind_time_constant_s", 0.0, 600.0);

  const std::vector<std::string> gate_keys = {"max_ground_speed_mps", "min_thrust_to_weight", "ground_min_specific_force_ratio",
                                              "contact_min_support_to_weight", "min_height_m",
                                              "height_time_constant_s", "follow_time_constant_s", "follow_duration_s", "follow_settle_s",
                                              "follow_update_rad", "follow_update_efficiency"};
  c.hover_residual = parse_residual(root["hover_residual"], "hover_residual", gate_keys);
  c.hover_residual.aero_fade_start_mps = rc.aero_fade_start_mps;
  c.hover_residual.aero_fade_full_mps = rc.aero_fade_full_mps;
  const ConfigNode h = root["hover_residual"];
  HoverGateConfig& g = c.hover;
  c.residual.max_loss_efficiency = c.hover_residual.max_loss_efficiency = c.rotor_loss.max_thrust_ratio;
  g.max_ground_speed_mps = h.get_positive("max_ground_speed_mps");
  if (g.max_ground_speed_mps >= rc.min_airspeed_mps) h.fail("max_ground_speed_mps", "must be below residual.min_airspeed_mps");
  g.min_thrust_to_weight = h.get_double_in("min_thrust_to_weight", 0.1, 2.0);
  g.ground_min_specific_force_ratio = h.get_double_in("ground_min_specific_force_ratio", 0.1, 2.0);
  g.contact_min_support_to_weight = h.get_double_in("contact_min_support_to_weight", 1.0, 100.0);
  g.min_height_m = h.get_double_in("min_height_m", 0.0, 1000.0);
  g.height_time_constant_s = h.get_positive("height_time_constant_s");
  g.follow_time_constant_s = h.get_positive("follow_time_constant_s");
  g.follow_duration_s = h.get_double_in("follow_duration_s", 0.0, 60.0);
  g.follow_settle_s = h.get_positive("follow_settle_s");
  g.follow_update_rad = h.get_positive("follow_update_rad");
  g.follow_update_efficiency = h.get_double_in("follow_update_efficiency", 1e-4, 1.0);

  const ConfigNode a = root["alarms"];
  a.allow_only({"enabled", "window_s", "start_fraction"});
  AlarmFusionConfig& af = c.alarms;
  af.enabled = a.get_bool("enabled");
  af.window_s = a.get_double_in("window_s", 0.0, 10.0);
  af.start_fraction = a.get_double_in("start_fraction", 0.0, 1.0);
  return c;
}

IdentificationConfig load_identification_config(const std::string& path) {
  return parse_identification_config(ConfigNode::load_file(path));
}

}  // namespace vtol::identification
