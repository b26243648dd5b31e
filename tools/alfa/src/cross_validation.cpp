// Cross-validation: each pair's sub-grid run alone once per flight, grid points combined
// from the pairs' first detections, a choice per fold made on the other folds only.
#include "vtol/alfa/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "vtol/common/errors.hpp"

namespace vtol::alfa {

namespace {

struct Flight {
  std::string folder;
  ManifestEntry entry;
  SequenceFrames frames;
  std::size_t fold = 0;
};

// First detection of one pair on each flight.
using FirstStamps = std::vector<std::optional<std::int64_t>>;

struct PairGrid {
  std::string name;
  std::vector<std::size_t> parameters;             // indices into SearchSpace::parameters
  std::vector<std::size_t> sizes;                  // values per parameter
  std::vector<std::vector<std::size_t>> settings;  // value index per parameter, grid order
  std::vector<FirstStamps> first;                  // per setting
  FirstStamps as_written;
};

FirstStamps run_pair(const std::vector<Flight>& flights, const detection::DetectorBankConfig& bank,
                     const std::string& pair) {
  const detection::DetectorBankConfig one = detection::select_pairs(bank, {pair});
  FirstStamps out;
  for (const Flight& f : flights) {
    const std::vector<std::int64_t> stamps = detection_stamps(f.frames, one);
    if (stamps.empty()) {
      out.emplace_back();
    } else {
      out.emplace_back(*std::min_element(stamps.begin(), stamps.end()));
    }
  }
  return out;
}

// Every combination of value indices, the first size the most significant.
std::vector<std::vector<std::size_t>> product(const std::vector<std::size_t>& sizes) {
  std::vector<std::vector<std::size_t>> all{{}};
  for (std::size_t n : sizes) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& prefix : all) {
      for (std::size_t v = 0; v < n; ++v) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    all = std::move(next);
  }
  return all;
}

struct Earliest {
  std::optional<std::int64_t> stamp;
  std::size_t pair = 0;
};

// The bank's first detection on flight f when pair p runs with stamps[p].
Earliest earliest(const std::vector<const FirstStamps*>& stamps, std::size_t f) {
  Earliest e;
  for (std::size_t p = 0; p < stamps.size(); ++p) {
    const std::optional<std::int64_t>& s = (*stamps[p])[f];
    if (s && (!e.stamp || *s < *e.stamp)) e = {s, p};
  }
  return e;
}

// One grid point's verdicts on some flights: what the choice is made on.
struct Tally {
  int correct = 0;
  int fp = 0;

  void add(const Verdict& v) {
    correct += (v.outcome == Outcome::true_positive || v.outcome == Outcome::true_negative) ? 1 : 0;
    fp += v.outcome == Outcome::false_positive ? 1 : 0;
  }
  Tally minus(const Tally& o) const { return {correct - o.correct, fp - o.fp}; }
  bool operator==(const Tally& o) const { return correct == o.correct && fp == o.fp; }
};

// Strictly better: more correct verdicts, then fewer false positives.
bool better(const Tally& a, const Tally& b) {
  if (a.correct != b.correct) return a.correct > b.correct;
  return a.fp < b.fp;
}

class Grid {
 public:
  // `where`: the cv.parameters node, for a grid too large to search.
  Grid(std::vector<PairGrid> pairs, const ConfigNode& where) : pairs_(std::move(pairs)) {
    for (const PairGrid& p : pairs_) pair_settings_.push_back(p.settings.empty() ? 1 : p.settings.size());
    points_ = 1;
    for (std::size_t n : pair_settings_) {
      if (points_ > kMaxGridPoints / n) where.fail("the grid has more than " + std::to_string(kMaxGridPoints) + " points");
      points_ *= n;
    }
    stamps_.resize(pairs_.size());
    // Each parameter is one digit of the point index: pairs in order, a pair's parameters in
    // cv order, the last the least significant.
    std::size_t stride = 1;
    for (std::size_t p = pairs_.size(); p-- > 0;) {
      for (std::size_t k = pairs_[p].parameters.size(); k-- > 0;) {
        digits_.push_back({stride, pairs_[p].sizes[k]});
        stride *= pairs_[p].sizes[k];
      }
    }
  }
  std::size_t points() const { return points_; }

