// Printing an EvaluationReport: a per-sequence table with per-failure-type and total
// metrics for people, or one JSON object for scripts (keys accuracy, precision, recall as
// fractions, mean_detection_s, max_detection_s, tp, fp, tn, fn, sequences, by_failure).
#pragma once

#include <ostream>
#include <string>

#include "vtol/alfa/evaluation.hpp"

namespace vtol::alfa {

// A JSON string literal for `s` (quotes and backslashes escaped).
std::string json_quoted(const std::string& s);

void print_table(std::ostream& out, const EvaluationReport& report);
void print_json(std::ostream& out, const EvaluationReport& report);

}  // namespace vtol::alfa
