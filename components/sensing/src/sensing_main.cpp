// vtol-sensing: the sensor suite as a process.
//
//   vtol-sensing --config config/sensing/sensors.yaml [--vehicle F] [--id sensing]
//                [--lockstep-id sensing] [--expect-setpoints]
//
// VehicleState + ActuatorState (+ ControlSetpoint) -> SensingNode -> SensorData, SignalFrame,
// StepAck. Prints `ready` once its endpoints exist; exits 0 after the plant's final step or
// on SIGTERM, 2 on a bad flag or config file.
#include <cstdio>

#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/sensing/sensing_node.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-sensing", [&] {
    const vtol::CommandLine args(argc, argv, {"config", "vehicle", "id", "lockstep-id"}, {"expect-setpoints"});
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const auto config = vtol::sensing::load_sensor_config(vtol::config_path(args.get("config", vtol::sensing::kDefaultSensorFile)));
    const auto vehicle = vtol::vehicle::load_vehicle(vtol::config_path(args.get("vehicle", vtol::vehicle::kDefaultVehicleFile)));
    vtol::sensing::SensingNodeOptions options;
    options.id = args.get("id", "sensing");
    options.lockstep_id = args.get("lockstep-id", options.id);
    options.expect_setpoints = args.has("expect-setpoints");
    vtol::bus::Participant participant;
    vtol::sensing::SensingNode node(participant, config, vehicle, options);
    std::printf("ready\n");
    std::fflush(stdout);
    return node.run();
  });
}