  // Selects grid point `point` (mixed radix, first pair most significant).
  const std::vector<const FirstStamps*>& at(std::size_t point) {
    for (std::size_t p = pairs_.size(); p-- > 0;) {
      const std::size_t s = point % pair_settings_[p];
      point /= pair_settings_[p];
      stamps_[p] = pairs_[p].settings.empty() ? &pairs_[p].as_written : &pairs_[p].first[s];
    }
    return stamps_;
  }
  const std::vector<const FirstStamps*>& as_written() {
    for (std::size_t p = 0; p < pairs_.size(); ++p) stamps_[p] = &pairs_[p].as_written;
    return stamps_;
  }
  // Value label per parameter at `point`.
  std::vector<std::string> values(std::size_t point, const SearchSpace& space) const {
    std::vector<std::string> labels(space.parameters.size());
    for (std::size_t p = pairs_.size(); p-- > 0;) {
      const std::size_t s = point % pair_settings_[p];
      point /= pair_settings_[p];
      for (std::size_t k = 0; k < pairs_[p].parameters.size(); ++k) {
        const std::size_t param = pairs_[p].parameters[k];
        labels[param] = space.parameters[param].labels[pairs_[p].settings[s][k]];
      }
    }
    return labels;
  }
  const std::string& pair_name(std::size_t p) const { return pairs_[p].name; }

  // Points one value away from `point` in one parameter.
  void neighbours(std::size_t point, std::vector<std::size_t>& out) const {
    out.clear();
    for (const Digit& d : digits_) {
      const std::size_t value = (point / d.stride) % d.size;
      if (value > 0) out.push_back(point - d.stride);
      if (value + 1 < d.size) out.push_back(point + d.stride);
    }
  }

 private:
  struct Digit {
    std::size_t stride;
    std::size_t size;
  };
  std::vector<PairGrid> pairs_;
  std::vector<Digit> digits_;
  std::vector<std::size_t> pair_settings_;
  std::size_t points_ = 1;
  std::vector<const FirstStamps*> stamps_;
};

SequenceResult result_of(const Flight& f, const Earliest& e, const Grid& grid, double timeout_s) {
  SequenceResult r;
  r.folder = f.folder;
  r.entry = f.entry;
  r.first_stamp_ns = f.frames.frames.front().stamp_ns;
  r.frames = static_cast<long>(f.frames.frames.size());
  if (e.stamp) r.first_alarm_pair = grid.pair_name(e.pair);
  r.verdict = judge_sequence(f.entry.onset_ns, e.stamp ? std::vector<std::int64_t>{*e.stamp} : std::vector<std::int64_t>{},
                             timeout_s);
  return r;
}

std::vector<Flight> load_flights(const std::vector<DataSet>& data, const EvalConfig& config, FoldKind folds,
                                 std::size_t& fold_count) {
  std::vector<Flight> flights;
  std::map<std::string, std::size_t> fold_of_day;
  for (const DataSet& set : data) {
    for (const ManifestEntry& entry : set.manifest) {
      Flight f{set.dir, entry, assemble_frames(set.dir + "/" + entry.sequence, config.frames), 0};
      if (f.frames.frames.empty()) throw InputError(set.dir + "/" + entry.sequence, 0, "no frame in this sequence");
      if (folds == FoldKind::flight) {
        f.fold = flights.size();
      } else {
        const std::string day = flight_day(entry.sequence);
        if (day.empty()) throw InputError(set.dir + "/manifest.csv", 0, "no YYYY-MM-DD in '" + entry.sequence + "' for day folds");
        f.fold = fold_of_day.emplace(day, fold_of_day.size()).first->second;
      }
      flights.push_back(std::move(f));
    }
  }
  fold_count = folds == FoldKind::flight ? flights.size() : fold_of_day.size();
  return flights;
}

// The point to ship given a tally per point: the best tally; among the points that share it,
// the one whose neighbours (one value away in one parameter) score best on average, so that
// a choice sits on a plateau rather than on an edge where the next flight may fall off;
// then the first in grid order.
template <typename TallyOf>
std::size_t choose(const Grid& grid, const TallyOf& tally_of) {
  Tally best = tally_of(0);
  for (std::size_t point = 1; point < grid.points(); ++point) {
    if (better(tally_of(point), best)) best = tally_of(point);
  }
  std::size_t chosen = 0;
  double chosen_correct = -1.0, chosen_fp = 0.0;
  std::vector<std::size_t> near;
  for (std::size_t point = 0; point < grid.points(); ++point) {
    if (!(tally_of(point) == best)) continue;
    grid.neighbours(point, near);
    double correct = best.correct, fp = best.fp;
    for (std::size_t n : near) {
      correct += tally_of(n).correct;
      fp += tally_of(n).fp;
    }
    correct /= static_cast<double>(near.size() + 1);
    fp /= static_cast<double>(near.size() + 1);
    if (correct > chosen_correct + 1e-12 || (std::abs(correct - chosen_correct) <= 1e-12 && fp < chosen_fp - 1e-12)) {
      chosen = point;
      chosen_correct = correct;
      chosen_fp = fp;
    }
  }
  return chosen;
}

}  // namespace

