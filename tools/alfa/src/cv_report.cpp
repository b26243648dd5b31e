// Table and JSON output of a cross-validation (declared in cross_validation.hpp).
#include <algorithm>
#include <cstdio>
#include <ostream>

#include "vtol/alfa/cross_validation.hpp"
#include "vtol/alfa/report.hpp"

namespace vtol::alfa {

namespace {

const char* fold_name(FoldKind k) { return k == FoldKind::flight ? "flight" : "day"; }

void json_values(std::ostream& out, const std::vector<std::string>& names, const std::vector<std::string>& values) {
  out << "{";
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << json_quoted(names[i]) << ": " << json_quoted(values[i]);
  out << "}";
}

void values_line(std::ostream& out, const std::vector<std::string>& names, const std::vector<std::string>& values) {
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i] << " = " << values[i];
}

}  // namespace

void print_cv_table(std::ostream& out, const CvReport& r) {
  out << "cross-validation: leave one " << fold_name(r.folds) << " out, " << r.in_sample.sequences.size() << " flights in "
      << r.fold_count << " folds, grid of " << r.grid_points << " points\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    out << "  " << r.parameters[i] << ":";
    for (const std::string& v : r.candidates[i]) out << " " << v;
    out << "\n";
  }
  out << "\n== in-sample, the configuration as written\n";
  print_summary(out, r.in_sample);
  out << "\n== in-sample, the grid point chosen on every flight (optimistic): ";
  values_line(out, r.parameters, r.best_values);
  out << "\n";
  print_summary(out, r.in_sample_best);
  out << "\n== cross-validated: each fold scored with the point chosen on the other folds\n";
  print_summary(out, r.cross_validated);
  out << "\nper flight: in-sample (as written) / cross-validated, first alarm\n";
  char buf[256];
  for (std::size_t i = 0; i < r.cross_validated.sequences.size(); ++i) {
    const SequenceResult& a = r.in_sample.sequences[i];
    const SequenceResult& c = r.cross_validated.sequences[i];
    const auto delay = [](const SequenceResult& s) {
      return s.verdict.detection_s ? std::to_string(*s.verdict.detection_s).substr(0, 4) : std::string("-");
    };
    std::snprintf(buf, sizeof buf, "  %-62s %-14s %s %5s / %s %5s %s\n", c.entry.sequence.c_str(), c.entry.failed.c_str(),
                  outcome_name(a.verdict.outcome), delay(a).c_str(), outcome_name(c.verdict.outcome), delay(c).c_str(),
                  c.first_alarm_pair.c_str());
    out << buf;
  }
  // How stable the choice is: per parameter, how many folds chose each value.
  out << "\nchoices over the " << r.choices.size() << " folds:\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    out << "  " << r.parameters[i] << ":";
    for (const std::string& v : r.candidates[i]) {
      const auto chose = [&](const FoldChoice& c) { return c.values[i] == v; };
      const long n = std::count_if(r.choices.begin(), r.choices.end(), chose);
      if (n > 0) out << " " << v << " x" << n;
    }
    out << "\n";
  }
}

void print_cv_json(std::ostream& out, const CvReport& r) {
  out << "{\"folds\": \"" << fold_name(r.folds) << "\", \"fold_count\": " << r.fold_count
      << ", \"grid_points\": " << r.grid_points << ", \"parameters\": {";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    out << (i ? ", " : "") << json_quoted(r.parameters[i]) << ": [";
    for (std::size_t v = 0; v < r.candidates[i].size(); ++v) out << (v ? ", " : "") << json_quoted(r.candidates[i][v]);
    out << "]";
  }
  out << "}, \"in_sample\": {";
  json_summary(out, r.in_sample);
  out << "}, \"in_sample_best\": {\"values\": ";
  json_values(out, r.parameters, r.best_values);
  out << ", ";
  json_summary(out, r.in_sample_best);
  out << "}, \"cross_validated\": {";
  json_summary(out, r.cross_validated);
  out << "}, \"choices\": [";
  for (std::size_t i = 0; i < r.choices.size(); ++i) {
    out << (i ? ", " : "") << "{\"held_out\": " << json_quoted(r.choices[i].held_out) << ", \"values\": ";
    json_values(out, r.parameters, r.choices[i].values);
    out << "}";
  }
  out << "]}\n";
}

}  // namespace vtol::alfa
