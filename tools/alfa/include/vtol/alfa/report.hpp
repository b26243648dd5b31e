// Printing an EvaluationReport: a per-sequence table with per-failure-type, per-folder and
// pooled metrics for people, or one JSON object for scripts: pooled accuracy, precision,
// recall (fractions), mean_detection_s, max_detection_s, tp, fp, tn, fn, sequences (the
// count), timeout_s, then per_folder and by_failure (the same figures keyed by folder and
// failure type) and results (one entry per sequence).
#pragma once

#include <ostream>
#include <string>

#include "vtol/alfa/evaluation.hpp"

namespace vtol::alfa {

// A JSON string literal for `s` (quotes and backslashes escaped).
std::string json_quoted(const std::string& s);

void print_table(std::ostream& out, const EvaluationReport& report);
void print_json(std::ostream& out, const EvaluationReport& report);

// Pieces for reports that hold several EvaluationReports (vtol-alfa cv): the members of
// print_json's object without its braces, and the metric rows without the sequence table.
void json_summary(std::ostream& out, const EvaluationReport& report);
void print_summary(std::ostream& out, const EvaluationReport& report);

}  // namespace vtol::alfa
