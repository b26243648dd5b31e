// Which ActuatorCommand drove the actuators to the sample of step k, for the readers that
// model the actuators from their commands (sensing's frame, the identifier).
//
// In lockstep the plant applies command k-1 over the period from k-1 to k. In realtime it
// applies the newest command it holds when the period starts, so command k-1 (computed
// from sample k-1 while the plant stepped on) is mostly in force from k to k+1, a late one
// later still: pairing sample k with command k-1 there puts every healthy actuator a
// period or more ahead of the real one. The plant's output stage says which command it
// applied (ActuatorState.applied_command_step, carried on in SensorData); that one is used
// when held, else the newest held one before it, and without an account (before the first
// command, under a failsafe, a sample from elsewhere) the newest up to k-1.
#pragma once

#include <cstdint>
#include <optional>

namespace vtol::bus {

// `Held`: anything with `const T* newest_up_to(uint64_t)` (bus::StepInput). Null when nothing
// fitting is held: where the plant named a command older than any held, it still drives
// with the one the caller paired last.
template <typename Held>
auto command_in_force(const Held& commands, std::optional<std::uint64_t> applied_step, std::uint64_t step)
    -> decltype(commands.newest_up_to(0)) {
  if (applied_step) return commands.newest_up_to(*applied_step);  // the named one where held
  return step == 0 ? nullptr : commands.newest_up_to(step - 1);
}

// The account a message carries (ActuatorState, SensorData), if it carries one.
template <typename Message>
std::optional<std::uint64_t> applied_command_step(const Message& m) {
  return m.applied_command_known ? std::optional<std::uint64_t>(m.applied_command_step) : std::nullopt;
}

}  // namespace vtol::bus
