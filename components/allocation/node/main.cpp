// vtol-allocator: WrenchSetpoint + SensorData + FaultReport -> ActuatorCommand, AllocationStatus.
//
//   vtol-allocator [--config config/allocation/allocation.yaml] [--vehicle config/vehicle/tiltrotor.yaml]
//                  [--solver ipopt|ipopt_default|ipopt_nlp|active_set|pinv|least_norm] [--no-deadline]
//                  [--state FILE]
//                  [host flags: --id allocator --lockstep-id ID --no-lockstep --status-period S --final-grace S]
//
// --no-deadline: solves run to convergence (or the iteration cap) however long they take.
// Lockstep runs use it: a wall-clock budget would make a run's commands depend on how busy
// the machine is, and lockstep runs must be deterministic. Solve times are still measured.
#include "allocator_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-allocator", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"config", "vehicle", "solver", "state"}),
                                 vtol::bus::with_host_switch_flags({"no-deadline"}));
    const auto vehicle = vtol::vehicle::load_vehicle(vtol::config_path(args.get("vehicle", vtol::vehicle::kDefaultVehicleFile)));
    auto config = vtol::allocation::load_allocation_config(vtol::config_path(args.get("config", "config/allocation/allocation.yaml")));
    if (args.has("no-deadline")) config.solve_budget_us = 1e12;
    vtol::allocation::SolverKind solver = config.solver;
    if (args.has("solver")) {
      using vtol::allocation::SolverKind;
      bool known = false;
      for (SolverKind k : {SolverKind::kIpopt, SolverKind::kIpoptDefault, SolverKind::kIpoptNlp, SolverKind::kActiveSet,
                           SolverKind::kPseudoInverse, SolverKind::kLeastNorm}) {
        if (args.get("solver") == vtol::allocation::solver_name(k)) {
          solver = k;
          known = true;
        }
      }
      if (!known) throw vtol::UsageError("unknown --solver '" + args.get("solver") + "' (ipopt, ipopt_default, ipopt_nlp, active_set, pinv, least_norm)");
    }
    vtol::bus::Participant participant;
    vtol::allocation::AllocatorNode node(participant, vehicle, config, solver, vtol::bus::host_options(args, "allocator"),
                                            args.get("state"));
    return node.run();
  });
}
