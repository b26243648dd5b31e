// Offline ALFA evaluation through the streaming detector API, with optional traces.
#include "vtol/alfa/evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>
#include <set>

#include "vtol/alfa/report.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::alfa {

EvalConfig load_eval_config(const std::string& path) { return load_eval_config(ConfigNode::load_file(path)); }

EvalConfig load_eval_config(const ConfigNode& root) {
  root.allow_only({"frames", "detector", "cv"});
  EvalConfig c;
  c.file = root.file();
  c.frames = load_frame_spec(root["frames"]);
  const ConfigNode detector = root["detector"];
  c.detector = detection::load_detector_setup(detector);
  std::set<std::string> carried;
  for (const SignalSource& s : c.frames.signals) carried.insert(s.name);
  const ConfigNode pairs = detector["pairs"];
  for (std::size_t i = 0; i < c.detector.bank.pairs.size(); ++i) {
    const detection::PairDetectorConfig& p = c.detector.bank.pairs[i];
    std::vector<std::string> used{p.output.signal};
    for (const auto& in : p.inputs) used.push_back(in.signal);
    for (const auto& r : p.regime) used.push_back(r.signal.signal);
    for (const std::string& s : used) {
      if (!carried.count(s)) pairs.at(i).fail("signal '" + s + "' is not in frames.signals");
    }
  }
  try {
    detection::DetectorBank check(c.detector.bank);
  } catch (const std::invalid_argument& e) {
    detector.fail(e.what());
  }
  return c;
}

namespace {

class TraceWriter {
 public:
  TraceWriter(const std::string& path, const FrameSpec& frames, const detection::DetectorBank& bank)
      : out_(path) {
    if (!out_) throw InputError(path, 0, "cannot write trace");
    out_ << std::setprecision(10) << "stamp_ns";
    for (const SignalSource& s : frames.signals) out_ << ',' << s.name << ".commanded," << s.name << ".measured";
    for (std::size_t p = 0; p < bank.pair_count(); ++p) {
      const std::string& n = bank.pair_name(p);
      out_ << ',' << n << ".prediction," << n << ".measured," << n << ".error," << n << ".z," << n
           << ".statistic," << n << ".stabilised," << n << ".alarm";
    }
    out_ << '\n';
  }
  void row(const SignalFrame& f, const detection::FrameResult& r) {
    out_ << f.stamp_ns;
    for (const SignalSample& s : f.signals) {
      if (s.valid) {
        out_ << ',' << s.commanded << ',' << s.measured;
      } else {
        out_ << ",nan,nan";
      }
    }
    for (const detection::PairResidual& p : r.residuals) {
      if (p.valid) {
        out_ << ',' << p.prediction << ',' << p.measured << ',' << p.error << ',' << p.z_score << ',' << p.statistic
             << ',' << (p.stabilised ? 1 : 0);
      } else {
        out_ << ",nan,nan,nan,nan,nan,0";
      }
      out_ << ',' << (p.alarm ? 1 : 0);
    }
    out_ << '\n';
  }

 private:
  std::ofstream out_;
};

void write_trace_meta(const std::string& path, const SequenceResult& r, const EvalConfig& config) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write trace");
  out << std::setprecision(12) << "{\"sequence\": " << json_quoted(r.entry.sequence)
      << ", \"failed\": " << json_quoted(r.entry.failed) << ", \"first_stamp_ns\": " << r.first_stamp_ns
      << ", \"onset_ns\": ";
  if (r.entry.onset_ns) {
    out << *r.entry.onset_ns;
  } else {
    out << "null";
  }
  out << ", \"outcome\": \"" << outcome_name(r.verdict.outcome) << "\", \"first_detection_ns\": ";
  if (r.verdict.first_detection_ns) {
    out << *r.verdict.first_detection_ns;
  } else {
    out << "null";
  }
  out << ", \"first_alarm_pair\": " << json_quoted(r.first_alarm_pair) << ", \"pairs\": [";
  for (std::size_t i = 0; i < config.detector.bank.pairs.size(); ++i) {
    const auto& p = config.detector.bank.pairs[i];
    const bool effectiveness = p.model == detection::ChannelModel::effectiveness;
    // An effectiveness channel alarms when its ratio falls below the (positive) threshold.
    const char* dir = effectiveness                                             ? "ratio_below"
                      : p.monitor.direction == detection::AlarmDirection::above ? "above"
                      : p.monitor.direction == detection::AlarmDirection::below ? "below"
                                                                                : "both";
    out << (i ? ", " : "") << "{\"name\": " << json_quoted(p.name) << ", \"model\": \""
        << (effectiveness ? "effectiveness" : "arx") << "\", \"output\": " << json_quoted(p.output.signal)
        << ", \"threshold\": " << p.monitor.threshold << ", \"direction\": \"" << dir
        << "\", \"persistence_samples\": " << p.monitor.persistence_samples
        << ", \"contradiction_hold_samples\": " << p.monitor.contradiction_hold_samples << "}";
  }
  out << "], \"alarms\": [";
  for (std::size_t i = 0; i < r.alarms.size(); ++i) {
    out << (i ? ", " : "") << "{\"pair\": " << json_quoted(r.alarms[i].pair) << ", \"stamp_ns\": " << r.alarms[i].stamp_ns
        << ", \"raised\": " << (r.alarms[i].raised ? "true" : "false") << "}";
  }
  out << "]}\n";
}

}  // namespace

