// vtol-sensing as a real process over real DDS, this test playing the plant (and the
// controller's setpoints): one SensorData, SignalFrame and ack per step; pairs invalid
// until a setpoint exists; with --expect-setpoints step k waits for the setpoint of k-1,
// with --expect-commands for the ActuatorCommand of k-1, which the frame carries;
// non-finite truth rejected, counted and the last good sample held; a repeated step
// answered again without touching the noise; exit on the final step; bad config exits 2.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

#include "allocation.h"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "truth_messages.hpp"
#include "vtol/testing/child_process.hpp"

namespace vtol::sensing {
namespace {

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

constexpr double kGravity_mps2 = 9.80665;
constexpr std::int64_t kPeriod_ns = 4000000;  // 250 Hz

// The plant's side of the lockstep protocol, for a sensing node under test.
class FakePlant {
 public:
  explicit FakePlant(bus::Participant& p)
      : vehicle_state_(p, "VehicleState"), actuator_state_(p, "ActuatorState"), sim_step_(p, "SimStep"), sim_end_(p, "SimEnd"),
        setpoint_(p, "ControlSetpoint"), command_(p, "ActuatorCommand"), sensor_data_(p, "SensorData"), signal_frame_(p, "SignalFrame"),
        status_(p, "ComponentStatus"), barrier_(p, {"sensing"}) {}

  bool wait_discovered() { return barrier_.wait_discovered(15.0); }

  // Hovering at rest at 10 m, level: what a plant would publish at step k.
  static plant::VehicleTruth hover_truth(std::uint64_t step) {
    plant::VehicleTruth t;
    t.time_s = static_cast<double>(step) * kPeriod_ns * 1e-9;
    t.position_ned_m = Eigen::Vector3d(0.0, 0.0, -10.0);
    t.specific_force_body_mps2 = Eigen::Vector3d(0.0, 0.0, -kGravity_mps2);
    return t;
  }

  // `applied_command`: the plant's account of the command in force over the period before.
  void write_step(std::uint64_t step, const plant::VehicleTruth& truth, bool final_step = false,
                  std::optional<std::uint64_t> applied_command = std::nullopt) {
    vtol_msg_VehicleState vs{};
    plant::to_message(truth, vs);
    bus::stamp(vs, step, static_cast<std::int64_t>(step) * kPeriod_ns, "plant");
    plant::ActuatorTruth a;
    a.count = 12;
    for (int i = 0; i < 4; ++i) {
      a.value[i] = 12.3;
      a.rotor_speed_radps[i] = 600.0;
    }
    vtol_msg_ActuatorState as{};
    plant::to_message(a, as);
    as.applied_command_known = applied_command.has_value();
    as.applied_command_step = applied_command.value_or(0);
    bus::stamp(as, step, vs.header.stamp_ns, "plant");
    vtol_msg_SimStep s{};
    bus::stamp(s, step, vs.header.stamp_ns, "plant");
    s.dt_s = kPeriod_ns * 1e-9;
    s.final_step = final_step;
    vehicle_state_.write(vs);
    actuator_state_.write(as);
    sim_step_.write(s);
    if (final_step) sim_end_.write(s);
  }

  // Writes step k (again every 0.5 s, as the plant re-sends) until sensing acks it.
  bool step(std::uint64_t k, const plant::VehicleTruth& truth, bool final_step = false, double timeout_s = 10.0) {
    const auto start = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - start).count() < timeout_s) {
      write_step(k, truth, final_step);
      if (barrier_.wait_all(k, 0.5).empty()) return true;
    }
    return false;
  }
  bool step(std::uint64_t k) { return step(k, hover_truth(k)); }

  bool acked_within(std::uint64_t k, double timeout_s) { return barrier_.wait_all(k, timeout_s).empty(); }

