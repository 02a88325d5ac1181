#ifndef ROAM_CONSENSUS_MAP_OBJECTIVE_H
#define ROAM_CONSENSUS_MAP_OBJECTIVE_H

namespace roam {

// The local objective of distributed mapping for one cell (Problem 5, eq. 6.15):
// f(h) = sum_c sigma_c(h) log(q_c / sigma_c(h)) = -KL(sigma(h) || q), with h and log q
// given as the K class log-odds against the free class (6.14; the free pivot 0 is
// implied, q = sigma(log q)).

/// f(h).
double mapObjective(const float* h, const float* log_q, int num_classes);

/// grad f with respect to h_1..h_K (Alg. 6 lines 6-9, the free element held at 0 by
/// line 12): g_k = sigma_k (sigma^T Delta - Delta_k), Delta = h - log q. `sigma` is
/// scratch of K values.
void mapObjectiveGradient(const float* h, const float* log_q, int num_classes, double* gradient, double* sigma);

}  // namespace roam

#endif
