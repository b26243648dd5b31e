// vtol-identifier: SensorData + ActuatorCommand -> FaultReport (which actuator failed, how,
// at what value), for the allocator.
//
//   vtol-identifier [--config config/identification/tiltrotor.yaml] [--vehicle config/vehicle/tiltrotor.yaml]
//                   [--controller config/control/tiltrotor.yaml] [--fault-state FILE]
//                   [host flags: --id identifier --no-lockstep ...]
//
// --fault-state: the reported fault set is kept in FILE; a restarted identifier takes it over
// and reports it again (identifier_node.hpp).
// The control period is the controller's (dt_s of --controller).
#include "identifier_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/control/controller_config.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-identifier", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"config", "vehicle", "controller", "fault-state"}),
                                 vtol::bus::with_host_switch_flags({}));
    const auto vehicle = vtol::vehicle::load_vehicle(vtol::config_path(args.get("vehicle", vtol::vehicle::kDefaultVehicleFile)));
    const auto config = vtol::identification::load_identification_config(
        vtol::config_path(args.get("config", vtol::identification::kDefaultIdentificationFile)));
    const auto controller = vtol::control::load_controller_config(
        vtol::config_path(args.get("controller", vtol::control::kDefaultControllerFile)), vehicle);
    vtol::bus::Participant participant;
    vtol::identification::IdentifierNode node(participant, vehicle, config, controller.dt_s,
                                              vtol::bus::host_options(args, "identifier"), args.get("fault-state"));
    return node.run();
  });
}
