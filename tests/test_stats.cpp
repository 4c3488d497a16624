// The statistics of the tables: intervals over seeds, the cluster ratio, exact McNemar and
// the seeds a difference needs, against values worked by hand (t and binomial tables).
#include <gtest/gtest.h>

#include "stats.hpp"

using namespace hebbsim;

TEST(Stats, OverSeedsIsTheStudentTInterval) {
  // mean 0.85, sd sqrt(0.025 / 4), t(4, 0.975) = 2.776445
  const OverSeeds o = over_seeds({0.8, 0.9, 0.85, 0.95, 0.75});
  EXPECT_NEAR(o.mean, 0.85, 1e-12);
  EXPECT_NEAR(o.sd, 0.0790569, 1e-6);
  EXPECT_NEAR(o.lo, 0.751837, 1e-5);
  EXPECT_NEAR(o.hi, 0.948163, 1e-5);
  EXPECT_EQ(o.seeds, 5);
  const OverSeeds one = over_seeds({0.9});  // one seed: no interval
  EXPECT_EQ(one.mean, 0.9);
  EXPECT_TRUE(std::isnan(one.lo) && std::isnan(one.hi) && std::isnan(one.sd));
  EXPECT_EQ(over_seeds({}).seeds, 0);
}

TEST(Stats, RatioOverSeedsLinearisesTheClusterRatio) {
  // R = 0.7 / 0.55; z = (y - R x) / mean(x) = +-0.115702; sd 0.163628; t(1) = 12.7062
  const OverSeeds r = ratio_over_seeds({0.5, 0.6}, {0.7, 0.7});
  EXPECT_NEAR(r.mean, 0.7 / 0.55, 1e-12);
  EXPECT_NEAR(r.sd, 0.163628, 1e-5);
  EXPECT_NEAR(r.hi - r.mean, 12.7062 * 0.163628 / std::sqrt(2.0), 1e-3);
  EXPECT_EQ(ratio_over_seeds({0, 0}, {0.5, 0.5}).seeds, 0);  // no ratio to a zero rate
  EXPECT_EQ(ratio_over_seeds({0.5}, {0.5, 0.6}).seeds, 0);   // unpaired lengths
}

TEST(Stats, McNemarExactIsTwiceTheSmallerBinomialTail) {
  EXPECT_NEAR(mcnemar_exact(2, 8), 112.0 / 1024, 1e-12);  // 2 (1 + 10 + 45) / 2^10
  EXPECT_NEAR(mcnemar_exact(8, 2), 112.0 / 1024, 1e-12);
  EXPECT_NEAR(mcnemar_exact(0, 5), 2.0 / 32, 1e-12);
  EXPECT_EQ(mcnemar_exact(3, 3), 1.0);  // capped
  EXPECT_EQ(mcnemar_exact(0, 0), 1.0);  // no discordant pair: no evidence
}

TEST(Stats, SeedsToDetectATenPointDifference) {
  // (t(s-1, .975) + t(s-1, .8)) sd / sqrt(s) <= delta: at sd = delta, s = 10 (3.145 <= 3.162)
  // and not 9 (3.195 > 3).
  EXPECT_EQ(seeds_to_detect(0.10, 0.10), 10);
  EXPECT_GT(seeds_to_detect(0.10, 0.20), seeds_to_detect(0.10, 0.10));
  EXPECT_EQ(seeds_to_detect(0.10, 0.0), 2);
  EXPECT_EQ(seeds_to_detect(0.10, NAN), -1);
}
