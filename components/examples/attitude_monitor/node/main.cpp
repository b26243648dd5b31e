// vtol-attitude-monitor: the example component. SensorData k -> AttitudeEnvelope ->
// ComponentStatus (DEGRADED while outside the bound). The host does the rest: joins,
// repeated steps, StepAck, final step, status period, ready line, flags.
//
//   vtol-attitude-monitor [--limit-deg 30] [host flags: --id attitude_monitor --no-lockstep ...]
#include "vtol/common/cli.hpp"
#include "vtol/common/component_host.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/examples/attitude_envelope.hpp"

namespace {

class AttitudeMonitor final : public vtol::bus::StepComponent {
 public:
  AttitudeMonitor(vtol::bus::Participant& p, vtol::bus::HostOptions options, double limit_rad)
      : host_(p, std::move(options)), envelope_(limit_rad), sensors_(host_.trigger<vtol_msg_SensorData>("SensorData")) {}
  int run() { return host_.run(*this); }

  void step(const vtol::bus::StepContext& ctx) override {
    const vtol_msg_SensorData& s = *sensors_.at(ctx.step);
    envelope_.update(s.euler_rpy_rad[0], s.euler_rpy_rad[1]);
  }
  void resend(const vtol::bus::StepContext&) override {}  // no outputs but its status
  vtol::bus::ComponentHealth health() const override {
    vtol::bus::ComponentHealth h;
    h.rejected_samples = envelope_.rejected();
    h.degraded = envelope_.outside_now() || envelope_.rejected() > 0;
    h.message = std::to_string(envelope_.steps()) + " steps, " + std::to_string(envelope_.steps_outside()) + " outside";
    return h;
  }
  int finish() override {
    host_.log().info(health().message);
    return 0;
  }

 private:
  vtol::bus::ComponentHost host_;
  vtol::examples::AttitudeEnvelope envelope_;
  vtol::bus::StepInput<vtol_msg_SensorData>& sensors_;
};

}  // namespace

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-attitude-monitor", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"limit-deg"}), vtol::bus::with_host_switch_flags({}));
    const double limit_deg = args.get_double("limit-deg", 30.0);
    if (!(limit_deg > 0.0 && limit_deg < 90.0)) throw vtol::UsageError("--limit-deg must be in (0, 90)");
    vtol::bus::Participant participant;
    AttitudeMonitor node(participant, vtol::bus::host_options(args, "attitude_monitor"), limit_deg * M_PI / 180.0);
    return node.run();
  });
}
