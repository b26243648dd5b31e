// Detector bank: name resolution, angle unwrapping and one step of every pair per frame.
#include "vtol/detection/detector_bank.hpp"

#include <cmath>
#include <stdexcept>

namespace vtol::detection {

DetectorBank::DetectorBank(const DetectorBankConfig& config) {
  for (const AngleSignal& a : config.angles) {
    if (!(a.period > 0.0)) throw std::invalid_argument("angle signal '" + a.signal + "': period must be > 0");
    const std::size_t s = slot_for(a.signal);
    if (slots_[s].angle >= 0) throw std::invalid_argument("angle signal '" + a.signal + "' listed twice");
    slots_[s].angle = static_cast<int>(unwrappers_.size());
    unwrappers_.emplace_back(a.period);
  }
  for (const PairDetectorConfig& p : config.pairs) {
    for (const PairDetector& existing : pairs_) {
      if (existing.config().name == p.name) throw std::invalid_argument("pair '" + p.name + "' defined twice");
    }
    pairs_.emplace_back(p);
    Binding b;
    b.output = slot_for(p.output.signal);
    b.output_field = p.output.field;
    if (!p.shapes.empty() && p.shapes.size() != p.inputs.size()) {
      throw std::invalid_argument("pair '" + p.name + "': input shapes and inputs differ in count");
    }
    for (const SignalRef& in : p.inputs) {
      b.inputs.push_back(slot_for(in.signal));
      b.input_fields.push_back(in.field);
    }
    b.shapes = p.shapes;
    b.values.assign(p.inputs.size(), 0.0);
    for (const RegimeCondition& r : p.regime) b.regime.push_back(slot_for(r.signal.signal));
    bindings_.push_back(std::move(b));
  }
  missing_.assign(pairs_.size(), 0);
  result_.residuals.resize(pairs_.size());
  result_.events.reserve(2 * pairs_.size());
}

std::size_t DetectorBank::slot_for(const std::string& name) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].name == name) return i;
  }
  SignalSlot slot;
  slot.name = name;
  slots_.push_back(slot);
  return slots_.size() - 1;
}

void DetectorBank::resolve(const SignalFrame& frame) {
  const std::size_t n = frame.signals.size();
  for (SignalSlot& slot : slots_) {
    slot.present = false;
    const SignalSample* found = nullptr;
    if (slot.hint < n && frame.signals[slot.hint].name == slot.name) {
      found = &frame.signals[slot.hint];
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        if (frame.signals[i].name == slot.name) {
          slot.hint = i;
          found = &frame.signals[i];
          break;
        }
      }
    }
    if (found == nullptr || !found->valid) continue;
    if (!std::isfinite(found->commanded) || !std::isfinite(found->measured)) continue;
    slot.present = true;
    if (slot.angle >= 0) {
      AngleUnwrapper& unwrap = unwrappers_[static_cast<std::size_t>(slot.angle)];
      slot.error = wrap_angle(found->commanded - found->measured, unwrap.period());
      slot.measured = unwrap.update(found->measured);
      slot.commanded = slot.measured + slot.error;
    } else {
      slot.commanded = found->commanded;
      slot.measured = found->measured;
      slot.error = found->commanded - found->measured;
    }
  }
}

double DetectorBank::field_of(const SignalSlot& slot, SignalField field) {
  switch (field) {
    case SignalField::commanded: return slot.commanded;
    case SignalField::error: return slot.error;
    case SignalField::measured: break;
  }
  return slot.measured;
}

const FrameResult& DetectorBank::step(const SignalFrame& frame) {
  result_.events.clear();
  result_.stamp_ns = frame.stamp_ns;
  if (started_ && frame.stamp_ns <= last_stamp_ns_) {
    ++rejected_frames_;
    result_.accepted = false;
    for (PairResidual& r : result_.residuals) r.valid = false;
    return result_;
  }
  started_ = true;
  last_stamp_ns_ = frame.stamp_ns;
  ++frames_;
  result_.accepted = true;
  resolve(frame);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    Binding& b = bindings_[p];
    bool present = slots_[b.output].present;
    for (std::size_t k = 0; k < b.inputs.size(); ++k) {
      const SignalSlot& s = slots_[b.inputs[k]];
      present = present && s.present;
      b.values[k] = field_of(s, b.input_fields[k]);
      if (!b.shapes.empty()) b.values[k] = b.shapes[k].apply(b.values[k]);
    }
    if (!present) {
      ++missing_[p];
      PairResidual& r = result_.residuals[p];
      r = PairResidual{};
      r.stamp_ns = frame.stamp_ns;
      r.alarm = pairs_[p].alarm();
      continue;
    }
    // A regime signal that is missing in this frame cannot show the regime holds.
    bool in_regime = true;
    const std::vector<RegimeCondition>& regime = pairs_[p].config().regime;
    for (std::size_t k = 0; k < regime.size(); ++k) {
      const SignalSlot& s = slots_[b.regime[k]];
      const double magnitude = std::abs(field_of(s, regime[k].signal.field));
      in_regime = in_regime && s.present && magnitude >= regime[k].min_abs && magnitude <= regime[k].max_abs;
    }
    const PairStep s = pairs_[p].step(frame.stamp_ns, field_of(slots_[b.output], b.output_field), b.values.data(), in_regime);
    result_.residuals[p] = s.residual;
    if (s.raised || s.cleared) {
      AlarmEvent e;
      e.pair = p;
      e.stamp_ns = frame.stamp_ns;
      e.onset_stamp_ns = s.onset_stamp_ns;
      e.raised = s.raised;
      e.statistic = s.residual.statistic;
      result_.events.push_back(e);
    }
  }
  return result_;
}

}  // namespace vtol::detection
