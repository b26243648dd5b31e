// Cross-validation: each pair's sub-grid run alone once per flight, grid points combined
// from the pairs' first detections, a choice per fold made on the other folds only.
#include "vtol/alfa/cross_validation.hpp"

#include <algorithm>
#include <limits>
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

struct Score {
  int correct = 0;
  int fp = 0;
  int tp = 0;
  double detection_sum_s = 0.0;

  void add(const Verdict& v) {
    correct += (v.outcome == Outcome::true_positive || v.outcome == Outcome::true_negative) ? 1 : 0;
    fp += v.outcome == Outcome::false_positive ? 1 : 0;
    if (v.outcome == Outcome::true_positive) {
      ++tp;
      detection_sum_s += *v.detection_s;
    }
  }
  Score minus(const Score& o) const { return {correct - o.correct, fp - o.fp, tp - o.tp, detection_sum_s - o.detection_sum_s}; }
  double mean_s() const { return tp > 0 ? detection_sum_s / tp : std::numeric_limits<double>::infinity(); }
};

// Strictly better: ties keep the earlier grid point.
bool better(const Score& a, const Score& b) {
  if (a.correct != b.correct) return a.correct > b.correct;
  if (a.fp != b.fp) return a.fp < b.fp;
  return a.mean_s() < b.mean_s() - 1e-9;
}

class Grid {
 public:
  // `where`: the cv.parameters node, for a grid too large to search.
  Grid(std::vector<PairGrid> pairs, const ConfigNode& where) : pairs_(std::move(pairs)) {
    for (const PairGrid& p : pairs_) sizes_.push_back(p.settings.empty() ? 1 : p.settings.size());
    points_ = 1;
    for (std::size_t n : sizes_) {
      if (points_ > kMaxGridPoints / n) where.fail("the grid has more than " + std::to_string(kMaxGridPoints) + " points");
      points_ *= n;
    }
    stamps_.resize(pairs_.size());
  }
  std::size_t points() const { return points_; }

  // Selects grid point `point` (mixed radix, first pair most significant).
  const std::vector<const FirstStamps*>& at(std::size_t point) {
    for (std::size_t p = pairs_.size(); p-- > 0;) {
      const std::size_t s = point % sizes_[p];
      point /= sizes_[p];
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
      const std::size_t s = point % sizes_[p];
      point /= sizes_[p];
      for (std::size_t k = 0; k < pairs_[p].parameters.size(); ++k) {
        const std::size_t param = pairs_[p].parameters[k];
        labels[param] = space.parameters[param].labels[pairs_[p].settings[s][k]];
      }
    }
    return labels;
  }
  const std::string& pair_name(std::size_t p) const { return pairs_[p].name; }

 private:
  std::vector<PairGrid> pairs_;
  std::vector<std::size_t> sizes_;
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
    std::vector<std::size_t> sizes;
    for (std::size_t k = 0; k < space.parameters.size(); ++k) {
      if (space.parameters[k].pair != pc.name) continue;
      g.parameters.push_back(k);
      sizes.push_back(space.parameters[k].values.size());
    }
    g.as_written = run_pair(flights, base.detector.bank, g.name);
    if (!g.parameters.empty()) {
      g.settings = product(sizes);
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

  // One pass over the grid: every fold's best training score and the best overall.
  std::vector<Score> best_train(report.fold_count);
  std::vector<std::size_t> best_point(report.fold_count, 0);
  std::vector<bool> seen(report.fold_count, false);
  Score best_all;
  std::size_t best_all_point = 0;
  std::vector<Score> per_fold(report.fold_count);
  for (std::size_t point = 0; point < grid.points(); ++point) {
    const auto& stamps = grid.at(point);
    std::fill(per_fold.begin(), per_fold.end(), Score{});
    Score total;
    for (std::size_t f = 0; f < flights.size(); ++f) {
      const Earliest e = earliest(stamps, f);
      const Verdict v = judge_sequence(flights[f].entry.onset_ns,
                                       e.stamp ? std::vector<std::int64_t>{*e.stamp} : std::vector<std::int64_t>{}, timeout_s);
      per_fold[flights[f].fold].add(v);
      total.add(v);
    }
    for (std::size_t k = 0; k < report.fold_count; ++k) {
      const Score train = total.minus(per_fold[k]);
      if (!seen[k] || better(train, best_train[k])) {
        best_train[k] = train;
        best_point[k] = point;
        seen[k] = true;
      }
    }
    if (point == 0 || better(total, best_all)) {
      best_all = total;
      best_all_point = point;
    }
  }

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
