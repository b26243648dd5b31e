// Writes the topic seeds of tests/fuzz/corpus/fuzz_topic_*/: valid samples serialized as a
// writer sends them (fuzz_support.hpp). Run once after a change of the IDL:
//   build-fuzz/bin/vtol-fuzz-make-seeds tests/fuzz/corpus
// The config, scenario and CSV seeds are copies of repository files, not made here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "allocation.h"
#include "control.h"
#include "fault.h"
#include "fuzz_support.hpp"
#include "plant.h"
#include "sensing.h"
#include "vtol/sensing/signal_pairing.hpp"

namespace {

std::filesystem::path root;

void write(const std::string& target, const std::string& name, const std::string& bytes) {
  const std::filesystem::path dir = root / target;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

template <typename T>
void header(T& m, std::uint64_t step, const char* source) {
  m.header.step = step;
  m.header.stamp_ns = static_cast<std::int64_t>(step) * 4'000'000;
  std::snprintf(m.header.source, sizeof m.header.source, "%s", source);
}

}  // namespace

int main(int argc, char** argv) {
  using vtol::fuzz::framed_sample;
  using vtol::fuzz::sample_to_cdr;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  root = argv[1];
  const auto& vehicle = vtol::fuzz::tiltrotor();

  {  // FaultReport: healthy, a lost motor, a locked tilt and a stuck aileron.
    vtol_msg_FaultReport r{};
    header(r, 100, "identifier");
    write("fuzz_topic_fault_report", "healthy", sample_to_cdr(&r, vtol_msg_FaultReport_desc));
    r.count = 1;
    r.faults[0] = {vehicle.actuator_index("rotor_front_right"), vtol_msg_FAULT_LOSS, 0.0, 0.9, 400'000'000};
    write("fuzz_topic_fault_report", "motor_loss", sample_to_cdr(&r, vtol_msg_FaultReport_desc));
    r.count = 2;
    r.faults[1] = {vehicle.actuator_index("tilt_rear_left"), vtol_msg_FAULT_LOCK, 0.3, 0.8, 400'000'000};
    write("fuzz_topic_fault_report", "loss_and_lock", sample_to_cdr(&r, vtol_msg_FaultReport_desc));
  }
  {  // ControlSetpoint: hover and cruise.
    vtol_msg_ControlSetpoint c{};
    header(c, 10, "controller");
    c.phase = vtol_msg_PHASE_MULTIROTOR;
    c.position_ned_m[2] = -10.0;
    c.altitude_m = 10.0;
    write("fuzz_topic_control_setpoint", "hover", sample_to_cdr(&c, vtol_msg_ControlSetpoint_desc));
    c.phase = vtol_msg_PHASE_FIXED_WING;
    c.velocity_ned_mps[0] = 18.0;
    c.euler_rpy_rad[0] = 0.3;
    c.airspeed_mps = 18.0;
    write("fuzz_topic_control_setpoint", "cruise_turn", sample_to_cdr(&c, vtol_msg_ControlSetpoint_desc));
  }
  {  // SignalFrame: 1.2 s of every pair at 50 Hz tracking a slow sine, then a step away.
    std::string frames;
    for (int k = 0; k < 60; ++k) {
      vtol_msg_SignalFrame f{};
      header(f, static_cast<std::uint64_t>(k) * 5, "sensing");
      f.count = vtol::sensing::kSignalPairCount;
      for (int i = 0; i < f.count; ++i) {
        std::snprintf(f.pairs[i].name, sizeof f.pairs[i].name, "%s", vtol::sensing::kSignalPairNames[i]);
        f.pairs[i].commanded = 0.1 * std::sin(0.05 * k + i);
        f.pairs[i].measured = f.pairs[i].commanded + (k > 45 ? 0.5 : 0.001 * std::cos(1.7 * k));
        f.pairs[i].valid = true;
      }
      frames += framed_sample(&f, vtol_msg_SignalFrame_desc);
    }
    write("fuzz_topic_signal_frame", "tracking_then_failure", frames);
  }
  {  // WrenchSetpoint: hover and cruise.
    vtol_msg_WrenchSetpoint w{};
    header(w, 1, "controller");
    w.phase = vtol_msg_PHASE_MULTIROTOR;
    w.force_body_n[2] = -vehicle.weight_n();
    write("fuzz_topic_wrench_setpoint", "hover", sample_to_cdr(&w, vtol_msg_WrenchSetpoint_desc));
    w.phase = vtol_msg_PHASE_FIXED_WING;
    w.force_body_n[0] = 5.0;
    w.force_body_n[2] = 0.0;
    w.moment_body_nm[1] = 0.5;
    w.tilt_trim_rad = 1.5;
    write("fuzz_topic_wrench_setpoint", "cruise", sample_to_cdr(&w, vtol_msg_WrenchSetpoint_desc));
  }
  {  // SensorData: hover with actuator feedback, cruise with airspeed.
    vtol_msg_SensorData s{};
    header(s, 1, "sensing");
    s.applied_command_known = true;
    s.applied_command_step = 0;
    s.attitude_q_wxyz[0] = 1.0;
    s.gnss_valid = true;
    s.actuator_count = vehicle.actuator_count();
    for (int i = 0; i < s.actuator_count; ++i) {
      s.actuator_feedback_valid[i] = true;
      s.actuator_feedback[i] = std::max(vehicle.actuators[i].min, std::min(vehicle.actuators[i].max, 0.25 * vehicle.weight_n()));
    }
    write("fuzz_topic_sensor_data", "hover_feedback", sample_to_cdr(&s, vtol_msg_SensorData_desc));
    s.airspeed_valid = true;
    s.airspeed_mps = 18.0;
    s.velocity_ned_mps[0] = 18.0;
    write("fuzz_topic_sensor_data", "cruise_airspeed", sample_to_cdr(&s, vtol_msg_SensorData_desc));
  }
  {  // VehicleState and ActuatorState: 0.2 s of hover at the control rate.
    std::string states, actuators;
    for (std::uint64_t k = 0; k < 50; ++k) {
      vtol_msg_VehicleState v{};
      header(v, k, "plant");
      v.attitude_q_wxyz[0] = 1.0;
      v.position_ned_m[2] = -10.0;
      v.specific_force_body_mps2[2] = -vehicle.gravity_mps2;
      states += framed_sample(&v, vtol_msg_VehicleState_desc);
      vtol_msg_ActuatorState a{};
      header(a, k, "plant");
      a.count = vehicle.actuator_count();
      for (int i = 0; i < 4; ++i) a.value[i] = 0.25 * vehicle.weight_n();
      a.applied_command_known = k > 0;
      a.applied_command_step = k > 0 ? k - 1 : 0;
      actuators += framed_sample(&a, vtol_msg_ActuatorState_desc);
    }
    write("fuzz_topic_vehicle_state", "hover", states);
    write("fuzz_topic_actuator_state", "hover", actuators);
  }
  {  // FaultInjection: a motor loss and a tilt lock.
    vtol_msg_FaultInjection f{};
    header(f, 0, "scenario");
    f.actuator = vehicle.actuator_index("rotor_front_right");
    f.kind = vtol_msg_FAULT_LOSS;
    f.at_time_s = 5.0;
    write("fuzz_topic_fault_injection", "motor_loss", sample_to_cdr(&f, vtol_msg_FaultInjection_desc));
    f.actuator = vehicle.actuator_index("tilt_front_left");
    f.kind = vtol_msg_FAULT_LOCK;
    f.value = 0.2;
    write("fuzz_topic_fault_injection", "tilt_lock", sample_to_cdr(&f, vtol_msg_FaultInjection_desc));
  }
  return 0;
}
