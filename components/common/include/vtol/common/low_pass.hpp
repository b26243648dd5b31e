// The one first-order low-pass step the control laws, their estimates and the sensing
// filters share.
#pragma once

#include <algorithm>

namespace vtol {

// Gain of one step of a first-order low-pass; 1 (pass-through) at a time constant at or
// below the step: x += low_pass_gain(tau, dt) * (input - x).
inline double low_pass_gain(double time_constant_s, double dt_s) { return dt_s / std::max(time_constant_s, dt_s); }

}  // namespace vtol
