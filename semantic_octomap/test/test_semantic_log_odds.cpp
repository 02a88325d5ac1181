// Alg. 1 and Alg. 2 against values derived by hand from the algorithms' text.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <octomap/OcTree.h>

#include "semantic_octomap/map_statistics.h"
#include "semantic_octomap/semantic_log_odds.h"

namespace roam {
namespace {

// The default inverse model (p_hit 0.7, p_miss 0.4, label confidence c = 0.8, prior
// 0.5) as increments for K = 5 classes (semantic_model.h): phi+ = logit 0.7 +
// log((1 - c) K / (K - 1)), psi+ = log(c (K - 1) / (1 - c)).
const double kPhiMinus = std::log(0.4 / 0.6);
const double kLogitHit = std::log(0.7 / 0.3);
const double kPhiPlus = kLogitHit + std::log(0.2 * 5 / 4);
const double kHit = kPhiPlus + std::log(0.8 * 4 / 0.2);  // phi+ + psi+ for K = 5
// octomap::OcTree's default clamps (p = 0.1192, 0.971).
const double kMin = std::log(0.1192 / 0.8808);
const double kMax = std::log(0.971 / 0.029);
constexpr double kTol = 1e-5;

SemanticModel model(int K, int Ks) { return SemanticModel::make(SemanticSensorModel(), K, Ks); }

void expectEntry(const SemanticLogOdds& s, int i, uint16_t id, double log_odds) {
  ASSERT_LT(i, s.size());
  EXPECT_EQ(s[i].class_id, id) << "entry " << i;
  EXPECT_NEAR(s[i].log_odds, log_odds, kTol) << "entry " << i << " (class " << id << ")";
}

double lse(std::initializer_list<double> v) {
  double sum = 0.0;
  for (double x : v) sum += std::exp(x);
  return std::log(sum);
}

TEST(SemanticModel, IncrementsFromTheInverseModel) {
  const SemanticModel one = model(1, 3);  // one class: octomap::OcTree's hit and miss
  EXPECT_NEAR(one.phi_minus, kPhiMinus, 1e-6);
  EXPECT_NEAR(one.phi_plus + one.psi_plus, kLogitHit, 1e-6);
  EXPECT_NEAR(one.clamp_min, kMin, 1e-6);
  EXPECT_NEAR(one.clamp_max, kMax, 1e-6);
  const SemanticModel five = model(5, 3);
  EXPECT_NEAR(five.phi_plus, kPhiPlus, 1e-6);
  EXPECT_NEAR(five.phi_plus + five.psi_plus, kHit, 1e-6);
  EXPECT_NEAR(five.phi_minus, kPhiMinus, 1e-6);
  EXPECT_EQ(SemanticLogOdds().occupancyLogOdds(), 0.0f);
  // A label must say more than a guess among K classes.
  SemanticSensorModel guess;
  guess.label_confidence = 0.2;
  EXPECT_THROW(SemanticModel::make(guess, 5, 3), std::invalid_argument);
  EXPECT_NO_THROW(SemanticModel::make(guess, 6, 3));
}

// A first hit on a new voxel raises its occupancy by logit(p_hit) whatever the
// palette size, as eq. (3.5) with h_0 spread over K classes demands.
TEST(SemanticLogOdds, FirstHitRaisesOccupancyAsOctomapForAnyPaletteSize) {
  for (int K : {1, 2, 3, 7, 20, 150}) {
    SemanticLogOdds s;
    s.integrateHit(1, model(K, 3));
    EXPECT_NEAR(s.occupancyLogOdds(), kLogitHit, 1e-5) << "K = " << K;
  }
}

// K = 5 classes, K_s = 3, prior h_0: occupancy 0.5 spread over the 5 classes.
TEST(SemanticLogOdds, Algorithm1FirstHitFromPrior) {
  SemanticLogOdds s;
  s.integrateHit(2, model(5, 3));
  // Line 6: h_aux = others + log alpha, alpha = 1/5; line 8 adds phi+ + psi+.
  // Line 7: the remaining 4/5 of others gets phi+.
  const double h2 = -std::log(5.0) + kHit, others = kPhiPlus + std::log(4.0 / 5.0);
  ASSERT_EQ(s.size(), 1);
  expectEntry(s, 0, 2, h2);
  EXPECT_NEAR(s.others(), others, kTol);
  EXPECT_NEAR(s.occupancyLogOdds(), lse({h2, others}), kTol);
}

// The values below follow Alg. 1 line by line (worked in double precision outside
// this code base): class 2 saturates at the upper clamp and `others` at the lower,
// classes 4 and 3 enter the top 3, and class 5 first joins `others` (line 11), then
// enters the top 3 and pushes class 2 out.
TEST(SemanticLogOdds, Algorithm1HandDerivedSequence) {
  const SemanticModel m = model(5, 3);
  struct Step {
    uint16_t hit;
    std::vector<ClassLogOdds> entries;
    double others;
  };
  const std::vector<Step> steps = {
      {2, {{2, 0.6241543f}}, -0.7621401},
      {2, {{2, 2.8577465f}}, -1.3011366},
      {2, {{2, kMax}}, -1.8401331},
      {2, {{2, kMax}}, kMin},
      {4, {{2, 2.9720341f}, {4, -1.1527300f}}, kMin},
      {4, {{2, 2.4330376f}, {4, 1.0808623f}}, kMin},
      {4, {{4, 3.3144545f}, {2, 1.8940411f}}, kMin},
      {3, {{4, 2.7754580f}, {2, 1.3550446f}, {3, -0.8650479f}}, kMin},
      {3, {{4, 2.2364615f}, {3, 1.3685443f}, {2, 0.8160481f}}, kMin},
      {5, {{4, 1.6974650f}, {3, 0.8295478f}, {2, 0.2770516f}}, -0.3989582},
      {5, {{4, 1.1584685f}, {5, 1.1414869f}, {3, 0.2905513f}}, -0.0353503},
      {5, {{5, 3.3750791f}, {4, 0.6194720f}, {3, -0.2484452f}}, -0.5743468},
  };

  SemanticLogOdds s;
  for (size_t k = 0; k < steps.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1) + ": hit of class " + std::to_string(steps[k].hit));
    s.integrateHit(steps[k].hit, m);
    ASSERT_EQ(s.size(), static_cast<int>(steps[k].entries.size()));
    for (size_t i = 0; i < steps[k].entries.size(); ++i)
      expectEntry(s, static_cast<int>(i), steps[k].entries[i].class_id, steps[k].entries[i].log_odds);
    EXPECT_NEAR(s.others(), steps[k].others, kTol);
  }
  EXPECT_EQ(s.find(2), nullptr);