CvReport cross_validate(const std::vector<DataSet>& data, const std::string& config_path, std::optional<FoldKind> folds,
                        double timeout_s) {
  const ConfigNode root = ConfigNode::load_file(config_path);
  const EvalConfig base = load_eval_config(root);
  const SearchSpace space = load_search_space(root);
  CvReport report;
  report.folds = folds.value_or(space.folds);
  for (const SearchParameter& p : space.parameters) {
    report.parameters.push_back(p.name());
    report.candidates.push_back(p.labels);
  }
  const std::vector<Flight> flights = load_flights(data, base, report.folds, report.fold_count);

  std::vector<PairGrid> pairs;
  for (const detection::PairDetectorConfig& pc : base.detector.bank.pairs) {
    PairGrid g;
    g.name = pc.name;
    for (std::size_t k = 0; k < space.parameters.size(); ++k) {
      if (space.parameters[k].pair != pc.name) continue;
      g.parameters.push_back(k);
      g.sizes.push_back(space.parameters[k].values.size());
    }
    g.as_written = run_pair(flights, base.detector.bank, g.name);
    if (!g.parameters.empty()) {
      g.settings = product(g.sizes);
      for (const std::vector<std::size_t>& setting : g.settings) {
        const ConfigNode edited = with_values(root, space, g.parameters, setting);
        EvalConfig candidate;
        try {
          candidate = load_eval_config(edited);
        } catch (const ConfigError& e) {
          space.parameters[g.parameters.front()].where.fail("a grid point of pair '" + g.name + "' is rejected: " + e.what());
        }
        g.first.push_back(run_pair(flights, candidate.detector.bank, g.name));
      }
    }
    pairs.push_back(std::move(g));
  }
  Grid grid(std::move(pairs), root["cv"]["parameters"]);
  report.grid_points = grid.points();

  // One pass over the grid: every point's tally per fold; the last column is the total.
  const std::size_t columns = report.fold_count + 1;
  std::vector<Tally> tallies(grid.points() * columns);
  for (std::size_t point = 0; point < grid.points(); ++point) {
    const auto& stamps = grid.at(point);
    Tally* row = &tallies[point * columns];
    for (std::size_t f = 0; f < flights.size(); ++f) {
      const Earliest e = earliest(stamps, f);
      const Verdict v = judge_sequence(flights[f].entry.onset_ns,
                                       e.stamp ? std::vector<std::int64_t>{*e.stamp} : std::vector<std::int64_t>{}, timeout_s);
      row[flights[f].fold].add(v);
      row[report.fold_count].add(v);
    }
  }
  const auto training = [&](std::size_t fold) {
    return [&, fold](std::size_t point) {
      const Tally& total = tallies[point * columns + report.fold_count];
      return fold == report.fold_count ? total : total.minus(tallies[point * columns + fold]);
    };
  };
  std::vector<std::size_t> best_point(report.fold_count);
  for (std::size_t k = 0; k < report.fold_count; ++k) best_point[k] = choose(grid, training(k));
  const std::size_t best_all_point = choose(grid, training(report.fold_count));

  std::vector<SequenceResult> as_written, best, held_out;
  std::vector<bool> fold_reported(report.fold_count, false);
  report.choices.resize(report.fold_count);
  for (std::size_t f = 0; f < flights.size(); ++f) {
    as_written.push_back(result_of(flights[f], earliest(grid.as_written(), f), grid, timeout_s));
    best.push_back(result_of(flights[f], earliest(grid.at(best_all_point), f), grid, timeout_s));
    const std::size_t k = flights[f].fold;
    held_out.push_back(result_of(flights[f], earliest(grid.at(best_point[k]), f), grid, timeout_s));
    if (!fold_reported[k]) {
      report.choices[k] = {report.folds == FoldKind::flight ? flights[f].entry.sequence : flight_day(flights[f].entry.sequence),
                           grid.values(best_point[k], space)};
      fold_reported[k] = true;
    }
  }
  report.in_sample = summarize_report(std::move(as_written), timeout_s);
  report.in_sample_best = summarize_report(std::move(best), timeout_s);
  report.best_values = grid.values(best_all_point, space);
  report.cross_validated = summarize_report(std::move(held_out), timeout_s);
  return report;
}

}  // namespace vtol::alfa
