#include "roam_consensus/map_objective.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace roam {
namespace {

/// sigma over [0 (free), h_1..h_K] into sigma[0..K-1] (the occupied classes); returns
/// sigma of the free class.
double softmax(const float* h, int K, double* sigma) {
  double largest = 0.0;
  for (int k = 0; k < K; ++k) largest = std::max(largest, static_cast<double>(h[k]));
  double z = std::exp(-largest);
  for (int k = 0; k < K; ++k) z += sigma[k] = std::exp(h[k] - largest);
  for (int k = 0; k < K; ++k) sigma[k] /= z;
  return std::exp(-largest) / z;
}

/// log sum exp of [0, v_1..v_K].
double logNormaliser(const float* v, int K) {
  double largest = 0.0;
  for (int k = 0; k < K; ++k) largest = std::max(largest, static_cast<double>(v[k]));
  double z = std::exp(-largest);
  for (int k = 0; k < K; ++k) z += std::exp(v[k] - largest);
  return largest + std::log(z);
}

}  // namespace

double mapObjective(const float* h, const float* log_q, int K) {
  // -KL = sum_c sigma_c (log q_c - log sigma_c), log q_c = lq_c - log Z_q, log sigma_c = h_c - log Z_h.
  std::vector<double> sigma(K);
  const double free = softmax(h, K, sigma.data());
  const double zq = logNormaliser(log_q, K), zh = logNormaliser(h, K);
  double f = free * (-zq + zh);
  for (int k = 0; k < K; ++k) f += sigma[k] * ((log_q[k] - zq) - (h[k] - zh));
  return f;
}

void mapObjectiveGradient(const float* h, const float* log_q, int K, double* gradient, double* sigma) {
  softmax(h, K, sigma);
  double sigma_delta = 0.0;  // the free class has Delta = 0
  for (int k = 0; k < K; ++k) sigma_delta += sigma[k] * (static_cast<double>(h[k]) - log_q[k]);
  for (int k = 0; k < K; ++k) gradient[k] = sigma[k] * (sigma_delta - (static_cast<double>(h[k]) - log_q[k]));
}

}  // namespace roam
