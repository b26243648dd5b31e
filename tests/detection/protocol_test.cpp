// The ALFA protocol on hand-made cases: FP before onset, TP within timeout, FN after it or
// without detection, timeout 0 = none, and the summary ratios.
#include <gtest/gtest.h>

#include "vtol/alfa/protocol.hpp"

namespace vtol::alfa {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

TEST(Protocol, JudgesEachCaseAsTheDatasetTools) {
  const std::optional<std::int64_t> onset = 100 * kS;
  EXPECT_EQ(judge_sequence(onset, {90 * kS, 101 * kS}, 5.0).outcome, Outcome::false_positive);
  const Verdict tp = judge_sequence(onset, {103 * kS, 101 * kS}, 5.0);  // first after onset counts
  EXPECT_EQ(tp.outcome, Outcome::true_positive);
  EXPECT_DOUBLE_EQ(*tp.detection_s, 1.0);
  EXPECT_EQ(judge_sequence(onset, {100 * kS}, 5.0).outcome, Outcome::true_positive);  // at onset
  EXPECT_EQ(judge_sequence(onset, {106 * kS}, 5.0).outcome, Outcome::false_negative);
  EXPECT_EQ(judge_sequence(onset, {106 * kS}, 0.0).outcome, Outcome::true_positive);  // no timeout
  EXPECT_EQ(judge_sequence(onset, {}, 5.0).outcome, Outcome::false_negative);
  EXPECT_EQ(judge_sequence(std::nullopt, {}, 5.0).outcome, Outcome::true_negative);
  EXPECT_EQ(judge_sequence(std::nullopt, {50 * kS}, 5.0).outcome, Outcome::false_positive);
}

TEST(Protocol, SummaryRatiosAndDetectionTimes) {
  std::vector<Verdict> v;
  const auto add = [&](Outcome o, std::optional<double> d = std::nullopt) {
    Verdict x;
    x.outcome = o;
    x.detection_s = d;
    v.push_back(x);
  };
  add(Outcome::true_positive, 1.0);
  add(Outcome::true_positive, 3.0);
  add(Outcome::true_positive, 2.0);
  add(Outcome::false_positive);
  add(Outcome::true_negative);
  add(Outcome::false_negative);
  const Metrics m = summarize(v);
  EXPECT_EQ(m.sequences, 6);
  EXPECT_DOUBLE_EQ(m.accuracy, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.precision, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.recall, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(*m.mean_detection_s, 2.0);
  EXPECT_DOUBLE_EQ(*m.max_detection_s, 3.0);
  // Never detecting: precision has no denominator and is reported as 0, recall 0.
  const Metrics none = summarize({Verdict{Outcome::false_negative, {}, {}}, Verdict{Outcome::true_negative, {}, {}}});
  EXPECT_DOUBLE_EQ(none.accuracy, 0.5);
  EXPECT_DOUBLE_EQ(none.precision, 0.0);
  EXPECT_FALSE(none.mean_detection_s.has_value());
}

}  // namespace
}  // namespace vtol::alfa