  // Twenty misses: every element drops by 20 phi- and clamps at the lower limit;
  // equal values then sort by id.
  for (int i = 0; i < 20; ++i) s.integrateMiss(m);
  expectEntry(s, 0, 3, kMin);
  expectEntry(s, 1, 4, kMin);
  expectEntry(s, 2, 5, kMin);
  EXPECT_NEAR(s.others(), kMin, kTol);
  EXPECT_NEAR(s.occupancyLogOdds(), kMin + std::log(4.0), kTol);

  // Hits of class 4 saturate it at the upper limit while the others stay clamped low.
  for (int i = 0; i < 20; ++i) s.integrateHit(4, m);
  expectEntry(s, 0, 4, kMax);
  expectEntry(s, 1, 3, kMin);
  EXPECT_NEAR(s.others(), kMin, kTol);
}

TEST(SemanticLogOdds, MissOnPriorIsOctomapMiss) {
  const SemanticModel m = model(6, 3);
  SemanticLogOdds s;
  s.integrateMiss(m);
  EXPECT_EQ(s.size(), 0);
  EXPECT_NEAR(s.occupancyLogOdds(), kPhiMinus, 1e-6);
}

TEST(SemanticLogOdds, EveryClassStoredLeavesOthersEmpty) {
  const SemanticModel m = model(2, 3);
  SemanticLogOdds s;
  s.integrateHit(1, m);
  EXPECT_NEAR(s.others(), m.phi_plus + std::log(0.5), kTol);
  s.integrateHit(2, m);
  EXPECT_EQ(s.others(), SemanticLogOdds::kEmpty);
  // The empty rest is never clamped into existence.
  for (int i = 0; i < 30; ++i) s.integrateMiss(m);
  EXPECT_EQ(s.others(), SemanticLogOdds::kEmpty);
  EXPECT_NEAR(s.occupancyLogOdds(), kMin + std::log(2.0), kTol);
}

// With one class the semantic update is octomap::OcTree's, value for value.
TEST(SemanticLogOdds, OneClassMatchesOctomapNode) {
  const SemanticModel m = model(1, 3);
  octomap::OcTree reference(0.1);
  const octomap::OcTreeKey key = reference.coordToKey(0.05, 0.05, 0.05);
  std::mt19937 rng(7);
  SemanticLogOdds s;
  for (int i = 0; i < 500; ++i) {
    const bool hit = rng() % 3 == 0;
    reference.updateNode(key, hit);
    if (hit)
      s.integrateHit(1, m);
    else
      s.integrateMiss(m);
    ASSERT_NEAR(s.occupancyLogOdds(), reference.search(key)->getLogOdds(), 1e-5) << "after update " << i;
  }
}

