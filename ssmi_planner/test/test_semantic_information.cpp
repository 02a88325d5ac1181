// SSMI over SRLE rays: f against the KL divergence, Prop. 3 (Appendix C) against
// Prop. 2 element by element, numerical safety, and the ray casting itself.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "semantic_octomap/morton.h"
#include "ssmi_planner/semantic_information.h"

namespace roam {
namespace {

std::vector<uint16_t> ids(int K) {
  std::vector<uint16_t> v;
  for (int k = 1; k <= K; ++k) v.push_back(static_cast<uint16_t>(k));
  return v;
}

/// A random compressed cell: up to K_s stored classes, the rest in `others`.
SemanticLogOdds randomCell(std::mt19937& rng, int K, int Ks, double spread = 3.0) {
  std::uniform_real_distribution<double> u(-spread, spread);
  const int n = std::min<int>(K, static_cast<int>(rng() % (Ks + 1)));
  std::vector<uint16_t> pool = ids(K);
  std::shuffle(pool.begin(), pool.end(), rng);
  ClassLogOdds entries[8];
  for (int i = 0; i < n; ++i) entries[i] = {pool[i], static_cast<float>(u(rng))};
  SemanticLogOdds s;
  s.assign(entries, n, n == K ? SemanticLogOdds::kEmpty : static_cast<float>(u(rng)));
  return s;
}

double fullKl(const SemanticLogOdds& h, int K, const LogOddsIncrement& phi) {
  std::vector<double> prior(K + 1, 0.0), post(K + 1, 0.0);
  for (int k = 1; k <= K; ++k) {
    const ClassLogOdds* e = h.find(static_cast<uint16_t>(k));
    prior[k] = e ? e->log_odds : h.others() - std::log(static_cast<double>(K - h.size()));
    post[k] = prior[k] + phi.all + (k == phi.class_id ? phi.extra : 0.0);
  }
  double zp = 0, zq = 0;
  for (int k = 0; k <= K; ++k) {
    zp += std::exp(post[k]);
    zq += std::exp(prior[k]);
  }
  double d = 0;
  for (int k = 0; k <= K; ++k) d += std::exp(post[k]) / zp * ((post[k] - std::log(zp)) - (prior[k] - std::log(zq)));
  return d;
}

TEST(SemanticInformation, LogRatioIsTheKlDivergence) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    const int K = 1 + static_cast<int>(rng() % 7);
    const SemanticModel model = SemanticModel::make(SemanticSensorModel(), K, 3);
    const SemanticLogOdds h = randomCell(rng, K, 3);
    const uint16_t y = static_cast<uint16_t>(1 + rng() % K);
    for (const LogOddsIncrement& phi : {LogOddsIncrement::miss(model), LogOddsIncrement::hit(model, y)}) {
      const double f = logRatio(phi, h, K);
      ASSERT_NEAR(f, fullKl(h, K, phi), 1e-9) << "K = " << K << ", class " << phi.class_id;
      ASSERT_GE(f, -1e-12);
    }
  }
}

/// A hand-made SRLE ray with the storage its runs point to.
struct OwnedRay {
  OwnedRay() = default;
  OwnedRay(const OwnedRay&) = delete;
  OwnedRay(OwnedRay&&) = default;  // deque elements keep their addresses
  void add(int width, const SemanticLogOdds& h) {
    storage.push_back(h);
    ray.runs.push_back({width, &storage.back()});
    ray.elements += width;
  }
  std::deque<SemanticLogOdds> storage;
  SrleRay ray;
};

OwnedRay randomRay(std::mt19937& rng, int K, int max_width) {
  OwnedRay owned;
  const int runs = 1 + static_cast<int>(rng() % 6);
  for (int q = 0; q < runs; ++q) {
    const int width = 1 + static_cast<int>(rng() % max_width);
    // Mostly free-ish runs, so later runs still matter.
    SemanticLogOdds h = randomCell(rng, K, 3, 2.0);
    if (rng() % 2) h = SemanticLogOdds(static_cast<float>(-1.5 - (rng() % 30) / 10.0));
    owned.add(width, h);
  }
  return owned;
}

TEST(SemanticInformation, ClosedFormEqualsElementByElement) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const int K = 1 + static_cast<int>(rng() % 6);
    const SemanticModel model = SemanticModel::make(SemanticSensorModel(), K, 3);
    const OwnedRay owned = randomRay(rng, K, trial % 4 == 0 ? 400 : 12);  // wide runs take the series / closed forms
    const SrleRay& ray = owned.ray;
    const double reference = rayInformationPerElement(ray, model, ids(K));
    ASSERT_NEAR(rayInformation(ray, model), reference, 1e-8 + 1e-8 * reference) << "trial " << trial;
    ASSERT_GT(reference, 0.0);
  }
}

TEST(SemanticInformation, SafeForNearlyCertainFreeSpaceAndLongRuns) {
  const SemanticModel model = SemanticModel::make(SemanticSensorModel(), 4, 3);
  for (float free_log_odds : {-8.0f, -14.0f, -20.0f}) {
    OwnedRay owned;
    owned.add(100000, SemanticLogOdds(free_log_odds));  // p(free) -> 1
    owned.add(3, SemanticLogOdds(0.0f));
    const SrleRay& ray = owned.ray;
    const double closed = rayInformation(ray, model);
    ASSERT_TRUE(std::isfinite(closed));
    EXPECT_NEAR(closed, rayInformationPerElement(ray, model, ids(4)), 1e-6 * closed) << free_log_odds;
  }
}

