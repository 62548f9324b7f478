#include "radbias/status_rules.h"

#include <gtest/gtest.h>

#include <limits>

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RadarStatusFacts solved() {
  RadarStatusFacts facts;
  facts.heard_age_s = 1.0;
  facts.enough_observations = true;
  facts.has_solution = true;
  return facts;
}

TEST(StatusRules, EachRuleInItsOrder) {
  StatusRules rules;
  rules.stale_after_s = 30.0;
  rules.min_deg = 0.1;
  const auto fisher = CovarianceKind::kInverseFisher;
  EXPECT_EQ(bias_status(solved(), fisher, 0.5, rules), BiasStatus::kValid);
  RadarStatusFacts facts = solved();
  facts.heard_age_s = 30.5;
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kStale);
  facts.heard_age_s = 30.0;  // not more than stale_after_s
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kValid);
  facts.heard_age_s = kNaN;  // no clock yet: never stale by age
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kValid);
  facts.marked_silent = true;
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kStale);
  facts = solved();
  facts.enough_observations = false;
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kConverging);
  facts = solved();
  facts.has_solution = false;
  EXPECT_EQ(bias_status(facts, fisher, 0.5, rules), BiasStatus::kUnobservable);
  EXPECT_EQ(bias_status(solved(), fisher, 0.05, rules), BiasStatus::kUnobservable);
}

TEST(StatusRules, OnlyAnHonestCovarianceIsValidWhenOneIsRequired) {
  StatusRules rules;
  rules.min_deg = 0.1;
  EXPECT_EQ(bias_status(solved(), CovarianceKind::kInverseNormal, 0.5, rules),
            BiasStatus::kConverging);
  // Converging, not unobservable, whatever Deg says: no flapping.
  EXPECT_EQ(bias_status(solved(), CovarianceKind::kInverseNormal, 0.0, rules),
            BiasStatus::kConverging);
  EXPECT_EQ(bias_status(solved(), CovarianceKind::kClusterJackknife, 0.5, rules),
            BiasStatus::kValid);
  rules.require_cluster_covariance = false;
  EXPECT_EQ(bias_status(solved(), CovarianceKind::kInverseNormal, 0.5, rules), BiasStatus::kValid);
}

}  // namespace
}  // namespace radbias