// Sec. 3.5.3: K_s = 2, K = 6 and a classifier wrong 35% of the time (uniformly over
// the 5 wrong classes): the true class becomes the most likely. (A clamped filter
// forgets: a burst of wrong labels can still win for a while, so not every voxel.)
TEST(SemanticLogOdds, TrueClassRecoveredWithTwoStoredClasses) {
  const SemanticModel m = model(6, 2);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int recovered = 0;
  const int voxels = 300;
  for (int v = 0; v < voxels; ++v) {
    const uint16_t truth = static_cast<uint16_t>(1 + v % 6);
    SemanticLogOdds s;
    for (int hit = 0; hit < 60; ++hit) {
      uint16_t label = truth;
      if (u(rng) < 0.35) {
        label = static_cast<uint16_t>(1 + rng() % 5);
        if (label >= truth) ++label;
      }
      s.integrateHit(label, m);
    }
    recovered += s.mostLikelyClass() == truth;
  }
  EXPECT_GE(recovered, voxels * 95 / 100) << recovered << " of " << voxels;
}

// Alg. 2 with K = |K_f| + 1, where our slicing by the true class count equals the
// dissertation's 1 + |K_f| - |s.d|.
TEST(SemanticLogOdds, Algorithm2HandDerivedFusion) {
  // Child A stores {1: 2.0, 2: 0.5}; classes 3 and 4 at -1 each.
  // Child B stores {3: 1.0}; classes 1, 2 and 4 at -0.5 each.
  const ClassLogOdds a_entries[] = {{1, 2.0f}, {2, 0.5f}};
  const ClassLogOdds b_entries[] = {{3, 1.0f}};
  SemanticLogOdds a, b;
  a.assign(a_entries, 2, static_cast<float>(std::log(2.0) - 1.0));
  b.assign(b_entries, 1, static_cast<float>(std::log(3.0) - 0.5));
  const SemanticLogOdds* children[] = {&a, &b};

  // o_A = -1, o_B = -0.5; fused 1: (2 - 0.5)/2, 2: (0.5 - 0.5)/2, 3: (-1 + 1)/2, others (-1 - 0.5)/2.
  const SemanticLogOdds fused3 = SemanticLogOdds::fuse(children, 2, model(4, 3));
  ASSERT_EQ(fused3.size(), 3);
  expectEntry(fused3, 0, 1, 0.75);
  expectEntry(fused3, 1, 2, 0.0);
  expectEntry(fused3, 2, 3, 0.0);
  EXPECT_NEAR(fused3.others(), -0.75, kTol);

  // K_s = 2: class 3 (tied with 2, larger id) joins others: log(e^-0.75 + e^0).
  const SemanticLogOdds fused2 = SemanticLogOdds::fuse(children, 2, model(4, 2));
  ASSERT_EQ(fused2.size(), 2);
  expectEntry(fused2, 0, 1, 0.75);
  expectEntry(fused2, 1, 2, 0.0);
  EXPECT_NEAR(fused2.others(), lse({-0.75, 0.0}), kTol);
}

TEST(SemanticLogOdds, FusionOfIdenticalChildrenIsTheChild) {
  const SemanticModel m = model(7, 3);
  SemanticLogOdds s;
  s.integrateHit(4, m);
  s.integrateHit(2, m);
  s.integrateHit(4, m);
  s.integrateMiss(m);
  for (int n = 1; n <= 8; ++n) {
    std::vector<const SemanticLogOdds*> children(n, &s);
    EXPECT_EQ(SemanticLogOdds::fuse(children.data(), n, m), s) << n << " children";
  }
}

TEST(SemanticLogOdds, OneClassFusionInventsNoOthers) {
  // K = 1: A stores the class at 3.0, B is free space with no class stored (-1.5).
  const SemanticModel m = model(1, 3);
  const ClassLogOdds a_entries[] = {{1, 3.0f}};
  SemanticLogOdds a, b(-1.5f);
  a.assign(a_entries, 1, SemanticLogOdds::kEmpty);
  const SemanticLogOdds* children[] = {&a, &b};
  const SemanticLogOdds fused = SemanticLogOdds::fuse(children, 2, m);
  ASSERT_EQ(fused.size(), 1);
  expectEntry(fused, 0, 1, 0.75);
  EXPECT_EQ(fused.others(), SemanticLogOdds::kEmpty);
}

