// What named a fault: a set of evidence bits, one definition for the identifier, the
// FaultReport (idl/fault.idl ActuatorFault.evidence) and the judge's summary.
#pragma once

#include <cstdint>
#include <string>

namespace vtol {

enum FaultEvidence : std::uint32_t {
  kEvidenceNone = 0,
  kEvidenceFeedback = 1u << 0,        // the actuator's own feedback disagreed with its command
  kEvidenceWrenchResidual = 1u << 1,  // the body wrench residual's change fitted its signature
  kEvidenceDetectorAlarm = 1u << 2,   // a detector pair alarmed with it (started or corroborated the fit)
  kEvidenceTold = 1u << 3,            // the scenario told it (known mode): no identification
};

// "feedback", "wrench_residual+detector_alarm", ...; "none" for no bit.
inline std::string evidence_text(std::uint32_t evidence) {
  static const struct { std::uint32_t bit; const char* name; } kNames[] = {
      {kEvidenceFeedback, "feedback"}, {kEvidenceWrenchResidual, "wrench_residual"},
      {kEvidenceDetectorAlarm, "detector_alarm"}, {kEvidenceTold, "told"}};
  std::string out;
  for (const auto& n : kNames) {
    if (evidence & n.bit) out += (out.empty() ? "" : "+") + std::string(n.name);
  }
  return out.empty() ? "none" : out;
}

}  // namespace vtol
