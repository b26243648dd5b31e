// The `processes:` block of a detection configuration (see detector_processes.hpp).
#include "vtol/detection/detector_processes.hpp"

#include <algorithm>
#include <set>

namespace vtol::detection {

namespace {

// A component name as StepAck and ComponentStatus carry it (string<31>), usable as a
// command-line word and a compose service name.
bool valid_id(const std::string& id) {
  return !id.empty() && id.size() <= 31 &&
         std::all_of(id.begin(), id.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

}  // namespace

std::vector<DetectorProcess> load_detector_processes(const ConfigNode& root, const DetectorBankConfig& bank) {
  std::vector<std::string> names;
  for (const auto& p : bank.pairs) names.push_back(p.name);
  if (!root.has("processes")) return {{"detector", names}};
  const ConfigNode list = root["processes"];
  if (!list.is_sequence() || list.size() == 0) list.fail("must be a non-empty list of {id, pairs}");
  std::vector<DetectorProcess> processes;
  std::set<std::string> ids, hosted;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode entry = list.at(i);
    if (!entry.is_map()) entry.fail("must be {id, pairs}");
    entry.allow_only({"id", "pairs"});
    DetectorProcess p;
    p.id = entry.get_string("id");
    if (!valid_id(p.id)) entry.fail("id", "must be 1-31 characters of a-z, 0-9 and _");
    if (!ids.insert(p.id).second) entry.fail("id", "'" + p.id + "' names two processes");
    const ConfigNode pairs = entry["pairs"];
    if (!pairs.is_sequence() || pairs.size() == 0) entry.fail("pairs", "must be a non-empty list of pair names");
    for (std::size_t j = 0; j < pairs.size(); ++j) {
      const std::string name = pairs.at(j).as_string();
      if (std::find(names.begin(), names.end(), name) == names.end()) pairs.at(j).fail("no pair '" + name + "' in detector.pairs");
      if (!hosted.insert(name).second) pairs.at(j).fail("pair '" + name + "' is hosted twice");
      p.pairs.push_back(name);
    }
    processes.push_back(std::move(p));
  }
  for (const std::string& n : names) {
    if (!hosted.count(n)) list.fail("pair '" + n + "' is hosted by no process");
  }
  return processes;
}

}  // namespace vtol::detection
