// Several data folders and the cross-validation on small synthetic flights the test writes
// itself (always runs): pooled and per-folder figures, cv's in-sample figures equal eval's,
// the choice for a held-out flight is the one made on the other flights alone, and the
// command line (eval over two folders as JSON, cv errors exit 2 naming the field).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vtol/alfa/cross_validation.hpp"
#include "vtol/alfa/report.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::alfa {
namespace {

constexpr std::int64_t kStart = 1'000'000'000'000;   // ns
constexpr double kRate = 20.0;                       // Hz
constexpr double kLength = 60.0;                     // s

// Two pairs, each a gain from command to response; `gain` sees the fault. cv: thresholds
// that never alarm (as written), always alarm (0.3) or separate the fault from noise (8).
const char* kConfig = R"(frames:
  clock_topic: a
  max_age_s: 1.0
  signals:
    a: {topic: a, commanded: field.commanded, measured: field.measured}
    b: {topic: b, commanded: field.commanded, measured: field.measured}
detector:
  frame_rate_hz: 20
  defaults: {na: 0, bias: false, forgetting: 0.99, settle_s: 2, stabilisation_s: 3, window_s: 0.5,
             scale_memory_s: 20, clip_sigma: 3, persistence_s: 0.25, threshold: 1000}
  pairs:
    - {name: gain, output: a.measured, inputs: [{signal: a.commanded, nb: 1}]}
    - {name: gain_b, output: b.measured, inputs: [{signal: b.commanded, nb: 1}]}
cv:
  folds: flight
  parameters:
    - {pair: gain, key: threshold, values: [1000, 0.3, 8]}
    - {pair: gain_b, key: threshold, values: [1000, 0.3]}
)";

class SyntheticFlights : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("vtol_alfa_cv_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    config_ = (root_ / "config.yaml").string();
    std::ofstream(config_) << kConfig;
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  // A flight whose response `a` loses 3/4 of its gain at `onset_s` (none: healthy).
  void flight(const std::string& folder, const std::string& name, std::optional<double> onset_s, unsigned seed) {
    const std::filesystem::path dir = root_ / folder / name;
    std::filesystem::create_directories(dir);
    std::ofstream a(dir / "a.csv"), b(dir / "b.csv");
    a << "%time,field.commanded,field.measured\n";
    b << "%time,field.commanded,field.measured\n";
    unsigned state = seed;
    const auto noise = [&] {
      state = state * 1664525u + 1013904223u;
      return 0.05 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5);
    };
    for (int k = 0; k < static_cast<int>(kLength * kRate); ++k) {
      const double t = k / kRate;
      const std::int64_t stamp = kStart + static_cast<std::int64_t>(std::llround(t * 1e9));
      const double u = std::sin(0.7 * t) + 0.5 * std::sin(2.3 * t + seed);
      const double gain = (onset_s && t >= *onset_s) ? 0.5 : 2.0;
      a << stamp << ',' << u << ',' << gain * u + noise() << '\n';
      b << stamp << ',' << u << ',' << 1.5 * u + noise() << '\n';
    }
    std::ofstream m(root_ / folder / "manifest.csv", std::ios::app);
    if (m.tellp() == 0) m << "sequence,failed,codes,onset_ns,onset_s_from_first_message\n";
    m << name << ',' << (onset_s ? "engines,engines:1," : "none,,") ;
    if (onset_s) m << kStart + static_cast<std::int64_t>(*onset_s * 1e9) << ',' << *onset_s;
    m << (onset_s ? "\n" : ",\n");
  }
  std::vector<DataSet> data(const std::vector<std::string>& folders) const {
    std::vector<DataSet> sets;
    for (const std::string& f : folders) sets.push_back({(root_ / f).string(), read_manifest((root_ / f / "manifest.csv").string())});
    return sets;
  }
  void two_folders() {
    flight("one", "f_2018-01-01-10-00-00_fault", 40.0, 1);
    flight("one", "f_2018-01-01-11-00-00_fault", 35.0, 2);
    flight("one", "f_2018-01-02-10-00-00_none", std::nullopt, 3);
    flight("two", "f_2018-01-03-10-00-00_fault", 45.0, 4);
    flight("two", "f_2018-01-03-11-00-00_none", std::nullopt, 5);
  }

  std::filesystem::path root_;
  std::string config_;
};

