// Fuzz target: ControlSetpoint samples through the topic's one codec (vtol::from_message),
// and an accepted setpoint paired with a nominal sensor sample into the SignalFrame the
// detectors receive (pair_signals), which must then be finite wherever it is valid.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "vtol/common/control_setpoint_message.hpp"
#include "vtol/sensing/signal_pairing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vtol::sensing;
  vtol_msg_ControlSetpoint message;
  if (!vtol::fuzz::sample_from_cdr(data, size, vtol_msg_ControlSetpoint_desc, message)) return 0;
  const std::optional<ControlSetpoint> setpoint = vtol::from_message(message);
  if (!setpoint) return 0;
  SensorSample sample;
  sample.attitude_body_to_ned = Eigen::Quaterniond::Identity();
  const vtol::SignalFrame frame = pair_signals(*setpoint, sample);
  for (const vtol::SignalSample& p : frame.signals) {
    if (p.valid && !(std::isfinite(p.commanded) && std::isfinite(p.measured))) std::abort();
  }
  return 0;
}
