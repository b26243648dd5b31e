// vtol-controller: SensorData -> flight controller -> WrenchSetpoint, ControlSetpoint.
//
//   vtol-controller --mission config/scenarios/X.yaml [--config config/control/tiltrotor.yaml]
//                   [--vehicle config/vehicle/tiltrotor.yaml] [host flags: --id controller --no-lockstep ...]
//                   [--allocation-feedback] [--mission-progress FILE]
//
// --allocation-feedback: the allocator's undelivered moment (AllocationStatus) holds the
// rate integrators (saturation feedback); in lockstep each step then waits for the
// allocation of the step before it, so an allocator must be running.
// The mission is the `mission:` block of the given file (a scenario file).
// --mission-progress: where the mission stands is kept in FILE after every step; a controller
// started with FILE present (restarted by the supervisor) continues the mission from it.
#include "controller_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-controller", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"mission", "config", "vehicle", "mission-progress"}),
                                 vtol::bus::with_host_switch_flags({"allocation-feedback"}));
    const auto vehicle = vtol::vehicle::load_vehicle(vtol::config_path(args.get("vehicle", vtol::vehicle::kDefaultVehicleFile)));
    const auto config = vtol::control::load_controller_config(vtol::config_path(args.get("config", "config/control/tiltrotor.yaml")), vehicle);
    const auto mission_file = vtol::ConfigNode::load_file(vtol::config_path(args.require("mission")));
    auto controller = std::make_unique<vtol::control::FlightController>(config, vehicle,
                                                                         vtol::control::parse_mission(mission_file["mission"]));
    vtol::bus::Participant participant;
    vtol::control::ControllerNode node(participant, std::move(controller), vtol::bus::host_options(args, "controller"),
                                       args.has("allocation-feedback"), args.get("mission-progress"));
    return node.run();
  });
}
