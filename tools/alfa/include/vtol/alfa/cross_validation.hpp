// Cross-validation of a detector configuration's declared free parameters (its `cv:` block,
// search_space.hpp) over pooled ALFA flights: what a parameter chosen on some flights is
// worth on a flight it was not chosen on.
//
// The grid is the product of the parameters' values. Each pair's own sub-grid is run alone
// on every flight once; a bank's first detection is the earliest of its pairs' first
// detections (pairs share nothing), so every grid point's verdict on every flight follows
// without running the detector again. For each fold (one flight, or one day's flights) the
// grid point with the best score on the other folds is chosen and the fold's flights are
// scored with it: nothing of a held-out flight enters the choice made for it. Choice: most
// correct verdicts, then fewest false positives; among the points tied on both, the one
// whose neighbours (one value away in one parameter) have the most correct verdicts and then
// the fewest false positives on average (a plateau, not an edge: an edge is where the next
// flight falls off), then the first in grid order (values listed in order of preference).
// Detection time does not enter the choice: it would pull every threshold to the edge.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vtol/alfa/evaluation.hpp"
#include "vtol/alfa/search_space.hpp"

namespace vtol::alfa {

struct FoldChoice {
  std::string held_out;              // flight or day
  std::vector<std::string> values;   // per parameter, as labelled in the cv block
};

struct CvReport {
  FoldKind folds = FoldKind::flight;
  std::size_t fold_count = 0;
  std::size_t grid_points = 0;
  std::vector<std::string> parameters;          // "pair.key"
  std::vector<std::vector<std::string>> candidates;  // per parameter, its values
  EvaluationReport in_sample;                   // the configuration as written, every flight
  EvaluationReport in_sample_best;              // the point chosen on every flight: optimistic
  std::vector<std::string> best_values;
  EvaluationReport cross_validated;             // each fold scored with the point chosen without it
  std::vector<FoldChoice> choices;
};

// Runs the search; `folds` overrides cv.folds. ConfigError on a bad cv block or a grid
// point the detector rejects; InputError on unreadable flights, or day folds for a
// sequence name without a date. Refuses grids above kMaxGridPoints.
constexpr std::size_t kMaxGridPoints = 200'000;
CvReport cross_validate(const std::vector<DataSet>& data, const std::string& config_path,
                        std::optional<FoldKind> folds, double timeout_s);

void print_cv_table(std::ostream& out, const CvReport& report);
void print_cv_json(std::ostream& out, const CvReport& report);

}  // namespace vtol::alfa
