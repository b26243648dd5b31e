// CSV trace of a closed-loop run (see trace_csv.hpp).
#include "vtol/scenario/trace_csv.hpp"

namespace vtol::scenario {

void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& trace, const vehicle::VehicleDescription& vehicle) {
  out << "time_s,phase,north_m,east_m,down_m,v_north_mps,v_east_mps,v_down_mps,roll_rad,pitch_rad,yaw_rad,"
         "airspeed_mps,roll_sp_rad,pitch_sp_rad,yaw_sp_rad,altitude_sp_m,airspeed_sp_mps,attitude_error_deg,"
         "north_sp_m,east_sp_m,down_sp_m,v_north_sp_mps,v_east_sp_mps,v_down_sp_mps,"
         "north_est_m,east_est_m,down_est_m,v_north_est_mps,v_east_est_mps,v_down_est_mps,"
         "force_x_n,force_y_n,force_z_n,moment_x_nm,moment_y_nm,moment_z_nm,tilt_trim_rad";
  for (const auto& a : vehicle.actuators) out << ",cmd_" << a.name;
  for (const auto& a : vehicle.actuators) out << ",act_" << a.name;
  out << ",outcome,known_faults,on_ground,crashed\n";
  const int n = vehicle.actuator_count();
  for (const TraceRow& r : trace) {
    const plant::VehicleTruth& t = r.truth;
    const control::WrenchSetpoint& w = r.controller.wrench;
    const control::ControlSetpoint& s = r.controller.setpoint;
    out << r.time_s << ',' << static_cast<int>(w.phase);
    for (int i = 0; i < 3; ++i) out << ',' << t.position_ned_m[i];
    for (int i = 0; i < 3; ++i) out << ',' << t.velocity_ned_mps[i];
    for (int i = 0; i < 3; ++i) out << ',' << t.euler_rpy_rad[i];
    out << ',' << t.airspeed_mps;
    for (int i = 0; i < 3; ++i) out << ',' << s.euler_rpy_rad[i];
    out << ',' << s.altitude_m << ',' << s.airspeed_mps << ',' << r.attitude_error_deg;
    for (int i = 0; i < 3; ++i) out << ',' << s.position_ned_m[i];
    for (int i = 0; i < 3; ++i) out << ',' << s.velocity_ned_mps[i];
    for (int i = 0; i < 3; ++i) out << ',' << r.estimated_position_ned_m[i];
    for (int i = 0; i < 3; ++i) out << ',' << r.estimated_velocity_ned_mps[i];
    for (int i = 0; i < 3; ++i) out << ',' << w.force_body_n[i];
    for (int i = 0; i < 3; ++i) out << ',' << w.moment_body_nm[i];
    out << ',' << w.tilt_trim_rad;
    for (int i = 0; i < n; ++i) out << ',' << r.command[i];
    for (int i = 0; i < n; ++i) out << ',' << r.actual[i];
    out << ',' << static_cast<int>(r.outcome) << ',' << r.known_faults << ',' << t.on_ground << ',' << t.crashed << '\n';
  }
}

}  // namespace vtol::scenario
