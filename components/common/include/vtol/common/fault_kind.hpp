// What happened to an actuator, one definition for every component: same order and values
// as FaultKind of idl/common.idl (checked where the IDL is mapped, components/common/src/idl_enums.cpp).
#pragma once

#include <string>

namespace vtol {

enum class FaultKind {
  kNone = 0,  // healthy (an entry that changes nothing)
  kLoss = 1,  // value = remaining efficiency 0..1 (rotor thrust or surface); 0 = lost
  kLock = 2,  // value = stuck angle, rad (tilt servo or surface)
};

// "loss", "lock" ("none" for kNone): the names files and logs use.
inline const char* fault_kind_name(FaultKind kind) {
  return kind == FaultKind::kLoss ? "loss" : kind == FaultKind::kLock ? "lock" : "none";
}
// The kind of a name of a failure ("loss" or "lock"); false for any other.
inline bool failure_kind_from_name(const std::string& name, FaultKind& kind) {
  if (name == "loss") kind = FaultKind::kLoss;
  else if (name == "lock") kind = FaultKind::kLock;
  else return false;
  return true;
}

}  // namespace vtol
