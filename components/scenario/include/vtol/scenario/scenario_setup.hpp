// Everything a scenario run reads, loaded and cross-checked once: the definition, the
// vehicle, the plant's physics settings and scenario (sim file), the sensor suite, the
// controller gains and mission, the allocation and identification settings, and the
// failure knowledge.
// Any bad file or field is a ConfigError naming file, line and field.
//
// Built with the plant (VTOL_BUILD_SIM): the sim file is read by the plant's own reader.
#pragma once

#include <string>

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/detection/detection_config.hpp"
#include "vtol/identification/identification_config.hpp"
#include "vtol/scenario/fault_schedule.hpp"
#include "vtol/scenario/scenario_definition.hpp"
#include "vtol/sensing/sensor_config.hpp"
#include "vtol/sim/plant_config.hpp"
#include "vtol/sim/scenario.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario {

struct ScenarioSetup {
  ScenarioDefinition definition;
  vehicle::VehicleDescription vehicle;
  sim::PlantConfig plant;
  sim::Scenario sim;                    // duration replaced by the definition's run duration
  sensing::SensorConfig sensors;
  control::ControllerConfig controller;
  allocation::AllocationConfig allocation;
  identification::IdentificationConfig identification;
  detection::DetectorSetup detection;   // the detector bank of files.detection
  FaultSchedule faults;                 // the sim file's injected faults (the known failure)
};

// Loads every file the definition names. The controller, allocator and plant must agree on
// the control period.
ScenarioSetup load_scenario_setup(const ScenarioDefinition& definition);
ScenarioSetup load_scenario_setup(const std::string& scenario_file);

}  // namespace vtol::scenario