  void write_setpoint(std::uint64_t step, double roll_rad) {
    vtol_msg_ControlSetpoint sp{};
    bus::stamp(sp, step, static_cast<std::int64_t>(step) * kPeriod_ns, "controller");
    sp.phase = vtol_msg_PHASE_MULTIROTOR;
    sp.euler_rpy_rad[0] = roll_rad;
    sp.position_ned_m[2] = -10.0;
    sp.altitude_m = 10.0;
    setpoint_.write(sp);
  }

  // The allocator's command of `step`: `count` actuators, actuator i at i + offset.
  void write_command(std::uint64_t step, int count, double offset) {
    vtol_msg_ActuatorCommand c{};
    bus::stamp(c, step, static_cast<std::int64_t>(step) * kPeriod_ns, "allocator");
    c.count = count;
    for (int i = 0; i < count; ++i) c.command[i] = i + offset;
    command_.write(c);
  }

  // The newest sample of `step` that arrives within the timeout.
  template <typename T>
  static std::optional<T> sample_of(bus::Reader<T>& reader, std::uint64_t step, double timeout_s = 2.0) {
    const auto start = Clock::now();
    std::optional<T> got;
    while (std::chrono::duration<double>(Clock::now() - start).count() < timeout_s) {
      reader.take_each([&](const T& s) {
        if (s.header.step == step) got = s;
      });
      if (got) return got;
      std::this_thread::sleep_for(2ms);
    }
    return got;
  }
  std::optional<vtol_msg_SensorData> sensor_data(std::uint64_t step) { return sample_of(sensor_data_, step); }
  std::optional<vtol_msg_SignalFrame> signal_frame(std::uint64_t step) { return sample_of(signal_frame_, step); }
  std::optional<vtol_msg_ComponentStatus> last_status() {
    std::optional<vtol_msg_ComponentStatus> last;
    status_.take_each([&](const vtol_msg_ComponentStatus& s) { last = s; });
    return last;
  }

 private:
  bus::Writer<vtol_msg_VehicleState> vehicle_state_;
  bus::Writer<vtol_msg_ActuatorState> actuator_state_;
  bus::Writer<vtol_msg_SimStep> sim_step_;
  bus::Writer<vtol_msg_SimStep> sim_end_;
  bus::Writer<vtol_msg_ControlSetpoint> setpoint_;
  bus::Writer<vtol_msg_ActuatorCommand> command_;
  bus::Reader<vtol_msg_SensorData> sensor_data_;
  bus::Reader<vtol_msg_SignalFrame> signal_frame_;
  bus::Reader<vtol_msg_ComponentStatus> status_;
  bus::LockstepBarrier barrier_;
};

bool same_measurement(const vtol_msg_SensorData& a, const vtol_msg_SensorData& b) {
  // Everything after the header: the sample is plain data, its header differs by step.
  return std::memcmp(reinterpret_cast<const char*>(&a) + sizeof a.header, reinterpret_cast<const char*>(&b) + sizeof b.header,
                     sizeof a - sizeof a.header) == 0;
}

class SensingNode : public ::testing::Test {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    participant = std::make_unique<bus::Participant>();
    plant = std::make_unique<FakePlant>(*participant);
  }
  std::unique_ptr<ChildProcess> start_sensing(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{bin_path("vtol-sensing"), "--config", "config/sensing/sensors.yaml"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto child = std::make_unique<ChildProcess>(argv);
    EXPECT_TRUE(child->wait_for_line("ready", 15s));
    EXPECT_TRUE(plant->wait_discovered()) << "sensing never offered its StepAck";
    return child;
  }
  std::unique_ptr<bus::Participant> participant;
  std::unique_ptr<FakePlant> plant;
};

