// Offline evaluation of the detector core on ALFA sequences: assemble each sequence's
// frames, feed them one at a time to a DetectorBank (the same streaming call a detector node
// makes per received SignalFrame), collect the alarms and judge them by the dataset's
// protocol. Optionally writes a per-sequence trace (CSV of signals and residuals, JSON of
// onset and alarms) for tools/plot_detection.py.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "vtol/alfa/frame_assembly.hpp"
#include "vtol/alfa/manifest.hpp"
#include "vtol/alfa/protocol.hpp"
#include "vtol/detection/detection_config.hpp"

namespace vtol::alfa {

struct EvalConfig {
  std::string file;
  FrameSpec frames;
  detection::DetectorSetup detector;
};

// Reads `frames:` and `detector:` of an alfa*.yaml; ConfigError on any bad field, including
// a pair that reads a signal the frames do not carry. The second form reads an already
// loaded (or edited) document; `root.file()` names it in errors.
EvalConfig load_eval_config(const std::string& path);
EvalConfig load_eval_config(const ConfigNode& root);

// One data folder and the manifest entries to run from it.
struct DataSet {
  std::string dir;
  std::vector<ManifestEntry> manifest;
};

struct AlarmRecord {
  std::string pair;
  std::int64_t stamp_ns = 0;
  bool raised = false;
};

struct SequenceResult {
  std::string folder;                  // DataSet::dir it came from
  ManifestEntry entry;
  Verdict verdict;
  std::int64_t first_stamp_ns = 0;     // first frame of the sequence
  std::string first_alarm_pair;        // pair that raised the first detection
  std::vector<AlarmRecord> alarms;
  long frames = 0;
  long stale_samples = 0;
  std::vector<TopicReport> topics;
};

struct FolderMetrics {
  std::string folder;
  Metrics metrics;
};

struct EvaluationReport {
  double timeout_s = 0.0;
  std::vector<SequenceResult> sequences;
  Metrics total;                               // pooled over every folder
  std::map<std::string, Metrics> by_failure;   // key: manifest `failed`
  std::vector<FolderMetrics> per_folder;       // in the order the folders were given
};

// Fills total, by_failure and per_folder from `sequences` (whose verdicts are set).
EvaluationReport summarize_report(std::vector<SequenceResult> sequences, double timeout_s);

// Runs one sequence; writes <trace_dir>/<sequence>.csv and .json when trace_dir is not empty.
SequenceResult evaluate_sequence(const std::string& data_dir, const ManifestEntry& entry, const EvalConfig& config,
                                 double timeout_s, const std::string& trace_dir);

// Every sequence of every folder, pooled and per folder.
EvaluationReport evaluate(const std::vector<DataSet>& data, const EvalConfig& config, double timeout_s,
                          const std::string& trace_dir);
EvaluationReport evaluate(const std::string& data_dir, const std::vector<ManifestEntry>& manifest,
                          const EvalConfig& config, double timeout_s, const std::string& trace_dir);

// Stamps at which `bank` raises an alarm over `frames` (any pair): what the protocol judges.
std::vector<std::int64_t> detection_stamps(const SequenceFrames& frames, const detection::DetectorBankConfig& bank);

}  // namespace vtol::alfa