SequenceResult evaluate_sequence(const std::string& data_dir, const ManifestEntry& entry, const EvalConfig& config,
                                 double timeout_s, const std::string& trace_dir) {
  SequenceResult result;
  result.entry = entry;
  SequenceFrames frames = assemble_frames(data_dir + "/" + entry.sequence, config.frames);
  result.topics = frames.topics;
  result.stale_samples = frames.stale_samples;
  result.first_stamp_ns = frames.frames.front().stamp_ns;

  detection::DetectorBank bank(config.detector.bank);
  std::unique_ptr<TraceWriter> trace;
  if (!trace_dir.empty()) trace = std::make_unique<TraceWriter>(trace_dir + "/" + entry.sequence + ".csv", config.frames, bank);
  std::vector<std::int64_t> detections;
  for (const SignalFrame& frame : frames.frames) {
    const detection::FrameResult& r = bank.step(frame);
    for (const detection::AlarmEvent& e : r.events) {
      result.alarms.push_back({bank.pair_name(e.pair), e.stamp_ns, e.raised});
      if (e.raised) {
        if (detections.empty()) result.first_alarm_pair = bank.pair_name(e.pair);
        detections.push_back(e.stamp_ns);
      }
    }
    if (trace) trace->row(frame, r);
  }
  result.frames = bank.frames();
  result.verdict = judge_sequence(entry.onset_ns, detections, timeout_s);
  if (!trace_dir.empty()) write_trace_meta(trace_dir + "/" + entry.sequence + ".json", result, config);
  return result;
}

EvaluationReport summarize_report(std::vector<SequenceResult> sequences, double timeout_s) {
  EvaluationReport report;
  report.timeout_s = timeout_s;
  report.sequences = std::move(sequences);
  std::vector<Verdict> all;
  std::map<std::string, std::vector<Verdict>> by_failure;
  std::vector<std::pair<std::string, std::vector<Verdict>>> by_folder;
  for (const SequenceResult& r : report.sequences) {
    all.push_back(r.verdict);
    by_failure[r.entry.failed].push_back(r.verdict);
    const auto same = [&](const auto& f) { return f.first == r.folder; };
    auto it = std::find_if(by_folder.begin(), by_folder.end(), same);
    if (it == by_folder.end()) it = by_folder.insert(by_folder.end(), std::make_pair(r.folder, std::vector<Verdict>{}));
    it->second.push_back(r.verdict);
  }
  report.total = summarize(all);
  for (const auto& [type, verdicts] : by_failure) report.by_failure[type] = summarize(verdicts);
  for (const auto& [folder, verdicts] : by_folder) report.per_folder.push_back({folder, summarize(verdicts)});
  return report;
}

EvaluationReport evaluate(const std::vector<DataSet>& data, const EvalConfig& config, double timeout_s,
                          const std::string& trace_dir) {
  std::vector<SequenceResult> results;
  for (const DataSet& set : data) {
    for (const ManifestEntry& entry : set.manifest) {
      results.push_back(evaluate_sequence(set.dir, entry, config, timeout_s, trace_dir));
      results.back().folder = set.dir;
    }
  }
  return summarize_report(std::move(results), timeout_s);
}

EvaluationReport evaluate(const std::string& data_dir, const std::vector<ManifestEntry>& manifest,
                          const EvalConfig& config, double timeout_s, const std::string& trace_dir) {
  return evaluate(std::vector<DataSet>{{data_dir, manifest}}, config, timeout_s, trace_dir);
}

std::vector<std::int64_t> detection_stamps(const SequenceFrames& frames, const detection::DetectorBankConfig& config) {
  detection::DetectorBank bank(config);
  std::vector<std::int64_t> stamps;
  for (const SignalFrame& frame : frames.frames) {
    for (const detection::AlarmEvent& e : bank.step(frame).events) {
      if (e.raised) stamps.push_back(e.stamp_ns);
    }
  }
  return stamps;
}

}  // namespace vtol::alfa
