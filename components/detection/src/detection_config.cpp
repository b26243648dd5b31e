// YAML -> DetectorBankConfig, with defaults, unit conversion (s -> samples) and range checks.
#include "vtol/detection/detection_config.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtol::detection {

namespace {

// The keys a pair may take from `defaults` instead of giving them itself.
const std::vector<std::string> kDefaultableKeys = {
    "na", "bias", "horizon_s", "forgetting", "initial_covariance", "max_covariance_trace", "excitation_min", "min_rms",
    "fast_memory_s", "reference_memory_s", "settle_s", "stabilisation_s", "threshold", "persistence_s", "window_s",
    "scale_memory_s", "clip_sigma", "min_sigma", "direction", "freeze_when_alarmed", "contradiction_hold_s", "regime"};

// A key is read from the pair when present, else from `defaults` (when given).
class PairFields {
 public:
  PairFields(const ConfigNode& pair, const std::optional<ConfigNode>& defaults, double rate_hz)
      : pair_(pair), defaults_(defaults), rate_hz_(rate_hz) {}

  bool has(const std::string& key) const { return pair_.has(key) || (defaults_ && defaults_->has(key)); }
  ConfigNode node(const std::string& key) const {
    if (pair_.has(key) || !defaults_ || !defaults_->has(key)) return pair_[key];
    return (*defaults_)[key];
  }
  const ConfigNode& owner(const std::string& key) const {
    return (pair_.has(key) || !defaults_ || !defaults_->has(key)) ? pair_ : *defaults_;
  }
  double number_in(const std::string& key, double lo, double hi) const { return owner(key).get_double_in(key, lo, hi); }
  double number_in_or(const std::string& key, double lo, double hi, double fallback) const {
    return has(key) ? number_in(key, lo, hi) : fallback;
  }
  long integer_in(const std::string& key, long lo, long hi) const { return owner(key).get_int_in(key, lo, hi); }
  long integer_in_or(const std::string& key, long lo, long hi, long fallback) const {
    return has(key) ? integer_in(key, lo, hi) : fallback;
  }
  bool flag_or(const std::string& key, bool fallback) const { return has(key) ? node(key).as_bool() : fallback; }
  // Seconds -> samples, at least `minimum`.
  int samples(const std::string& key, int minimum, double fallback_s) const {
    const double s = number_in_or(key, 0.0, 1e6, fallback_s);
    return std::max(minimum, static_cast<int>(std::lround(s * rate_hz_)));
  }

