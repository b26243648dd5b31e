// vtol-plant: the DART plant as a process, and the clock of the lockstep protocol.
//
//   vtol-plant --scenario config/sim/X.yaml [--vehicle F] [--plant config/sim/plant.yaml]
//              [--mode lockstep|realtime] [--lockstep sensing,controller,allocator | none]
//              [--control-rate-hz 250] [--duration S] [--lockstep-timeout S] [--wait-readers N]
//              [--lockstep-observers detector_roll,... | none] [--id plant]
//
// --lockstep-observers: waited for at every step like --lockstep, but one whose StepAck
// writer is gone (its process died) is dropped and the run goes on (bus::LockstepBarrier).
// vehicle + plant config + scenario -> TiltrotorPlant -> PlantNode (topics). Prints `ready`
// once its endpoints exist; exits 0 at the end of the scenario or on SIGTERM, 1 when
// lockstep components stay silent, 2 on a bad flag or file (naming the field).
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "plant_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"

namespace {

constexpr const char* kDefaultLockstep = "sensing,controller,allocator";

std::vector<std::string> component_list(const std::string& text, const std::string& flag = "lockstep") {
  std::vector<std::string> names;
  if (text == "none") return names;
  std::set<std::string> seen;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) throw vtol::UsageError("--" + flag + ": empty component name in '" + text + "'");
    if (!seen.insert(name).second) throw vtol::UsageError("--" + flag + ": '" + name + "' listed twice");
    names.push_back(name);
  }
  if (names.empty()) throw vtol::UsageError("--" + flag + ": give component names or 'none'");
  return names;
}

double positive_flag(const vtol::CommandLine& args, const std::string& flag, double fallback) {
  const double v = args.get_double(flag, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) throw vtol::UsageError("--" + flag + " must be > 0");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-plant", [&] {
    using namespace vtol;
    const CommandLine args(argc, argv,
                           {"scenario", "vehicle", "plant", "mode", "lockstep", "control-rate-hz", "duration", "lockstep-timeout", "wait-readers",
                            "lockstep-observers", "id"});
    if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
    const auto vehicle = vehicle::load_vehicle(config_path(args.get("vehicle", vehicle::kDefaultVehicleFile)));
    const ConfigNode plant_root = ConfigNode::load_file(config_path(args.get("plant", sim::kDefaultPlantFile)));
    sim::PlantConfig plant_config = sim::parse_plant_config(plant_root, vehicle);
    if (args.has("control-rate-hz")) {
      const double rate = positive_flag(args, "control-rate-hz", plant_config.control_rate_hz);
      const double ratio = plant_config.physics_rate_hz / rate;
      if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
        throw UsageError("--control-rate-hz must divide the physics rate of " + std::to_string(plant_config.physics_rate_hz) + " Hz");
      }
      plant_config.control_rate_hz = rate;
    }
    sim::Scenario scenario = sim::load_scenario(config_path(args.require("scenario")), vehicle);
    if (args.has("duration")) scenario.duration_s = positive_flag(args, "duration", scenario.duration_s);

    sim::PlantNodeOptions options;
    options.id = args.get("id", "plant");
    const std::string mode = args.get("mode", "lockstep");
    if (mode != "lockstep" && mode != "realtime") throw UsageError("--mode must be lockstep or realtime, got '" + mode + "'");
    options.mode = mode == "realtime" ? sim::ClockMode::kRealtime : sim::ClockMode::kLockstep;
    options.lockstep_components = component_list(args.get("lockstep", kDefaultLockstep));
    options.lockstep_observers = component_list(args.get("lockstep-observers", "none"), "lockstep-observers");
    for (const auto& o : options.lockstep_observers) {
      for (const auto& c : options.lockstep_components) {
        if (o == c) throw UsageError("--lockstep-observers: '" + o + "' is in --lockstep too");
      }
    }
    options.duration_s = scenario.duration_s;
    options.wait_readers = static_cast<int>(args.get_int("wait-readers", 0));
    if (options.wait_readers < 0) throw UsageError("--wait-readers must be >= 0");
    options.config = sim::parse_plant_node_config(plant_root);
    options.command_loss = sim::parse_command_loss_config(plant_root);
    if (args.has("lockstep-timeout")) options.config.give_up_after_s = positive_flag(args, "lockstep-timeout", 1.0);

    sim::TiltrotorPlant plant(vehicle, plant_config, scenario);
    bus::Participant participant;
    sim::PlantNode node(participant, plant, options);
    std::printf("ready\n");
    std::fflush(stdout);
    return node.run();
  });
}