TEST_F(SensingNode, AnswersEachStepAndPairsOnlyOnceASetpointExists) {
  auto sensing = start_sensing();
  for (std::uint64_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(plant->step(k)) << "no ack of step " << k;
    const auto data = plant->sensor_data(k);
    ASSERT_TRUE(data) << "no SensorData of step " << k;
    EXPECT_STREQ(data->header.source, "sensing");
    EXPECT_EQ(data->header.stamp_ns, static_cast<std::int64_t>(k) * kPeriod_ns);
    EXPECT_NEAR(data->accel_body_mps2[2], -kGravity_mps2, 0.3);  // noise and bias of a MEMS IMU
    EXPECT_NEAR(data->position_ned_m[2], -10.0, 4.0);           // GNSS vertical noise 0.8 m
    const auto frame = plant->signal_frame(k);
    ASSERT_TRUE(frame);
    // sensing::kSignalPairCount (ten pairs, the height, the three specific forces), the phase,
    // the 12 actuators' commands, then their feedback pairs
    ASSERT_EQ(frame->count, 39);
    EXPECT_STREQ(frame->pairs[0].name, "roll");
    EXPECT_STREQ(frame->pairs[11].name, "accel_x");
    EXPECT_STREQ(frame->pairs[13].name, "accel_z");
    EXPECT_STREQ(frame->pairs[14].name, "phase");
    EXPECT_STREQ(frame->pairs[15].name, "rotor_front_right");
    EXPECT_STREQ(frame->pairs[26].name, "rudder");
    EXPECT_STREQ(frame->pairs[27].name, "rotor_front_right_fb");
    EXPECT_STREQ(frame->pairs[38].name, "rudder_fb");
    // No commanded motion yet: pairs are not a fake perfect tracking, they are invalid.
    for (int i = 0; i < frame->count; ++i) EXPECT_FALSE(frame->pairs[i].valid) << frame->pairs[i].name;
  }
  plant->write_setpoint(2, 0.1);
  std::this_thread::sleep_for(100ms);  // the setpoint is an input of step 3, not a step of its own
  ASSERT_TRUE(plant->step(3));
  const auto frame = plant->signal_frame(3);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->pairs[0].valid);
  EXPECT_DOUBLE_EQ(frame->pairs[0].commanded, 0.1);
  EXPECT_NEAR(frame->pairs[0].measured, 0.0, 0.02);  // level, attitude noise 0.002 rad
  EXPECT_STREQ(frame->pairs[6].name, "airspeed");
  EXPECT_FALSE(frame->pairs[6].valid);  // a multirotor phase commands no airspeed
  ASSERT_TRUE(plant->step(4, FakePlant::hover_truth(4), true));
  EXPECT_EQ(sensing->wait(10s), 0) << "sensing exits after the final step";
}

TEST_F(SensingNode, WithExpectSetpointsStepWaitsForTheSetpointOfTheStepBefore) {
  auto sensing = start_sensing({"--expect-setpoints"});
  ASSERT_TRUE(plant->step(0));  // step 0 needs no setpoint
  plant->write_step(1, FakePlant::hover_truth(1));
  EXPECT_FALSE(plant->acked_within(1, 0.5)) << "step 1 answered before the setpoint of step 0";
  plant->write_setpoint(0, -0.05);
  EXPECT_TRUE(plant->acked_within(1, 5.0));
  const auto frame = plant->signal_frame(1);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->pairs[0].valid);
  EXPECT_DOUBLE_EQ(frame->pairs[0].commanded, -0.05);
  sensing->signal(SIGTERM);
  EXPECT_EQ(sensing->wait(10s), 0);
}

// Where a frame's actuator commands start: sensing's 14 pairs (sensing::kSignalPairCount),
// then the phase.
constexpr int kFirstActuatorSignal = 15;

