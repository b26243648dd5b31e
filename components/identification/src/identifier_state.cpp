#include "vtol/identification/identifier_state.hpp"

#include <cmath>

#include "vtol/common/errors.hpp"
#include "vtol/common/fault_evidence.hpp"

namespace vtol::identification {

namespace {

IdentifiedFault parse_fault(const ConfigNode& node, const vehicle::VehicleDescription& vehicle) {
  node.allow_only({"actuator", "kind", "value", "confidence", "detected_time_s", "evidence"});
  IdentifiedFault f;
  f.actuator = vehicle::actuator_named(node, "actuator", vehicle);
  const std::string kind = node.get_string("kind");
  if (!failure_kind_from_name(kind, f.kind)) node["kind"].fail("'" + kind + "' is neither loss nor lock");
  f.value = f.kind == FaultKind::kLoss ? node.get_double_in("value", 0.0, 1.0) : node.get_double_in("value", -M_PI, M_PI);
  f.confidence = node.get_double_in("confidence", 0.0, 1.0);
  f.detected_time_s = node.get_double_in("detected_time_s", 0.0, 1e9);
  const std::string evidence = node.get_string("evidence");
  if (!evidence_from_text(evidence, f.evidence)) node["evidence"].fail("'" + evidence + "' names no evidence");
  return f;
}

}  // namespace

std::string to_yaml(const IdentifierState& state, const vehicle::VehicleDescription& vehicle) {
  std::string out = "time_s: " + yaml_exact(state.time_s) + "\nreport_id: " + std::to_string(state.report_id) + "\nfaults:";
  if (state.faults.count == 0) return out + " []\n";
  out += "\n";
  for (int i = 0; i < state.faults.count; ++i) {
    const IdentifiedFault& f = state.faults.faults[static_cast<std::size_t>(i)];
    out += "  - {actuator: " + vehicle.actuators[static_cast<std::size_t>(f.actuator)].name +
           ", kind: " + fault_kind_name(f.kind) + ", value: " + yaml_exact(f.value) +
           ", confidence: " + yaml_exact(f.confidence) + ", detected_time_s: " + yaml_exact(f.detected_time_s) +
           ", evidence: " + evidence_text(f.evidence) + "}\n";
  }
  return out;
}

IdentifierState parse_identifier_state(const ConfigNode& root, const vehicle::VehicleDescription& vehicle) {
  root.allow_only({"time_s", "report_id", "faults"});
  IdentifierState state;
  state.time_s = root.get_double_in("time_s", 0.0, 1e9);
  state.report_id = static_cast<std::uint64_t>(root.get_int_in("report_id", 0, 1L << 40));
  const ConfigNode faults = root["faults"];
  if (!faults.is_sequence()) faults.fail("a list of faults expected");
  if (faults.size() > static_cast<std::size_t>(kMaxIdentifiedFaults)) {
    faults.fail("at most " + std::to_string(kMaxIdentifiedFaults) + " faults");
  }
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const IdentifiedFault f = parse_fault(faults.at(i), vehicle);
    if (state.faults.find(f.actuator) != nullptr) faults.at(i)["actuator"].fail("the same actuator twice");
    state.faults.faults[static_cast<std::size_t>(state.faults.count++)] = f;
  }
  return state;
}

}  // namespace vtol::identification