TEST_F(SyntheticFlights, EvalPoolsFoldersAndReportsEachFolder) {
  two_folders();
  ConfigNode doc = ConfigNode::load_file(config_);
  SearchSpace space = load_search_space(doc);
  const EvalConfig detecting = load_eval_config(with_values(doc, space, {0}, {2}));   // gain threshold 8
  const EvaluationReport r = evaluate(data({"one", "two"}), detecting, 5.0, "");
  ASSERT_EQ(r.per_folder.size(), 2u);
  EXPECT_EQ(r.per_folder[0].folder, (root_ / "one").string());
  EXPECT_EQ(r.per_folder[0].metrics.sequences, 3);
  EXPECT_EQ(r.per_folder[1].metrics.sequences, 2);
  EXPECT_EQ(r.total.sequences, 5);
  EXPECT_EQ(r.total.tp, 3);
  EXPECT_EQ(r.total.tn, 2);
  EXPECT_EQ(r.total.fp + r.total.fn, 0);
  ASSERT_TRUE(r.total.mean_detection_s.has_value());
  EXPECT_LT(*r.total.max_detection_s, 1.0) << "a 4x gain loss shows within a second";
  // Pooled = the folders' own evaluations added up.
  const EvaluationReport one = evaluate(data({"one"}), detecting, 5.0, "");
  EXPECT_EQ(one.total.tp + one.total.tn, r.per_folder[0].metrics.tp + r.per_folder[0].metrics.tn);
  // The shipped threshold (1000) never alarms: every fault missed.
  const EvaluationReport silent = evaluate(data({"one", "two"}), load_eval_config(config_), 5.0, "");
  EXPECT_EQ(silent.total.fn, 3);
  EXPECT_EQ(silent.total.tn, 2);
}

TEST_F(SyntheticFlights, CrossValidationChoosesOnTrainingFoldsOnly) {
  two_folders();
  const CvReport cv = cross_validate(data({"one", "two"}), config_, std::nullopt, 5.0);
  EXPECT_EQ(cv.grid_points, 6u);
  EXPECT_EQ(cv.fold_count, 5u);
  // In-sample as written is exactly what eval reports (combining pairs by their first
  // detections changes nothing).
  const EvaluationReport eval = evaluate(data({"one", "two"}), load_eval_config(config_), 5.0, "");
  EXPECT_EQ(cv.in_sample.total.tp, eval.total.tp);
  EXPECT_EQ(cv.in_sample.total.tn, eval.total.tn);
  EXPECT_EQ(cv.in_sample.total.fn, eval.total.fn);
  EXPECT_EQ(cv.best_values, (std::vector<std::string>{"8", "1000"}));
  EXPECT_EQ(cv.cross_validated.total.tp, 3);
  EXPECT_EQ(cv.cross_validated.total.tn, 2);
  ASSERT_EQ(cv.cross_validated.per_folder.size(), 2u);
  EXPECT_EQ(cv.cross_validated.per_folder[1].metrics.sequences, 2);
  // The choice for each held-out flight is the in-sample best of the other flights alone.
  const std::vector<DataSet> all = data({"one", "two"});
  std::size_t k = 0;
  for (std::size_t s = 0; s < all.size(); ++s) {
    for (std::size_t i = 0; i < all[s].manifest.size(); ++i, ++k) {
      std::vector<DataSet> rest = all;
      rest[s].manifest.erase(rest[s].manifest.begin() + static_cast<long>(i));
      const CvReport without = cross_validate(rest, config_, std::nullopt, 5.0);
      EXPECT_EQ(cv.choices[k].held_out, all[s].manifest[i].sequence);
      EXPECT_EQ(cv.choices[k].values, without.best_values) << all[s].manifest[i].sequence;
    }
  }
}

TEST_F(SyntheticFlights, DayFoldsHoldOutEveryFlightOfADay) {
  two_folders();
  const CvReport cv = cross_validate(data({"one", "two"}), config_, FoldKind::day, 5.0);
  EXPECT_EQ(cv.fold_count, 3u);   // 2018-01-01 (two flights), -02, -03 (two flights)
  ASSERT_EQ(cv.choices.size(), 3u);
  EXPECT_EQ(cv.choices[0].held_out, "2018-01-01");
}

TEST_F(SyntheticFlights, AFaultOnlyInTheHeldOutFlightCannotBeLearnt) {
  // Training flights have no fault: any threshold that never alarms is as good as 8 there, so
  // the first listed (1000, never alarm) is kept and the held-out fault is missed.
  flight("one", "f_2018-01-01-10-00-00_fault", 40.0, 1);
  flight("one", "f_2018-01-02-10-00-00_none", std::nullopt, 3);
  flight("one", "f_2018-01-03-10-00-00_none", std::nullopt, 5);
  const CvReport cv = cross_validate(data({"one"}), config_, std::nullopt, 5.0);
  EXPECT_EQ(cv.choices[0].values[0], "1000");
  EXPECT_EQ(cv.cross_validated.sequences[0].verdict.outcome, Outcome::false_negative);
  EXPECT_EQ(cv.in_sample_best.sequences[0].verdict.outcome, Outcome::true_positive) << "in-sample it is found";
}