TEST_F(SensingNode, WithExpectCommandsStepWaitsForTheCommandOfTheStepBeforeAndCarriesIt) {
  auto sensing = start_sensing({"--expect-commands"});
  ASSERT_TRUE(plant->step(0));
  const auto first = plant->signal_frame(0);
  ASSERT_TRUE(first);
  for (int i = kFirstActuatorSignal; i < kFirstActuatorSignal + 12; ++i) EXPECT_FALSE(first->pairs[i].valid) << "no command yet: " << first->pairs[i].name;
  plant->write_step(1, FakePlant::hover_truth(1));
  EXPECT_FALSE(plant->acked_within(1, 0.5)) << "step 1 answered before the command of step 0";
  plant->write_command(0, 12, 0.5);
  EXPECT_TRUE(plant->acked_within(1, 5.0));
  const auto frame = plant->signal_frame(1);
  ASSERT_TRUE(frame);
  for (int i = 0; i < 12; ++i) {
    const vtol_msg_SignalPair& a = frame->pairs[kFirstActuatorSignal + i];
    EXPECT_TRUE(a.valid) << a.name;
    EXPECT_DOUBLE_EQ(a.commanded, i + 0.5) << a.name;
  }
  // A command for another actuator count is rejected and counted, and releases nothing.
  plant->write_command(1, 7, 100.0);
  plant->write_step(2, FakePlant::hover_truth(2));
  EXPECT_FALSE(plant->acked_within(2, 0.5)) << "a rejected command released step 2";
  plant->write_command(1, 12, 1.5);
  ASSERT_TRUE(plant->step(2));
  const auto next = plant->signal_frame(2);
  ASSERT_TRUE(next);
  EXPECT_DOUBLE_EQ(next->pairs[kFirstActuatorSignal].commanded, 1.5);
  plant->write_command(2, 12, 2.5);
  ASSERT_TRUE(plant->step(3, FakePlant::hover_truth(3), true));
  EXPECT_EQ(sensing->wait(10s), 0);
  const auto status = plant->last_status();
  ASSERT_TRUE(status);
  EXPECT_EQ(status->rejected_samples, 1u);
}

// In realtime the plant applies a command a period or more after k-1: the frame carries the
// one it says it applied, and SensorData passes the account on to the identifier.
TEST_F(SensingNode, TheFrameCarriesTheCommandThePlantSaysItAppliedNotTheNewest) {
  auto sensing = start_sensing();
  for (std::uint64_t k = 0; k < 3; ++k) plant->write_command(k, 12, 0.5 + static_cast<double>(k));
  std::this_thread::sleep_for(300ms);  // the commands are held before the truth comes
  plant->write_step(3, FakePlant::hover_truth(3), false, 1);
  const auto frame = plant->signal_frame(3);
  const auto data = plant->sensor_data(3);
  ASSERT_TRUE(frame && data);
  EXPECT_DOUBLE_EQ(frame->pairs[kFirstActuatorSignal].commanded, 1.5) << "command 1, applied; not 2, the newest";
  EXPECT_TRUE(data->applied_command_known);
  EXPECT_EQ(data->applied_command_step, 1u);
  // Without the plant's account (before the first command, a failsafe): the newest up to k-1.
  plant->write_command(3, 12, 3.5);
  std::this_thread::sleep_for(300ms);
  plant->write_step(4, FakePlant::hover_truth(4), true);
  const auto last = plant->signal_frame(4);
  const auto last_data = plant->sensor_data(4);
  ASSERT_TRUE(last && last_data);
  EXPECT_DOUBLE_EQ(last->pairs[kFirstActuatorSignal].commanded, 3.5);
  EXPECT_FALSE(last_data->applied_command_known);
  EXPECT_EQ(sensing->wait(10s), 0);
}

TEST_F(SensingNode, NonFiniteTruthIsRejectedCountedAndTheLastGoodSampleHeld) {
  auto sensing = start_sensing();
  ASSERT_TRUE(plant->step(0));
  const auto good = plant->sensor_data(0);
  ASSERT_TRUE(good);
  plant::VehicleTruth bad = FakePlant::hover_truth(1);
  bad.position_ned_m.z() = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(plant->step(1, bad)) << "a rejected sample must not stall the lockstep";
  const auto held = plant->sensor_data(1);
  ASSERT_TRUE(held);
  EXPECT_TRUE(same_measurement(*good, *held)) << "the NaN must not reach SensorData";
  for (double x : held->position_ned_m) EXPECT_TRUE(std::isfinite(x));
  ASSERT_TRUE(plant->step(2, FakePlant::hover_truth(2), true));
  EXPECT_EQ(sensing->wait(10s), 0);
  const auto status = plant->last_status();
  ASSERT_TRUE(status);
  EXPECT_STREQ(status->component, "sensing");
  EXPECT_EQ(status->rejected_samples, 1u);
  EXPECT_EQ(status->state, vtol_msg_COMPONENT_STOPPING);
}

