// Loads a scenario's files (see scenario_setup.hpp).
#include "vtol/scenario/scenario_setup.hpp"

#include <cmath>
#include <stdexcept>

namespace vtol::scenario {

ScenarioSetup load_scenario_setup(const ScenarioDefinition& definition) {
  ScenarioSetup s;
  s.definition = definition;
  const ScenarioFiles& f = definition.files;
  s.vehicle = vehicle::load_vehicle(f.vehicle);
  s.plant = sim::load_plant_config(f.plant, s.vehicle);
  s.sim = sim::load_scenario(definition.sim_file, s.vehicle);
  s.faults = fault_schedule_of(s.sim, s.vehicle);
  s.sim.duration_s = definition.run_duration_s();
  s.sensors = sensing::load_sensor_config(f.sensors);
  s.controller = control::load_controller_config(f.controller, s.vehicle);
  s.allocation = allocation::load_allocation_config(f.allocation);
  s.identification = identification::load_identification_config(f.identification);
  s.detection = detection::load_detector_setup(ConfigNode::load_file(f.detection)["detector"]);

  const double plant_dt_s = 1.0 / s.plant.control_rate_hz;
  if (std::abs(s.controller.dt_s - plant_dt_s) > 1e-9) {
    throw ConfigError(f.controller, 0, "dt_s", "differs from the plant's control period " + std::to_string(plant_dt_s) + " s");
  }
  if (std::abs(s.allocation.control_period_s - plant_dt_s) > 1e-9) {
    throw ConfigError(f.allocation, 0, "control_period_s",
                      "differs from the plant's control period " + std::to_string(plant_dt_s) + " s");
  }
  return s;
}

ScenarioSetup load_scenario_setup(const std::string& scenario_file) {
  return load_scenario_setup(load_scenario_definition(scenario_file));
}

}  // namespace vtol::scenario
