#include "vtol/common/step_trace.hpp"

#include <time.h>

#include <cstdio>
#include <cstdlib>

namespace vtol::bus {

namespace {
// 30 s of 250 Hz steps at the plant's ~20 events per step (a StepAck per component),
// reserved so tracing does not reallocate inside the handshake it measures.
constexpr std::size_t kReservedEvents = 7500 * 20;
}  // namespace

StepTrace::StepTrace(std::string process) : process_(std::move(process)) {
  if (const char* dir = std::getenv("VTOL_STEP_TRACE")) directory_ = dir;
  if (enabled()) events_.reserve(kReservedEvents);
}

StepTrace::~StepTrace() {
  if (!enabled()) return;
  const std::string path = directory_ + "/" + process_ + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "%s: cannot write the step trace %s\n", process_.c_str(), path.c_str());
    return;
  }
  std::fprintf(f, "step,event,t_ns\n");
  for (const Event& e : events_) {
    std::fprintf(f, "%llu,%s,%lld\n", static_cast<unsigned long long>(e.step), e.event, static_cast<long long>(e.t_ns));
  }
  std::fclose(f);
}

int64_t StepTrace::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);  // the clock of DDS source timestamps
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace vtol::bus