TEST_F(SyntheticFlights, TiedPointsResolveToThePlateauNotTheEdge) {
  // 8, 12 and 16 all separate the fault from noise; 8 sits next to 0.3 (false alarms
  // everywhere), 16 between detecting values only: it is chosen although 8 is listed first.
  two_folders();
  std::string text = kConfig;
  text = text.substr(0, text.find("cv:")) + "cv: {parameters: [{pair: gain, key: threshold, values: [8, 0.3, 12, 16]}]}\n";
  std::ofstream(config_) << text;
  const CvReport cv = cross_validate(data({"one", "two"}), config_, std::nullopt, 5.0);
  EXPECT_EQ(cv.best_values, (std::vector<std::string>{"16"}));
  EXPECT_EQ(cv.in_sample_best.total.tp + cv.in_sample_best.total.tn, 5);
}

TEST_F(SyntheticFlights, BadSearchSpacesNameTheField) {
  const auto fails_with = [&](const std::string& cv, const std::string& expect) {
    std::string text = kConfig;
    text = text.substr(0, text.find("cv:")) + cv;
    const std::string path = (root_ / "bad.yaml").string();
    std::ofstream(path) << text;
    try {
      load_search_space(ConfigNode::load_file(path));
      FAIL() << "expected a ConfigError for " << cv;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
    }
  };
  fails_with("cv: {parameters: [{pair: nosuch, key: threshold, values: [1]}]}\n", "no pair 'nosuch'");
  fails_with("cv: {parameters: [{pair: gain, key: threshold, values: []}]}\n", "non-empty list of values");
  fails_with("cv: {folds: week, parameters: [{pair: gain, key: threshold, values: [1]}]}\n", "expected flight or day");
  fails_with("cv: {parameters: [{pair: gain, key: a..b, values: [1]}]}\n", "empty component");
}

int run_cli(const std::string& args, std::string& out_text) {
  const std::string out = (std::filesystem::temp_directory_path() / "vtol_alfa_cv_cli.txt").string();
  const int status = std::system((std::string(VTOL_BIN_DIR) + "/vtol-alfa " + args + " >" + out + " 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  out_text = ss.str();
  return WEXITSTATUS(status);
}

TEST_F(SyntheticFlights, CommandLineEvalOverTwoFoldersAndCvErrors) {
  if (!std::filesystem::exists(std::string(VTOL_BIN_DIR) + "/vtol-alfa")) GTEST_SKIP() << "vtol-alfa not built";
  two_folders();
  const std::string one = (root_ / "one").string(), two = (root_ / "two").string();
  std::string out;
  ASSERT_EQ(run_cli("eval --data " + one + "," + two + " --config " + config_ + " --json", out), 0) << out;
  EXPECT_NE(out.find("\"sequences\": 5, \"timeout_s\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"per_folder\": {\"" + one + "\": {"), std::string::npos) << out;
  EXPECT_NE(out.find("\"fn\": 1, \"sequences\": 2}"), std::string::npos) << "folder two: one fault missed\n" << out;
  ASSERT_EQ(run_cli("cv --data " + one + "," + two + " --config " + config_ + " --json", out), 0) << out;
  EXPECT_NE(out.find("\"cross_validated\": {\"accuracy\": 1.000000"), std::string::npos) << out;
  EXPECT_EQ(run_cli("eval --data " + one + "," + two + " --manifest x.csv --config " + config_, out), 2);
  EXPECT_NE(out.find("--manifest needs a single --data folder"), std::string::npos) << out;
  EXPECT_EQ(run_cli("cv --data " + one + " --config " + config_ + " --folds week", out), 2);
  EXPECT_NE(out.find("--folds"), std::string::npos) << out;
  std::ofstream(root_ / "nocv.yaml") << std::string(kConfig).substr(0, std::string(kConfig).find("cv:"));
  EXPECT_EQ(run_cli("cv --data " + one + " --config " + (root_ / "nocv.yaml").string(), out), 2);
  EXPECT_NE(out.find("'cv'"), std::string::npos) << out;
}

}  // namespace
}  // namespace vtol::alfa