TEST_F(SensingNode, SetpointAttitudeOutsideItsRangeIsRejectedCountedAndNeverPaired) {
  auto sensing = start_sensing();
  ASSERT_TRUE(plant->step(0));
  plant->write_setpoint(0, 0.1);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(plant->step(1));
  // A roll of 6.31 rad is no attitude of the convention (a wrap bug upstream): the frame
  // keeps pairing the last good setpoint.
  plant->write_setpoint(1, 6.31);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(plant->step(2));
  const auto frame = plant->signal_frame(2);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->pairs[0].valid);
  EXPECT_DOUBLE_EQ(frame->pairs[0].commanded, 0.1);
  ASSERT_TRUE(plant->step(3, FakePlant::hover_truth(3), true));
  EXPECT_EQ(sensing->wait(10s), 0);
  const auto status = plant->last_status();
  ASSERT_TRUE(status);
  EXPECT_EQ(status->rejected_samples, 1u);
}

TEST_F(SensingNode, RepeatedStepIsAnsweredAgainWithoutDrawingNewNoise) {
  // Reference: steps 0, 1 once each.
  std::optional<vtol_msg_SensorData> reference;
  {
    auto sensing = start_sensing();
    ASSERT_TRUE(plant->step(0));
    ASSERT_TRUE(plant->step(1, FakePlant::hover_truth(1), true));
    reference = plant->sensor_data(1);
    EXPECT_EQ(sensing->wait(10s), 0);
  }
  ASSERT_TRUE(reference);
  // Same again, with step 0 repeated as the plant does after a barrier timeout.
  plant = std::make_unique<FakePlant>(*participant);
  auto sensing = start_sensing();
  ASSERT_TRUE(plant->step(0));
  const auto first = plant->sensor_data(0);
  plant->write_step(0, FakePlant::hover_truth(0));
  EXPECT_TRUE(plant->acked_within(0, 5.0)) << "a repeated step is acknowledged again";
  const auto again = plant->sensor_data(0);
  ASSERT_TRUE(first && again);
  EXPECT_TRUE(same_measurement(*first, *again));
  ASSERT_TRUE(plant->step(1, FakePlant::hover_truth(1), true));
  const auto after = plant->sensor_data(1);
  ASSERT_TRUE(after);
  EXPECT_TRUE(same_measurement(*reference, *after)) << "the repeat drew noise: the run is no longer reproducible";
  EXPECT_EQ(sensing->wait(10s), 0);
}

TEST_F(SensingNode, BadConfigExitsTwo) {
  const std::string path = ::testing::TempDir() + "/bad_sensors_" + std::to_string(getpid()) + ".yaml";
  std::ifstream good("config/sensing/sensors.yaml");
  std::string text((std::istreambuf_iterator<char>(good)), std::istreambuf_iterator<char>());
  const std::string key = "rate_hz: 250.0                      # one sample per control step";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "rate_hz: -250.0");
  std::ofstream(path) << text;
  ChildProcess bad({"/bin/sh", "-c", "exec " + bin_path("vtol-sensing") + " --config " + path + " 2>&1"});
  EXPECT_TRUE(bad.wait_for_line("imu.rate_hz", 10s));
  EXPECT_EQ(bad.wait(10s), 2);
  ChildProcess flag({bin_path("vtol-sensing"), "--bogus"});
  EXPECT_EQ(flag.wait(10s), 2);
}

}  // namespace
}  // namespace vtol::sensing
