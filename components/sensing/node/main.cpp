// vtol-sensing: the sensor suite as a process.
//
//   vtol-sensing --config config/sensing/sensors.yaml [--vehicle F] [--expect-setpoints]
//                [--expect-commands]
//                [host flags: --id sensing --lockstep-id sensing --no-lockstep ...]
//
// VehicleState + ActuatorState (+ ControlSetpoint, ActuatorCommand) -> SensingNode ->
// SensorData, SignalFrame, StepAck. Prints `ready` once its endpoints exist; exits 0 after
// the plant's final step or on SIGTERM, 2 on a bad flag or config file.
#include <cstdio>

#include "sensing_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-sensing", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"config", "vehicle"}),
                                 vtol::bus::with_host_switch_flags({"expect-setpoints", "expect-commands"}));
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const auto config = vtol::sensing::load_sensor_config(vtol::config_path(args.get("config", vtol::sensing::kDefaultSensorFile)));
    const auto vehicle = vtol::vehicle::load_vehicle(vtol::config_path(args.get("vehicle", vtol::vehicle::kDefaultVehicleFile)));
    vtol::bus::Participant participant;
    vtol::sensing::SensingNode node(participant, config, vehicle, vtol::bus::host_options(args, "sensing"),
                                    args.has("expect-setpoints"), args.has("expect-commands"));
    return node.run();
  });
}
