// The detector on the real ALFA flights (../shared/alfa from the source root): alfa.yaml
// must keep the accuracy and detection time it achieved, and stay ahead of the faithful
// baseline; the command line rejects bad flags and configs with exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "vtol/alfa/cross_validation.hpp"
#include "vtol/alfa/evaluation.hpp"

namespace vtol::alfa {
namespace {

const std::string kSource = VTOL_SOURCE_DIR;
const std::string kData = kSource + "/../shared/alfa";
const std::string kMore = kSource + "/../shared/alfa_more";

bool have_data() { return std::filesystem::exists(kData + "/manifest.csv"); }
bool have_more() { return have_data() && std::filesystem::exists(kMore + "/manifest.csv"); }

EvaluationReport run(const std::string& config, double timeout_s) {
  return evaluate(kData, read_manifest(kData + "/manifest.csv"), load_eval_config(kSource + "/" + config), timeout_s, "");
}

TEST(AlfaEvaluation, OurDetectorKeepsItsAccuracyOnTheRealFlights) {
  if (!have_data()) GTEST_SKIP() << "ALFA data not found at " << kData << " (the dataset is not in the repository)";
  const EvaluationReport r = run("config/detection/alfa.yaml", 5.0);
  ASSERT_EQ(r.total.sequences, 22);
  // Achieved: 18 of 22 (81.8 %), no false positive, mean 1.30 s; a regression in any channel
  // fails here.
  EXPECT_GE(r.total.tp + r.total.tn, 18);
  ASSERT_TRUE(r.total.mean_detection_s.has_value());
  EXPECT_LE(*r.total.mean_detection_s, 1.5);
  EXPECT_EQ(r.total.fp, 0) << "an alarm before the onset (or on a no-failure flight)";
  EXPECT_EQ(r.by_failure.at("rudder").tp, 3);
  EXPECT_EQ(r.by_failure.at("engines").tp, 7) << "thrust channel (hinged pitch command, contradiction hold)";
  EXPECT_GE(r.by_failure.at("aileron").tp, 1) << "roll effectiveness channel";
}

TEST(AlfaEvaluation, BothFoldersPooledAndPerFolder) {
  if (!have_more()) GTEST_SKIP() << "ALFA data not found at " << kData << " and " << kMore;
  const EvalConfig config = load_eval_config(kSource + "/config/detection/alfa.yaml");
  const EvaluationReport pooled = evaluate({{kData, read_manifest(kData + "/manifest.csv")}, {kMore, read_manifest(kMore + "/manifest.csv")}},
                                           config, 5.0, "");
  const EvaluationReport alone = run("config/detection/alfa.yaml", 5.0);
  ASSERT_EQ(pooled.per_folder.size(), 2u);
  EXPECT_EQ(pooled.total.sequences, 30);
  EXPECT_EQ(pooled.per_folder[0].metrics.sequences, 22);
  EXPECT_EQ(pooled.per_folder[1].metrics.sequences, 8);
  // A folder's figures do not depend on the folders evaluated with it.
  EXPECT_EQ(pooled.per_folder[0].metrics.tp, alone.total.tp);
  EXPECT_EQ(pooled.per_folder[0].metrics.fp, alone.total.fp);
  EXPECT_DOUBLE_EQ(*pooled.per_folder[0].metrics.mean_detection_s, *alone.total.mean_detection_s);
  EXPECT_EQ(pooled.total.tp, pooled.per_folder[0].metrics.tp + pooled.per_folder[1].metrics.tp);
  // Achieved: 24 of 30, no false positive; 4 of the 5 engine failures with an emergency
  // trajectory (the regime-gated channel found 1 of them and raised a false alarm on another).
  EXPECT_GE(pooled.total.tp + pooled.total.tn, 24);
  EXPECT_EQ(pooled.total.fp, 0);
  EXPECT_GE(pooled.per_folder[1].metrics.tp, 4);
}

TEST(AlfaEvaluation, CrossValidatedOnBothFolders) {
  if (!have_more()) GTEST_SKIP() << "ALFA data not found at " << kData << " and " << kMore;
  const CvReport cv = cross_validate({{kData, read_manifest(kData + "/manifest.csv")}, {kMore, read_manifest(kMore + "/manifest.csv")}},
                                     kSource + "/config/detection/alfa.yaml", FoldKind::flight, 5.0);
  EXPECT_EQ(cv.fold_count, 30u);
  // The shipped values are the choice on all 30 flights: the same verdict on every flight.
  ASSERT_EQ(cv.in_sample.sequences.size(), cv.in_sample_best.sequences.size());
  for (std::size_t i = 0; i < cv.in_sample.sequences.size(); ++i) {
    EXPECT_EQ(cv.in_sample.sequences[i].verdict.outcome, cv.in_sample_best.sequences[i].verdict.outcome)
        << cv.in_sample.sequences[i].entry.sequence << ": alfa.yaml no longer holds the values cv chooses on all flights";
  }
  // Achieved: 22 of 30 (73.3 %), precision 100 %, mean 1.06 s.
  EXPECT_GE(cv.cross_validated.total.tp + cv.cross_validated.total.tn, 22);
  EXPECT_EQ(cv.cross_validated.total.fp, 0);
  ASSERT_TRUE(cv.cross_validated.total.mean_detection_s.has_value());
  EXPECT_LE(*cv.cross_validated.total.mean_detection_s, 1.5);
}

TEST(AlfaEvaluation, FaithfulBaselineRunsAndIsBeaten) {
  if (!have_data()) GTEST_SKIP() << "ALFA data not found at " << kData << " (the dataset is not in the repository)";
  const EvaluationReport faithful = run("config/detection/alfa_faithful.yaml", 5.0);
  const EvaluationReport ours = run("config/detection/alfa.yaml", 5.0);
  EXPECT_EQ(faithful.total.sequences, 22);
  EXPECT_GT(ours.total.accuracy, faithful.total.accuracy);
}

int run_cli(const std::string& args, std::string& stderr_text) {
  const std::string err = (std::filesystem::temp_directory_path() / "vtol_alfa_cli_err.txt").string();
  const std::string cmd = std::string(VTOL_BIN_DIR) + "/vtol-alfa " + args + " >/dev/null 2>" + err;
  const int status = std::system(cmd.c_str());
  std::FILE* f = std::fopen(err.c_str(), "r");
  stderr_text.clear();
  if (f != nullptr) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, f) != nullptr) stderr_text += buf;
    std::fclose(f);
  }
  return WEXITSTATUS(status);
}

