// ARX model: regressor construction, predict-then-update order, H-step output error.
// Regressor layout: [y(t-1) .. y(t-na), u_1(t-d_1) .. u_1(t-d_1-nb_1+1), ..., 1 (bias)].
#include "vtol/detection/arx_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vtol::detection {

namespace {
int count_regressors(const ArxSpec& spec) {
  if (spec.na < 0) throw std::invalid_argument("ARX na must be >= 0");
  if (spec.horizon_samples < 1) throw std::invalid_argument("ARX horizon must be >= 1 sample");
  int n = spec.na + (spec.bias ? 1 : 0);
  for (const ArxInputSpec& in : spec.inputs) {
    if (in.nb < 1 || in.delay < 0) throw std::invalid_argument("ARX input needs nb >= 1 and delay >= 0");
    n += in.nb;
  }
  if (n < 1 || n > kMaxRegressors) {
    throw std::invalid_argument("ARX regressor size " + std::to_string(n) + " outside 1.." +
                                std::to_string(kMaxRegressors));
  }
  return n;
}
}  // namespace

ArxModel::ArxModel(const ArxSpec& spec, const RlsConfig& rls)
    : spec_(spec), size_(count_regressors(spec)), rls_(size_, rls) {
  history_depth_ = spec_.na;
  for (const ArxInputSpec& in : spec_.inputs) history_depth_ = std::max(history_depth_, in.delay + in.nb - 1);
  const int horizon = spec_.horizon_samples;
  outputs_ = SampleHistory(static_cast<std::size_t>(spec_.na + horizon + 1));
  for (const ArxInputSpec& in : spec_.inputs) {
    inputs_.emplace_back(static_cast<std::size_t>(in.delay + in.nb + horizon + 1));
  }
  theta_history_.assign(static_cast<std::size_t>(horizon), RegressorVector::Zero(size_));
  simulated_.assign(static_cast<std::size_t>(horizon), 0.0);
  phi_ = RegressorVector::Zero(size_);
}

void ArxModel::build_regressor(int back, RegressorVector& phi) const {
  // During step(), outputs_.ago(0) is y(t-1) and inputs_[k].ago(0) is u_k(t).
  int r = 0;
  for (int i = 1; i <= spec_.na; ++i) phi(r++) = outputs_.ago(static_cast<std::size_t>(back + i - 1));
  for (std::size_t k = 0; k < spec_.inputs.size(); ++k) {
    const ArxInputSpec& in = spec_.inputs[k];
    for (int j = 0; j < in.nb; ++j) phi(r++) = inputs_[k].ago(static_cast<std::size_t>(back + in.delay + j));
  }
  if (spec_.bias) phi(r++) = 1.0;
}

double ArxModel::simulate_horizon() const {
  // Predict y(t) from measured data up to t-H with theta(t-H); sample m of the simulation is
  // time s = t-H+1+m. Output lags at or before t-H are measured, later ones simulated.
  const int horizon = spec_.horizon_samples;
  const std::size_t oldest = (theta_head_ + theta_history_.size() - static_cast<std::size_t>(horizon - 1)) %
                             theta_history_.size();
  const RegressorVector& theta = theta_history_[oldest];
  for (int m = 0; m < horizon; ++m) {
    double y = 0.0;
    int r = 0;
    for (int i = 1; i <= spec_.na; ++i) {
      const double lag = (m + 1 <= i) ? outputs_.ago(static_cast<std::size_t>(horizon - 2 - m + i))
                                      : simulated_[static_cast<std::size_t>(m - i)];
      y += theta(r++) * lag;
    }
    for (std::size_t k = 0; k < spec_.inputs.size(); ++k) {
      const ArxInputSpec& in = spec_.inputs[k];
      for (int j = 0; j < in.nb; ++j) {
        y += theta(r++) * inputs_[k].ago(static_cast<std::size_t>(horizon - 1 - m + in.delay + j));
      }
    }
    if (spec_.bias) y += theta(r++);
    simulated_[static_cast<std::size_t>(m)] = y;
  }
  return simulated_[static_cast<std::size_t>(horizon - 1)];
}

ArxStep ArxModel::step(double y, const double* inputs, bool learn) {
  for (std::size_t k = 0; k < inputs_.size(); ++k) inputs_[k].push(inputs[k]);
  ArxStep out;
  const bool have_lags = samples_ >= history_depth_;
  if (have_lags) {
    build_regressor(0, phi_);
    out.one_step_prediction = rls_.predict(phi_);  // before y(t) is used
    const int horizon = spec_.horizon_samples;
    if (horizon == 1) {
      out.prediction = out.one_step_prediction;
      out.predicted = true;
    } else if (rls_.updates() >= horizon && samples_ >= history_depth_ + horizon) {
      out.prediction = simulate_horizon();
      out.predicted = true;
    }
    out.error = y - out.prediction;
    if (learn) rls_.update(phi_, y);
  }
  outputs_.push(y);
  theta_head_ = (theta_head_ + 1) % theta_history_.size();
  theta_history_[theta_head_] = rls_.parameters();
  ++samples_;
  return out;
}

}  // namespace vtol::detection
