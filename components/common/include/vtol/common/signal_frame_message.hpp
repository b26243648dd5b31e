// The edge between the SignalFrame topic (idl/sensing.idl, C type vtol_msg_SignalFrame) and
// the core's SignalFrame (signal_frame.hpp), the one codec of the topic. The detector node
// converts each received sample with from_message; producers of recorded or simulated
// frames (sensing, ALFA replay) fill the topic sample with to_message. Nothing here touches DDS entities: only the generated
// plain C struct.
//
// from_message refuses a sample that the core must never see: a pair count outside
// 0..MAX_SIGNAL_PAIRS, a name without its terminating NUL, or a non-finite number in a pair
// marked valid (an invalid pair's numbers are ignored, as the core ignores them). It does not
// judge time: a stamp that does not increase is the detector bank's to reject and count.
#pragma once

#include <cstdint>
#include <string>

#include "sensing.h"
#include "vtol/common/signal_frame.hpp"

namespace vtol {

enum class FrameCheck { ok, bad_count, bad_name, non_finite };

const char* frame_check_name(FrameCheck check);  // "ok", "bad count", "bad name", "non-finite"

// Fills `out` in place (reusing its strings: no allocation once the layout is known).
// On anything but ok, `out` is left in an unspecified state and must not be stepped.
FrameCheck from_message(const vtol_msg_SignalFrame& message, SignalFrame& out);

// Fills every field of `out`: header (step, stamp from the frame, source) and pairs. Throws
// std::invalid_argument when the frame has more than MAX_SIGNAL_PAIRS signals or a name
// longer than the topic's bound: such a frame cannot be published faithfully.
void to_message(const SignalFrame& frame, std::uint64_t step, const std::string& source, vtol_msg_SignalFrame& out);

}  // namespace vtol
