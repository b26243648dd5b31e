// What happened to an actuator, one definition for every component: same order and values
// as FaultKind of idl/common.idl (checked where the IDL is mapped, components/common/src/idl_enums.cpp).
#pragma once

namespace vtol {

enum class FaultKind {
  kNone = 0,  // healthy (an entry that changes nothing)
  kLoss = 1,  // value = remaining efficiency 0..1 (rotor thrust or surface); 0 = lost
  kLock = 2,  // value = stuck angle, rad (tilt servo or surface)
};

}  // namespace vtol
