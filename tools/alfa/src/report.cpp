// Table and JSON output of the ALFA evaluation.
#include "vtol/alfa/report.hpp"

#include <cstdio>
#include <string>

namespace vtol::alfa {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string optional_s(const std::optional<double>& v, int digits = 2) { return v ? fixed(*v, digits) : "-"; }
std::string json_optional(const std::optional<double>& v) { return v ? fixed(*v, 4) : "null"; }

void metrics_row(std::ostream& out, const std::string& name, const Metrics& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-16s %3d %3d %3d %3d %3d  %6.1f %6.1f %6.1f  %6s %6s\n", name.c_str(),
                m.sequences, m.tp, m.fp, m.tn, m.fn, 100.0 * m.accuracy, 100.0 * m.precision, 100.0 * m.recall,
                optional_s(m.mean_detection_s).c_str(), optional_s(m.max_detection_s).c_str());
  out << buf;
}

void json_metrics(std::ostream& out, const Metrics& m) {
  out << "\"accuracy\": " << fixed(m.accuracy, 6) << ", \"precision\": " << fixed(m.precision, 6)
      << ", \"recall\": " << fixed(m.recall, 6) << ", \"mean_detection_s\": " << json_optional(m.mean_detection_s)
      << ", \"max_detection_s\": " << json_optional(m.max_detection_s) << ", \"tp\": " << m.tp << ", \"fp\": " << m.fp
      << ", \"tn\": " << m.tn << ", \"fn\": " << m.fn << ", \"sequences\": " << m.sequences;
}

double seconds_between(std::int64_t later, std::int64_t earlier) { return static_cast<double>(later - earlier) * 1e-9; }

}  // namespace

std::string json_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void print_table(std::ostream& out, const EvaluationReport& report) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-66s %-14s %7s %4s %8s %8s  %s\n", "sequence", "failed", "onset_s", "out",
                "first_s", "delay_s", "first alarm");
  out << buf;
  for (const SequenceResult& r : report.sequences) {
    const std::string onset = r.entry.onset_ns ? fixed(seconds_between(*r.entry.onset_ns, r.first_stamp_ns), 2) : "-";
    const std::string first =
        r.verdict.first_detection_ns ? fixed(seconds_between(*r.verdict.first_detection_ns, r.first_stamp_ns), 2) : "-";
    std::snprintf(buf, sizeof buf, "%-66s %-14s %7s %4s %8s %8s  %s\n", r.entry.sequence.c_str(),
                  r.entry.failed.c_str(), onset.c_str(), outcome_name(r.verdict.outcome), first.c_str(),
                  optional_s(r.verdict.detection_s).c_str(), r.first_alarm_pair.c_str());
    out << buf;
  }
  out << "\ntimeout " << (report.timeout_s > 0 ? fixed(report.timeout_s, 1) + " s" : std::string("none")) << "\n";
  print_summary(out, report);
}

void json_summary(std::ostream& out, const EvaluationReport& report) {
  json_metrics(out, report.total);
  out << ", \"timeout_s\": " << fixed(report.timeout_s, 3) << ", \"per_folder\": {";
  for (std::size_t i = 0; i < report.per_folder.size(); ++i) {
    out << (i ? ", " : "") << json_quoted(report.per_folder[i].folder) << ": {";
    json_metrics(out, report.per_folder[i].metrics);
    out << "}";
  }
  out << "}, \"by_failure\": {";
  bool first = true;
  for (const auto& [type, m] : report.by_failure) {
    out << (first ? "" : ", ") << json_quoted(type) << ": {";
    json_metrics(out, m);
    out << "}";
    first = false;
  }
  out << "}, \"results\": [";
  for (std::size_t i = 0; i < report.sequences.size(); ++i) {
    const SequenceResult& r = report.sequences[i];
    out << (i ? ", " : "") << "{\"sequence\": " << json_quoted(r.entry.sequence) << ", \"folder\": " << json_quoted(r.folder)
        << ", \"failed\": " << json_quoted(r.entry.failed) << ", \"outcome\": \"" << outcome_name(r.verdict.outcome)
        << "\", \"detection_s\": " << json_optional(r.verdict.detection_s) << ", \"onset_s\": "
        << (r.entry.onset_ns ? fixed(seconds_between(*r.entry.onset_ns, r.first_stamp_ns), 3) : "null")
        << ", \"first_detection_s\": "
        << (r.verdict.first_detection_ns ? fixed(seconds_between(*r.verdict.first_detection_ns, r.first_stamp_ns), 3)
                                         : "null")
        << ", \"first_alarm_pair\": " << json_quoted(r.first_alarm_pair) << ", \"frames\": " << r.frames << "}";
  }
  out << "]";
}

void print_json(std::ostream& out, const EvaluationReport& report) {
  out << "{";
  json_summary(out, report);
  out << "}\n";
}

void print_summary(std::ostream& out, const EvaluationReport& report) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-16s %3s %3s %3s %3s %3s  %6s %6s %6s  %6s %6s\n", "failure", "n", "tp", "fp",
                "tn", "fn", "acc%", "prec%", "rec%", "mean_s", "max_s");
  out << buf;
  for (const auto& [type, m] : report.by_failure) metrics_row(out, type, m);
  if (report.per_folder.size() > 1) {
    for (const FolderMetrics& f : report.per_folder) {
      out << "folder " << f.folder << "\n";
      metrics_row(out, "  total", f.metrics);
    }
    metrics_row(out, "pooled", report.total);
  } else {
    metrics_row(out, "total", report.total);
  }
}

}  // namespace vtol::alfa
