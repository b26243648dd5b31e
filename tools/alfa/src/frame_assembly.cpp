// ALFA sequence -> SignalFrames: one frame per clock-topic message, causal zero-order hold.
#include "vtol/alfa/frame_assembly.hpp"

#include <map>

#include "vtol/common/errors.hpp"

namespace vtol::alfa {

FrameSpec load_frame_spec(const ConfigNode& frames) {
  frames.allow_only({"clock_topic", "max_age_s", "signals"});
  FrameSpec spec;
  spec.clock_topic = frames.get_string("clock_topic");
  spec.max_age_s = frames.get_double_in("max_age_s", 0.0, 3600.0);
  const ConfigNode signals = frames["signals"];
  const std::vector<std::string> names = signals.keys();
  if (names.empty()) signals.fail("expected at least one signal");
  if (names.size() > kMaxFrameSignals) {
    signals.fail(std::to_string(names.size()) + " signals; a SignalFrame carries at most " +
                 std::to_string(kMaxFrameSignals));
  }
  for (const std::string& name : names) {
    const ConfigNode s = signals[name];
    s.allow_only({"topic", "measured", "commanded", "scale"});
    if (name.size() > 23) s.fail("signal name longer than 23 characters (SignalPair.name is string<23>)");
    SignalSource src;
    src.name = name;
    src.topic = s.get_string("topic");
    src.measured_column = s.get_string("measured");
    src.commanded_column = s.get_string_or("commanded", "");
    src.scale = s.get_double_or("scale", 1.0);
    if (src.scale == 0.0) s.fail("scale", "must not be 0");
    spec.signals.push_back(src);
  }
  return spec;
}

namespace {

struct TopicData {
  std::vector<std::string> columns;
  TopicSeries series;
};

std::size_t column_index(const TopicData& t, const std::string& column) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == column) return i;
  }
  return t.columns.size();
}

void want(TopicData& t, const std::string& column) {
  if (!column.empty() && column_index(t, column) == t.columns.size()) t.columns.push_back(column);
}

}  // namespace

SequenceFrames assemble_frames(const std::string& sequence_dir, const FrameSpec& spec) {
  // Read each topic once with the union of the columns it feeds.
  std::map<std::string, TopicData> topics;
  topics[spec.clock_topic];
  for (const SignalSource& s : spec.signals) {
    TopicData& t = topics[s.topic];
    want(t, s.commanded_column);
    want(t, s.measured_column);
  }
  SequenceFrames out;
  for (auto& [name, data] : topics) {
    data.series = read_topic_csv(sequence_dir + "/" + name + ".csv", data.columns);
    out.topics.push_back({name, data.series.rows, data.series.nan_skipped, data.series.out_of_order});
  }

  struct Cursor {
    const TopicSeries* series;
    std::size_t commanded;   // column index, or npos
    std::size_t measured;
    std::size_t next = 0;    // first row not yet consumed
  };
  std::vector<Cursor> cursors;
  for (const SignalSource& s : spec.signals) {
    const TopicData& t = topics.at(s.topic);
    Cursor c{&t.series, s.commanded_column.empty() ? std::string::npos : column_index(t, s.commanded_column),
             column_index(t, s.measured_column)};
    cursors.push_back(c);
  }

  const TopicSeries& clock = topics.at(spec.clock_topic).series;
  const auto max_age_ns = static_cast<std::int64_t>(spec.max_age_s * 1e9);
  out.frames.reserve(clock.size());
  std::int64_t last_stamp = 0;
  for (std::size_t i = 0; i < clock.size(); ++i) {
    const std::int64_t stamp = clock.time_ns[i];
    if (!out.frames.empty() && stamp <= last_stamp) continue;  // duplicate clock stamp: one frame
    last_stamp = stamp;
    SignalFrame frame;
    frame.stamp_ns = stamp;
    frame.signals.resize(spec.signals.size());
    for (std::size_t k = 0; k < spec.signals.size(); ++k) {
      Cursor& c = cursors[k];
      const TopicSeries& s = *c.series;
      while (c.next < s.size() && s.time_ns[c.next] <= stamp) ++c.next;
      SignalSample& sample = frame.signals[k];
      sample.name = spec.signals[k].name;
      if (c.next == 0 || stamp - s.time_ns[c.next - 1] > max_age_ns) {
        sample.valid = false;
        ++out.stale_samples;
        continue;
      }
      const std::size_t row = c.next - 1;
      const double scale = spec.signals[k].scale;
      sample.measured = scale * s.values[c.measured][row];
      sample.commanded = c.commanded == std::string::npos ? 0.0 : scale * s.values[c.commanded][row];
      sample.valid = true;
    }
    out.frames.push_back(std::move(frame));
  }
  if (out.frames.empty()) throw InputError(sequence_dir + "/" + spec.clock_topic + ".csv", 0, "no samples in the clock topic");
  return out;
}

}  // namespace vtol::alfa