TEST(AlfaCommandLine, BadFlagsAndConfigsExitTwoWithOneClearLine) {
  if (!std::filesystem::exists(std::string(VTOL_BIN_DIR) + "/vtol-alfa")) GTEST_SKIP() << "vtol-alfa not built";
  std::string err;
  EXPECT_EQ(run_cli("eval --config config/detection/alfa.yaml --timeout soon", err), 2);
  EXPECT_NE(err.find("--timeout"), std::string::npos) << err;
  EXPECT_EQ(run_cli("eval --bogus", err), 2);
  EXPECT_NE(err.find("unknown flag '--bogus'"), std::string::npos) << err;
  EXPECT_EQ(run_cli("eval --config config/detection/missing.yaml", err), 2);
  EXPECT_NE(err.find("missing.yaml"), std::string::npos) << err;
  const std::string bad = (std::filesystem::temp_directory_path() / "vtol_alfa_bad.yaml").string();
  std::FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs("frames: {clock_topic: a, max_age_s: 1, signals: {x: {topic: a, measured: b}}}\n"
             "detector: {frame_rate_hz: 20, pairs: [{name: p, output: y.measured, inputs: [], na: 1, forgetting: 0.99, threshold: 3}]}\n",
             f);
  std::fclose(f);
  EXPECT_EQ(run_cli("eval --data /nonexistent --config " + bad, err), 2);
  EXPECT_NE(err.find("signal 'y' is not in frames.signals"), std::string::npos) << err;
}

}  // namespace
}  // namespace vtol::alfa