TEST(SemanticInformation, UncertainClassesAreWorthMore) {
  // Fig. 4.1: equal occupancy 0.9, one cell sure of its class, one torn between two.
  const SemanticModel model = SemanticModel::make(SemanticSensorModel(), 2, 3);
  const double occupied = std::log(9.0);  // p(occupied) = 0.9
  const ClassLogOdds sure[] = {{1, static_cast<float>(occupied + std::log(0.8 / 0.9))},
                               {2, static_cast<float>(occupied + std::log(0.1 / 0.9))}};
  const ClassLogOdds torn[] = {{1, static_cast<float>(occupied + std::log(0.5))}, {2, static_cast<float>(occupied + std::log(0.5))}};
  SemanticLogOdds a, b;
  a.assign(sure, 2, SemanticLogOdds::kEmpty);
  b.assign(torn, 2, SemanticLogOdds::kEmpty);
  OwnedRay ray_a, ray_b;
  ray_a.add(1, a);
  ray_b.add(1, b);
  EXPECT_GT(rayInformation(ray_b.ray, model), rayInformation(ray_a.ray, model));
}

// The binary baseline cannot tell a certain class from an uncertain one (Fig. 4.1c),
// and equals SSMI itself when the map has one class.
TEST(SemanticInformation, BinaryBaselineSeesOnlyOccupancy) {
  const SemanticSensorModel sensor;
  const double occupied = std::log(9.0);
  const ClassLogOdds sure[] = {{1, static_cast<float>(occupied + std::log(0.8 / 0.9))},
                               {2, static_cast<float>(occupied + std::log(0.1 / 0.9))}};
  const ClassLogOdds torn[] = {{1, static_cast<float>(occupied + std::log(0.5))}, {2, static_cast<float>(occupied + std::log(0.5))}};
  SemanticLogOdds a, b;
  a.assign(sure, 2, SemanticLogOdds::kEmpty);
  b.assign(torn, 2, SemanticLogOdds::kEmpty);
  OwnedRay ray_a, ray_b;
  ray_a.add(3, SemanticLogOdds(-1.0f));
  ray_a.add(1, a);
  ray_b.add(3, SemanticLogOdds(-1.0f));
  ray_b.add(1, b);
  EXPECT_NEAR(binaryRayInformation(ray_a.ray, sensor), binaryRayInformation(ray_b.ray, sensor), 1e-6);
  EXPECT_GT(binaryRayInformation(ray_a.ray, sensor), 0.0);

  std::mt19937 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const OwnedRay owned = randomRay(rng, 1, 30);
    ASSERT_NEAR(binaryRayInformation(owned.ray, sensor), rayInformation(owned.ray, SemanticModel::make(sensor, 1, 1)), 1e-9);
  }
}

TEST(SrleRay, RunsFollowTheTreeAndCountOctomapElements) {
  SemanticOcTreeOptions options;
  options.resolution = 0.1;
  options.palette = ClassPalette({{1, "a", {}}, {2, "b", {}}, {3, "c", {}}});
  SemanticOcTree tree(options);
  // Free space along +x up to 3.2 m (pruned into large leaves), a wall of class 2 at 3.2 m.
  std::vector<VoxelObservation> obs;
  for (int i = 0; i < 32; ++i)
    for (int j = -8; j < 8; ++j)
      for (int k = -8; k < 8; ++k)
        obs.push_back({mortonCode(tree.coordToKey(0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.05 + 0.1 * k)),
                       i == 31 ? uint16_t(2) : kFreeClassId, false, {}});
  tree.integrateObservations(obs);

  const octomap::point3d origin(0.05f, 0.05f, 0.05f), direction(1.0f, 0.02f, 0.0f);
  const double range = 6.0;
  const SrleRay ray = castSrleRay(tree, origin, direction, range);
  octomap::KeyRay keys;
  ASSERT_TRUE(tree.computeRayKeys(origin, origin + direction.normalized() * static_cast<float>(range), keys));
  EXPECT_EQ(ray.elements, static_cast<int>(keys.size()) + 1);
  int sum = 0;
  for (const SrleRun& r : ray.runs) sum += r.width;
  EXPECT_EQ(sum, ray.elements);
  EXPECT_LT(ray.numRuns(), ray.elements / 4);  // merged: far fewer runs than elements
  // Element by element the runs carry exactly what the tree holds (the prior where unknown).
  std::vector<const SemanticLogOdds*> expected;
  for (const octomap::OcTreeKey& k : keys) {
    const SemanticOcTreeNode* n = tree.search(k);
    expected.push_back(n ? &n->semantics() : &tree.prior());
  }
  size_t e = 0;
  for (const SrleRun& r : ray.runs)
    for (int j = 0; j < r.width && e < expected.size(); ++j, ++e) ASSERT_EQ(*r.log_odds, *expected[e]) << "element " << e;
  // Consecutive runs differ (else they would have been merged).
  for (size_t q = 1; q < ray.runs.size(); ++q) EXPECT_NE(*ray.runs[q].log_odds, *ray.runs[q - 1].log_odds);
  const double information = rayInformation(ray, tree.model());
  EXPECT_GT(information, 0.0);
  EXPECT_TRUE(std::isfinite(information));
  // A ray stopped where it is surely blocked loses (almost) no information.
  SrleRayCaster stopping(tree);
  stopping.setLogFreeLimit(-12.0);
  const SrleRay stopped = stopping.cast(origin, direction, range);
  EXPECT_LT(stopped.elements, ray.elements);
  EXPECT_NEAR(rayInformation(stopped, tree.model()), information, 1e-4 * information);
  // Bad input: an empty ray.
  EXPECT_EQ(castSrleRay(tree, origin, octomap::point3d(0, 0, 0), range).elements, 0);
  EXPECT_EQ(castSrleRay(tree, octomap::point3d(1e7f, 0, 0), direction, range).elements, 0);
}

}  // namespace
}  // namespace roam
