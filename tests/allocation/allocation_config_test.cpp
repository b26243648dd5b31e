// The allocation config: the repository file loads, and every error names its field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "vtol/testing/config_text.hpp"

namespace vtol::allocation {
namespace {

std::string repository_config_text() {
  std::ifstream in(kDefaultAllocationFile);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The repository config with one line replaced.
ConfigNode edited(const std::string& from, const std::string& to) {
  return ConfigNode::parse(vtol::testing::with_replaced(repository_config_text(), from, to), "edited.yaml");
}

void expect_field_error(const ConfigNode& root, const std::string& field) {
  try {
    parse_allocation_config(root);
    ADD_FAILURE() << "no error for " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.file(), "edited.yaml");
  }
}

TEST(AllocationConfig, RepositoryFileLoadsWithMomentsBeforeForces) {
  const AllocationConfig c = load_allocation_config(kDefaultAllocationFile);
  EXPECT_EQ(c.solver, SolverKind::kIpopt);
  for (int j = 0; j < 3; ++j) EXPECT_GT(c.axis_priority[3 + j], c.axis_priority[j]);
  EXPECT_GT(c.solve_budget_us, 0.0);
  // The re-linearised pass starts nearer its solution than a step's first solve.
  EXPECT_LT(c.ipopt.relinearised.mu_init, c.ipopt.mu_init);
  EXPECT_LT(c.ipopt.relinearised.warm_start_bound_push, c.ipopt.warm_start_bound_push);
  EXPECT_LT(c.ipopt.relinearised.warm_start_mult_bound_push, c.ipopt.warm_start_mult_bound_push);
}

TEST(AllocationConfig, ErrorsNameTheField) {
  expect_field_error(edited("solver: ipopt ", "solver: simplex "), "solver");
  expect_field_error(edited("    tilt: 1.0\n", "    tilt: -1.0\n"), "cost.trim_weight.tilt");
  expect_field_error(edited("[1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]", "[1.0, 1.0, 100.0]"), "tracking.axis_priority");
  expect_field_error(edited("control_period_s: 0.004", "control_period_s: fast"), "control_period_s");
  expect_field_error(edited("    landing: 1.0\n", "\n"), "trim.thrust_weight_fraction.landing");
  expect_field_error(edited("  linear_solver: dense_ldl     #", "  linear_solver: pardiso     #"), "ipopt.linear_solver");
  expect_field_error(edited("    mu_init: 1.0e-9  ", "    mu_init: 2.0  "), "ipopt.relinearised_start.mu_init");
  expect_field_error(edited("    warm_start_mult_bound_push: 1.0e-9  #", "    #"),
                     "ipopt.relinearised_start.warm_start_mult_bound_push");
  expect_field_error(edited("    transition_to_mc: true\n", "    transition_to_mc: maybe\n"), "weak_actuators.idle_tilt_aim.transition_to_mc");
  expect_field_error(edited("    landing: false\n", "\n"), "weak_actuators.idle_tilt_aim.landing");
  // The exact formulation is never re-linearised: the section has no such field.
  expect_field_error(edited("ipopt_nlp:  ", "ipopt_nlp:\n  relinearised_start: {mu_init: 1.0e-9}\n  "),
                     "ipopt_nlp.relinearised_start");
}

// A weight of the change penalty is one number for every flight phase or one per phase.
TEST(AllocationConfig, ChangeWeightsAreOneNumberOrOnePerFlightPhase) {
  const AllocationConfig shipped = load_allocation_config(kDefaultAllocationFile);
  const int wing_borne = static_cast<int>(FlightPhase::kFixedWing), hover = static_cast<int>(FlightPhase::kMultirotor);
  EXPECT_GT(shipped.change_weight[wing_borne].tilt, shipped.change_weight[hover].tilt);
  EXPECT_EQ(shipped.change_weight[wing_borne].rotor_thrust, shipped.change_weight[hover].rotor_thrust);
  const AllocationConfig one = parse_allocation_config(edited("    rotor_thrust: 0.1\n", "    rotor_thrust: {ground: 0.1, multirotor: 0.2, transition_to_fw: 0.3, fixed_wing: 0.4, transition_to_mc: 0.5, landing: 0.6}\n"));
  for (int p = 0; p < kFlightPhaseCount; ++p) EXPECT_DOUBLE_EQ(one.change_weight[p].rotor_thrust, 0.1 * (p + 1));
  expect_field_error(edited("      fixed_wing: 1.0e5 ", "      fixed_wing: -1.0 "), "cost.change_weight.tilt.fixed_wing");
  expect_field_error(edited("      landing: 0.1\n", "      landing: 0.1\n      cruise: 0.1\n"), "cost.change_weight.tilt.cruise");
}

TEST(AllocationConfig, AnIpoptOptionIpoptDoesNotKnowIsAConfigErrorNamingIt) {
  AllocationConfig c = parse_allocation_config(edited("    min_refinement_steps: 0    #", "    mu_oracle: sideways    #"));
  testing::ScriptedClock clock;
  try {
    Allocator a(testing::test_vehicle(), c, clock, SolverKind::kIpopt);
    ADD_FAILURE() << "accepted a bad Ipopt option";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "ipopt.options.mu_oracle") << e.what();
  }
}

}  // namespace
}  // namespace vtol::allocation