 private:
  ConfigNode pair_;
  std::optional<ConfigNode> defaults_;
  double rate_hz_;
};

AlarmDirection parse_direction(const ConfigNode& n) {
  const std::string s = n.as_string();
  if (s == "both") return AlarmDirection::both;
  if (s == "above") return AlarmDirection::above;
  if (s == "below") return AlarmDirection::below;
  n.fail("expected both, above or below, got '" + s + "'");
}

ChannelModel parse_model(const ConfigNode& n) {
  const std::string s = n.as_string();
  if (s == "arx") return ChannelModel::arx;
  if (s == "effectiveness") return ChannelModel::effectiveness;
  n.fail("expected arx or effectiveness, got '" + s + "'");
}

// `above: k`, `below: k` or `magnitude: k` on an input entry (at most one); none: linear.
InputTransform parse_shape(const ConfigNode& in) {
  InputTransform t;
  int given = 0;
  for (const auto& [key, shape] : {std::pair{"above", InputShape::above}, std::pair{"below", InputShape::below},
                                   std::pair{"magnitude", InputShape::magnitude}}) {
    if (!in.has(key)) continue;
    ++given;
    t.shape = shape;
    t.knee = in.get_double_in(key, -1e12, 1e12);
  }
  if (given > 1) in.fail("an input takes at most one of above, below, magnitude");
  return t;
}

// The ARX part: orders, horizon and RLS memory.
void load_arx(const ConfigNode& pair, const PairFields& f, PairDetectorConfig& c) {
  c.arx.na = static_cast<int>(f.integer_in("na", 0, kMaxRegressors));
  c.arx.bias = f.flag_or("bias", false);
  c.arx.horizon_samples = f.samples("horizon_s", 1, 0.0);
  int size = c.arx.na + (c.arx.bias ? 1 : 0);
  for (const ArxInputSpec& in : c.arx.inputs) size += in.nb;
  if (size < 1 || size > kMaxRegressors) {
    pair.fail("na", "regressor size " + std::to_string(size) + " outside 1.." + std::to_string(kMaxRegressors));
  }
  c.rls.forgetting = f.number_in("forgetting", 0.5, 1.0);
  c.rls.initial_covariance = f.number_in_or("initial_covariance", 1e-12, 1e12, c.rls.initial_covariance);
  c.rls.max_covariance_trace = f.number_in_or("max_covariance_trace", 1e-12, 1e15, c.rls.max_covariance_trace);
  if (c.rls.max_covariance_trace < c.rls.initial_covariance * size) {
    f.owner("max_covariance_trace").fail("max_covariance_trace", "must be >= initial_covariance * regressor size");
  }
}

// The effectiveness part: one input (nb 1), its delay, excitation gate and two memories.
void load_effectiveness(const ConfigNode& pair, const PairFields& f, PairDetectorConfig& c) {
  if (c.inputs.size() != 1 || c.arx.inputs[0].nb != 1) pair["inputs"].fail("an effectiveness channel has one input with nb 1");
  EffectivenessConfig& e = c.effectiveness;
  e.delay_samples = c.arx.inputs[0].delay;
  e.excitation_min = f.number_in("excitation_min", 0.0, 1e12);
  e.min_rms = f.number_in("min_rms", 0.0, 1e12);
  e.fast_memory_samples = f.samples("fast_memory_s", 1, 0.0);
  e.reference_memory_samples = f.samples("reference_memory_s", 1, 0.0);
  if (e.reference_memory_samples < e.fast_memory_samples) {
    f.owner("reference_memory_s").fail("reference_memory_s", "must be at least fast_memory_s");
  }
}

PairDetectorConfig load_pair(const ConfigNode& pair, const std::optional<ConfigNode>& defaults, double rate_hz) {
  std::vector<std::string> keys = kDefaultableKeys;
  keys.insert(keys.end(), {"name", "model", "output", "inputs"});
  pair.allow_only(keys);
  const PairFields f(pair, defaults, rate_hz);
  PairDetectorConfig c;
  c.name = pair.get_string("name");
  if (c.name.empty() || c.name.size() > 23) pair.fail("name", "must have 1..23 characters (Alarm.pair is string<23>)");
  if (pair.has("model")) c.model = parse_model(pair["model"]);
  c.output = parse_signal_ref(pair["output"]);
  const ConfigNode inputs = pair["inputs"];
  if (!inputs.is_sequence()) inputs.fail("expected a list of {signal, nb, delay}");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const ConfigNode in = inputs.at(i);
    in.allow_only({"signal", "nb", "delay", "above", "below", "magnitude"});
    c.inputs.push_back(parse_signal_ref(in["signal"]));
    ArxInputSpec spec;
    spec.nb = static_cast<int>(in.has("nb") || c.model == ChannelModel::arx ? in.get_int_in("nb", 1, kMaxRegressors) : 1);
    spec.delay = static_cast<int>(in.get_int_or("delay", 0));
    if (spec.delay < 0 || spec.delay > 1000) in.fail("delay", "must be in 0..1000 samples");
    c.arx.inputs.push_back(spec);
    c.shapes.push_back(parse_shape(in));
  }
  const auto linear = [](const InputTransform& t) { return t.shape == InputShape::linear; };
  if (std::all_of(c.shapes.begin(), c.shapes.end(), linear)) c.shapes.clear();
  if (c.model == ChannelModel::effectiveness && !c.shapes.empty()) pair["inputs"].fail("an effectiveness channel's input is linear");
  if (c.model == ChannelModel::arx) {
    load_arx(pair, f, c);
  } else {
    load_effectiveness(pair, f, c);
  }
  c.settle_samples = f.samples("settle_s", 0, 0.0);

  ZScoreConfig& m = c.monitor;
  m.stabilisation_samples = f.samples("stabilisation_s", 0, 0.0);
  m.threshold = f.number_in("threshold", 1e-6, 1e6);
  m.persistence_samples = f.samples("persistence_s", 1, 0.0);
  m.window_samples = f.samples("window_s", 1, 0.0);
  m.scale_samples = f.samples("scale_memory_s", 0, 0.0);
  m.clip_sigma = f.number_in_or("clip_sigma", 0.0, 1e6, 0.0);
  m.min_sigma = f.number_in_or("min_sigma", 1e-12, 1e12, m.min_sigma);
  m.direction = f.has("direction") ? parse_direction(f.node("direction")) : AlarmDirection::both;
  m.freeze_when_alarmed = f.flag_or("freeze_when_alarmed", false);
  m.contradiction_hold_samples = f.samples("contradiction_hold_s", 0, 0.0);
  if (m.contradiction_hold_samples > 0 && m.direction == AlarmDirection::both) {
    f.owner("contradiction_hold_s").fail("contradiction_hold_s", "needs a one-sided direction (above or below)");
  }
  if (f.has("regime")) {
    const ConfigNode regime = f.node("regime");
    if (!regime.is_sequence()) regime.fail("expected a list of {signal, min_abs and/or max_abs, hold_s}");
    for (std::size_t i = 0; i < regime.size(); ++i) {
      const ConfigNode r = regime.at(i);
      r.allow_only({"signal", "min_abs", "max_abs", "hold_s"});
      RegimeCondition cond;
      cond.signal = parse_signal_ref(r["signal"]);
      if (!r.has("min_abs") && !r.has("max_abs")) r.fail("needs min_abs, max_abs or both");
      if (r.has("min_abs")) cond.min_abs = r.get_double_in("min_abs", 0.0, 1e12);
      if (r.has("max_abs")) cond.max_abs = r.get_double_in("max_abs", 0.0, 1e12);
      if (cond.min_abs >= cond.max_abs) r.fail("min_abs", "must be below max_abs");
      cond.hold_samples = static_cast<int>(std::lround(r.get_double_in("hold_s", 0.0, 1e6) * rate_hz));
      c.regime.push_back(cond);
    }
  }
  return c;
}

}  // namespace

