// SignalFrame topic <-> core SignalFrame, with the edge checks of the detector node.
#include "vtol/common/signal_frame_message.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace vtol {

namespace {
constexpr std::size_t kNameCapacity = sizeof(vtol_msg_SignalPair{}.name);
}  // namespace

const char* frame_check_name(FrameCheck check) {
  switch (check) {
    case FrameCheck::ok: return "ok";
    case FrameCheck::bad_count: return "bad count";
    case FrameCheck::bad_name: return "bad name";
    case FrameCheck::non_finite: return "non-finite";
  }
  return "?";
}

FrameCheck from_message(const vtol_msg_SignalFrame& message, SignalFrame& out) {
  if (message.count < 0 || message.count > vtol_msg_MAX_SIGNAL_PAIRS) return FrameCheck::bad_count;
  const auto n = static_cast<std::size_t>(message.count);
  out.stamp_ns = message.header.stamp_ns;
  if (out.signals.size() != n) out.signals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const vtol_msg_SignalPair& in = message.pairs[i];
    const void* nul = std::memchr(in.name, '\0', kNameCapacity);
    if (nul == nullptr) return FrameCheck::bad_name;
    SignalSample& s = out.signals[i];
    s.name.assign(in.name, static_cast<std::size_t>(static_cast<const char*>(nul) - in.name));
    s.valid = in.valid;
    s.commanded = in.commanded;
    s.measured = in.measured;
    if (s.valid && !(std::isfinite(s.commanded) && std::isfinite(s.measured))) return FrameCheck::non_finite;
  }
  return FrameCheck::ok;
}

void to_message(const SignalFrame& frame, std::uint64_t step, const std::string& source, vtol_msg_SignalFrame& out) {
  if (frame.signals.size() > static_cast<std::size_t>(vtol_msg_MAX_SIGNAL_PAIRS)) {
    throw std::invalid_argument("frame has " + std::to_string(frame.signals.size()) + " signals; the topic carries at most " +
                                std::to_string(vtol_msg_MAX_SIGNAL_PAIRS));
  }
  std::memset(&out, 0, sizeof out);
  out.header.step = step;
  out.header.stamp_ns = frame.stamp_ns;
  std::snprintf(out.header.source, sizeof out.header.source, "%s", source.c_str());
  out.count = static_cast<std::int32_t>(frame.signals.size());
  for (std::size_t i = 0; i < frame.signals.size(); ++i) {
    const SignalSample& s = frame.signals[i];
    if (s.name.size() >= kNameCapacity) {
      throw std::invalid_argument("signal name '" + s.name + "' longer than " + std::to_string(kNameCapacity - 1) +
                                  " characters");
    }
    vtol_msg_SignalPair& p = out.pairs[i];
    std::memcpy(p.name, s.name.c_str(), s.name.size() + 1);
    p.commanded = s.commanded;
    p.measured = s.measured;
    p.valid = s.valid;
  }
}

}  // namespace vtol
