// Restarts seen by the judge (see restart_record.hpp).
#include "vtol/scenario/restart_record.hpp"

#include "json_text.hpp"

namespace vtol::scenario {

void RestartRecord::on_plant_time(double plant_time_s, double command_age_s) {
  plant_time_s_ = plant_time_s;
  const double last_fresh_s = plant_time_s - command_age_s;
  const bool fresh = command_age_s <= gap_threshold_s_;
  if (!fresh && !command_gap_from_s_) {
    command_gap_from_s_ = last_fresh_s;
    // A restart already heard whose new instance has not yet given an output: it came back
    // faster than the commands went stale (a fast supervisor), and this gap is its.
    for (auto open = open_status_gaps_.begin(); open != open_status_gaps_.end();) {
      RestartEntry& e = restarts_[open->second];
      if (e.time_s > *command_gap_from_s_) { ++open; continue; }  // died after the commands stopped: not its gap
      e.time_s = *command_gap_from_s_;
      e.command_gap = true;
      open_command_gaps_.push_back(open->second);
      open = open_status_gaps_.erase(open);
    }
  }
  if (fresh && command_gap_from_s_) {
    for (std::size_t i : open_command_gaps_) restarts_[i].gap_s = last_fresh_s - *command_gap_from_s_;
    unclaimed_gap_.reset();
    if (open_command_gaps_.empty()) unclaimed_gap_ = ClosedGap{*command_gap_from_s_, last_fresh_s};
    open_command_gaps_.clear();
    command_gap_from_s_.reset();
  }
}

void RestartRecord::on_status(const std::string& component, std::uint64_t writer, bool starting, double stamp_s) {
  const auto known = writer_of_.find(component);
  const bool new_instance = known != writer_of_.end() && known->second != writer;
  writer_of_[component] = writer;
  if (new_instance) {
    const auto last = last_status_s_.find(component);
    RestartEntry e;
    e.component = component;
    const double last_output_s = last != last_status_s_.end() ? last->second : 0.0;
    if (command_gap_from_s_) {
      e.time_s = *command_gap_from_s_;
      e.command_gap = true;
      open_command_gaps_.push_back(restarts_.size());
    } else if (unclaimed_gap_ && unclaimed_gap_->from_s >= last_output_s) {
      // Heard only after the commands came back: the gap that began after it was last heard.
      e.time_s = unclaimed_gap_->from_s;
      e.gap_s = unclaimed_gap_->to_s - unclaimed_gap_->from_s;
      e.command_gap = true;
      unclaimed_gap_.reset();
    } else {
      e.time_s = last_output_s;  // 0: it died before its first step
      open_status_gaps_[component] = restarts_.size();
    }
    restarts_.push_back(e);
    if (last != last_status_s_.end()) last_status_s_.erase(last);  // the new instance's statuses are its own
  }
  if (starting) return;  // stamped 0: not an output
  const auto open = open_status_gaps_.find(component);
  if (open != open_status_gaps_.end()) {
    RestartEntry& e = restarts_[open->second];
    e.gap_s = stamp_s - e.time_s;
    open_status_gaps_.erase(open);
  }
  last_status_s_[component] = stamp_s;
}

void RestartRecord::finish() {
  for (std::size_t i : open_command_gaps_) restarts_[i].gap_s = plant_time_s_ - restarts_[i].time_s;
  for (const auto& open : open_status_gaps_) restarts_[open.second].gap_s = plant_time_s_ - restarts_[open.second].time_s;
  open_command_gaps_.clear();
  open_status_gaps_.clear();
}

std::string RestartRecord::json() const {
  std::string out = "[";
  for (std::size_t i = 0; i < restarts_.size(); ++i) {
    const RestartEntry& e = restarts_[i];
    out += std::string(i ? ", " : "") + "{\"component\": " + json::quoted(e.component) + ", \"time_s\": " + json::number(e.time_s) +
           ", \"gap_s\": " + json::number(e.gap_s) + ", \"gap_of\": " + json::quoted(e.command_gap ? "ActuatorCommand" : "ComponentStatus") +
           "}";
  }
  return out + "]";
}

}  // namespace vtol::scenario