SignalRef parse_signal_ref(const ConfigNode& where) {
  const std::string text = where.as_string();
  const std::size_t dot = text.rfind('.');
  if (dot == std::string::npos || dot == 0) where.fail("expected <signal>.<commanded|measured|error>, got '" + text + "'");
  SignalRef ref;
  ref.signal = text.substr(0, dot);
  const std::string field = text.substr(dot + 1);
  if (field == "commanded") {
    ref.field = SignalField::commanded;
  } else if (field == "measured") {
    ref.field = SignalField::measured;
  } else if (field == "error") {
    ref.field = SignalField::error;
  } else {
    where.fail("field must be commanded, measured or error, got '" + field + "'");
  }
  return ref;
}

namespace {

DetectorSetup read_detector_setup(const ConfigNode& detector) {
  detector.allow_only({"frame_rate_hz", "angles", "defaults", "pairs"});
  DetectorSetup setup;
  setup.frame_rate_hz = detector.get_double_in("frame_rate_hz", 0.1, 1e5);
  if (detector.has("angles")) {
    const ConfigNode angles = detector["angles"];
    for (const std::string& name : angles.keys()) {
      const ConfigNode unit = angles[name];
      const std::string u = unit.as_string();
      AngleSignal a;
      a.signal = name;
      if (u == "deg") {
        a.period = 360.0;
      } else if (u == "rad") {
        a.period = 2.0 * M_PI;
      } else {
        unit.fail("expected deg or rad, got '" + u + "'");
      }
      setup.bank.angles.push_back(a);
    }
  }
  std::optional<ConfigNode> defaults;
  if (detector.has("defaults")) {
    defaults = detector["defaults"];
    defaults->allow_only(kDefaultableKeys);
  }
  const ConfigNode pairs = detector["pairs"];
  if (!pairs.is_sequence() || pairs.size() == 0) pairs.fail("expected a non-empty list of pairs");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const ConfigNode p = pairs.at(i);
    PairDetectorConfig c = load_pair(p, defaults, setup.frame_rate_hz);
    for (const PairDetectorConfig& other : setup.bank.pairs) {
      if (other.name == c.name) p.fail("name", "pair '" + c.name + "' defined twice");
    }
    setup.bank.pairs.push_back(std::move(c));
  }
  return setup;
}

}  // namespace

DetectorSetup load_detector_setup(const ConfigNode& detector) {
  try {
    DetectorSetup setup = read_detector_setup(detector);
    const DetectorBank check(setup.bank);  // what only the bank checks (signals, orders) is a config error too
    return setup;
  } catch (const std::invalid_argument& e) {
    detector.fail(e.what());
  }
}

DetectorBankConfig select_pairs(const DetectorBankConfig& bank, const std::vector<std::string>& names) {
  std::string known;
  for (const PairDetectorConfig& p : bank.pairs) known += (known.empty() ? "" : ", ") + p.name;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto is_named = [&](const PairDetectorConfig& p) { return p.name == names[i]; };
    if (std::none_of(bank.pairs.begin(), bank.pairs.end(), is_named)) {
      throw std::invalid_argument("unknown pair '" + names[i] + "' (configured: " + known + ")");
    }
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) != names.begin() + static_cast<long>(i)) {
      throw std::invalid_argument("pair '" + names[i] + "' named twice");
    }
  }
  DetectorBankConfig chosen;
  chosen.angles = bank.angles;
  for (const PairDetectorConfig& p : bank.pairs) {
    if (std::find(names.begin(), names.end(), p.name) != names.end()) chosen.pairs.push_back(p);
  }
  return chosen;
}

}  // namespace vtol::detection
