// What named a fault: a set of evidence bits, one definition for the identifier, the
// FaultReport (idl/fault.idl ActuatorFault.evidence) and the judge's summary.
#pragma once

#include <algorithm>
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

struct EvidenceName {
  std::uint32_t bit;
  const char* name;
};
inline constexpr EvidenceName kEvidenceNames[] = {{kEvidenceFeedback, "feedback"},
                                                  {kEvidenceWrenchResidual, "wrench_residual"},
                                                  {kEvidenceDetectorAlarm, "detector_alarm"},
                                                  {kEvidenceTold, "told"}};

// "feedback", "wrench_residual+detector_alarm", ...; "none" for no bit.
inline std::string evidence_text(std::uint32_t evidence) {
  std::string out;
  for (const EvidenceName& n : kEvidenceNames) {
    if (evidence & n.bit) out += (out.empty() ? "" : "+") + std::string(n.name);
  }
  return out.empty() ? "none" : out;
}

// The bits of such a text; false when a part names no evidence.
inline bool evidence_from_text(const std::string& text, std::uint32_t& evidence) {
  evidence = kEvidenceNone;
  if (text == "none") return true;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('+', start), text.size());
    const std::string part = text.substr(start, end - start);
    bool known = false;
    for (const EvidenceName& n : kEvidenceNames) {
      if (part == n.name) {
        evidence |= n.bit;
        known = true;
      }
    }
    if (!known) return false;
    start = end + 1;
  }
  return true;
}

}  // namespace vtol
