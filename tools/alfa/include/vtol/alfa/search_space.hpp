// The `cv:` block of an alfa*.yaml: the detector parameters a cross-validation may choose,
// the values it may choose between, and how flights are grouped into folds.
//
//   cv:
//     folds: flight        # flight: leave one flight out; day: leave one day's flights out
//     parameters:
//       - {pair: thrust, key: threshold, values: [4.0, 4.5, 5.0]}
//       - {pair: thrust, key: regime.0.max_abs, values: [15, 20]}
//
// `key` is a dotted path inside that pair's entry of detector.pairs (a number indexes a
// list); a last key the pair does not set (it takes the defaults' value) is added to the
// pair. Parameters belong to one pair each, so that a search can run each pair alone and
// combine the pairs afterwards (pairs share nothing: detector_bank.hpp). List the values in
// order of preference: ties are broken towards the first.
#pragma once

#include <string>
#include <vector>

#include "vtol/common/config.hpp"

namespace vtol::alfa {

enum class FoldKind { flight, day };

struct SearchParameter {
  std::string pair;                 // name in detector.pairs
  std::string key;                  // dotted path inside the pair
  std::vector<YAML::Node> values;
  std::vector<std::string> labels;  // values as written, for reports
  ConfigNode where;                 // the cv.parameters entry (errors point here)

  std::string name() const { return pair + "." + key; }
};

struct SearchSpace {
  FoldKind folds = FoldKind::flight;
  std::vector<SearchParameter> parameters;
};

// Reads `cv:` of the whole document `root`; ConfigError when it is missing or names a pair
// that detector.pairs does not define.
SearchSpace load_search_space(const ConfigNode& root);

// A deep copy of `root` with parameters[k] set to its values[choice[k]] for every k in
// `chosen` (indices into space.parameters, choice parallel to it). ConfigError at the
// parameter's cv entry when its key cannot be set.
ConfigNode with_values(const ConfigNode& root, const SearchSpace& space, const std::vector<std::size_t>& chosen,
                       const std::vector<std::size_t>& choice);

// "day" of an ALFA sequence: the first YYYY-MM-DD in its name; empty when there is none.
std::string flight_day(const std::string& sequence);

}  // namespace vtol::alfa