TEST(SemanticLogOdds, MaxDifferenceReadsOthersAsEvenShares) {
  // K = 5. a stores class 1 (2.0) and 3 (0.5), others 1.0 over 3 classes; b stores
  // class 3 (0.7) and 4 (1.5), others -0.2 over classes 1, 2, 5.
  const ClassLogOdds a_entries[] = {{1, 2.0f}, {3, 0.5f}};
  const ClassLogOdds b_entries[] = {{3, 0.7f}, {4, 1.5f}};
  SemanticLogOdds a, b;
  a.assign(a_entries, 2, 1.0f);
  b.assign(b_entries, 2, -0.2f);
  const double share_a = 1.0 - std::log(3.0), share_b = -0.2 - std::log(3.0);
  const double expected = std::max({std::fabs(2.0 - share_b), std::fabs(0.5 - 0.7), std::fabs(share_a - 1.5),
                                    std::fabs(share_a - share_b)});
  EXPECT_NEAR(maxLogOddsDifference(a, b, 5), expected, kTol);
  EXPECT_NEAR(maxLogOddsDifference(b, a, 5), expected, kTol);
  EXPECT_EQ(maxLogOddsDifference(a, a, 5), 0.0f);
  // Every class stored on one side: no shares of the other are compared beyond its list.
  const ClassLogOdds full_entries[] = {{1, 1.0f}, {2, -1.0f}};
  SemanticLogOdds full, prior(0.0f);
  full.assign(full_entries, 2, SemanticLogOdds::kEmpty);
  EXPECT_NEAR(maxLogOddsDifference(full, prior, 2), std::max(std::fabs(1.0 + std::log(2.0)), std::fabs(-1.0 + std::log(2.0))),
              kTol);
}

TEST(MapStatistics, PmfAndEntropyOfThePrior) {
  const int K = 4;
  const SemanticLogOdds prior;  // occupancy 0.5, spread over 4 classes
  const ClassPmf pmf = classPmf(prior, K);
  EXPECT_NEAR(pmf.free, 0.5, 1e-12);
  EXPECT_NEAR(pmf.others, 0.5, 1e-12);
  EXPECT_EQ(pmf.others_count, K);
  EXPECT_NEAR(cellEntropy(prior, K), -0.5 * std::log(0.5) - 4 * 0.125 * std::log(0.125), 1e-9);
}

TEST(MapStatistics, PmfIsSoftmax) {
  const ClassLogOdds entries[] = {{3, 1.0f}, {1, -0.5f}};
  SemanticLogOdds s;
  s.assign(entries, 2, 0.2f);
  const double z = 1.0 + std::exp(1.0) + std::exp(-0.5) + std::exp(0.2);
  const ClassPmf pmf = classPmf(s, 5);
  EXPECT_NEAR(pmf.free, 1.0 / z, 1e-7);
  ASSERT_EQ(pmf.stored.size(), 2u);
  EXPECT_EQ(pmf.stored[0].first, 3);
  EXPECT_NEAR(pmf.stored[0].second, std::exp(1.0) / z, 1e-7);
  EXPECT_NEAR(pmf.stored[1].second, std::exp(-0.5) / z, 1e-7);
  EXPECT_NEAR(pmf.others, std::exp(0.2) / z, 1e-7);
  const double po = std::exp(0.2) / z;
  const double h = -(1 / z) * std::log(1 / z) - (std::exp(1.0) / z) * std::log(std::exp(1.0) / z) -
                   (std::exp(-0.5) / z) * std::log(std::exp(-0.5) / z) - po * std::log(po / 3);
  EXPECT_NEAR(cellEntropy(s, 5), h, 1e-6);
}

TEST(SemanticSensorModel, RejectsBadParameters) {
  SemanticSensorModel s;
  EXPECT_NO_THROW(s.validate());
  s.clamp_min = 5.0f;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = SemanticSensorModel();
  s.prior_occupancy = 1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = SemanticSensorModel();
  s.prob_hit = 0.4;  // a hit must say "occupied"
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = SemanticSensorModel();
  s.prob_miss = std::nan("");
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW(SemanticModel::make(SemanticSensorModel(), 3, 9), std::invalid_argument);
  EXPECT_THROW(SemanticModel::make(SemanticSensorModel(), 3, 0), std::invalid_argument);
  EXPECT_THROW(SemanticModel::make(SemanticSensorModel(), 0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace roam
