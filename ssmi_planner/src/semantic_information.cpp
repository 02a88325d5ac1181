#include "ssmi_planner/semantic_information.h"

#include <algorithm>
#include <cmath>

namespace roam {
namespace {

/// A cell's compressed log-odds as unnormalised weights relative to the largest
/// element (free included), so that exp never overflows.
struct CellWeights {
  double shift;         ///< max over 0 (free), stored and `others`
  double free;          ///< exp(0 - shift)
  double occupied;      ///< sum over occupied classes
  double others_share;  ///< one class of `others`; 0 when `others` is empty
  double total;         ///< free + occupied

  CellWeights(const SemanticLogOdds& h, int num_classes) {
    const int rest = num_classes - h.size();
    shift = 0.0;
    for (const ClassLogOdds& e : h) shift = std::max(shift, static_cast<double>(e.log_odds));
    if (rest > 0) shift = std::max(shift, static_cast<double>(h.others()));
    free = std::exp(-shift);
    occupied = 0.0;
    for (const ClassLogOdds& e : h) occupied += std::exp(e.log_odds - shift);
    others_share = rest > 0 ? std::exp(h.others() - shift) / rest : 0.0;
    occupied += others_share * rest;
    total = free + occupied;
  }
  double weightOf(const SemanticLogOdds& h, uint16_t class_id) const {
    for (const ClassLogOdds& e : h)
      if (e.class_id == class_id) return std::exp(e.log_odds - shift);
    return others_share;
  }
};

/// f(phi, h) for an increment `all` on every class plus `extra` on one class of
/// weight w_y: log(Z_h / Z_{phi+h}) + sum_k phi_k sigma_k(phi + h).
double logRatio(const CellWeights& c, double all, double extra, double w_y) {
  const double scaled = std::exp(all);
  const double z_post = c.free + scaled * c.occupied + scaled * std::expm1(extra) * w_y;
  return std::log(c.total / z_post) + (all * (z_post - c.free) + extra * scaled * std::exp(extra) * w_y) / z_post;
}

/// sum_{j<w} x^j and sum_{j<w} j x^j (eq. C.4), safe as x -> 1 and for large w.
void geometricSums(double x, int w, double& s1, double& s2) {
  if (w <= 16) {
    s1 = s2 = 0.0;
    double power = 1.0;
    for (int j = 0; j < w; ++j, power *= x) {
      s1 += power;
      s2 += j * power;
    }
    return;
  }
  const double W = w, b = 1.0 - x;  // 1 - x: exact for x near 1 (x = p(free) < 1)
  if (W * b < 1e-2) {
    // Taylor series in b around x = 1; the next term is below 1e-6 relative.
    s1 = W - b * W * (W - 1) / 2 + b * b * W * (W - 1) * (W - 2) / 6;
    s2 = W * (W - 1) / 2 - b * (W - 1) * W * (2 * W - 1) / 6 + b * b / 2 * (W * W * (W - 1) * (W - 1) / 4 - (W - 1) * W * (2 * W - 1) / 6);
    return;
  }
  const double xw = std::pow(x, W);
  s1 = (1.0 - xw) / b;
  s2 = (x - W * xw + (W - 1) * xw * x) / (b * b);  // eq. (C.5)
}

}  // namespace

double logRatio(const LogOddsIncrement& phi, const SemanticLogOdds& h, int num_classes) {
  const CellWeights c(h, num_classes);
  return logRatio(c, phi.all, phi.class_id ? phi.extra : 0.0, phi.class_id ? c.weightOf(h, phi.class_id) : 0.0);
}

double rayInformation(const SrleRay& ray, const SemanticModel& model) {
  const int K = model.num_classes;
  // Everything of a run that does not depend on the class: its weights, p(free), the
  // miss term f(phi- - chi_0, chi) and the sums of eq. (C.4).
  struct Run {
    CellWeights weights;
    double log_free, f_miss, s1, s2;
    int width;
  };
  // Reused between calls: a planner evaluates thousands of rays per pose.
  thread_local std::vector<Run> runs;
  thread_local std::vector<uint16_t> stored;  // classes some run stores explicitly
  runs.clear();
  stored.clear();
  for (const SrleRun& r : ray.runs) {
    const CellWeights c(*r.log_odds, K);
    Run run{c, std::log(c.free / c.total), logRatio(c, model.phi_minus, 0.0, 0.0), 0.0, 0.0, r.width};
    geometricSums(c.free / c.total, r.width, run.s1, run.s2);
    runs.push_back(run);
    for (const ClassLogOdds& e : *r.log_odds)
      if (std::find(stored.begin(), stored.end(), e.class_id) == stored.end()) stored.push_back(e.class_id);
  }

  // eq. (4.8): sum over classes k and runs q of rho(q, k) Theta(q, k), rho and beta by
  // the recursions (4.11). `k == 0` stands for any class no run stores: they all
  // share `others` in every run, so one pass counts for all of them.
  auto classInformation = [&](uint16_t k) {
    double information = 0.0, log_rho_free = 0.0, beta_free = 0.0;
    for (size_t q = 0; q < runs.size(); ++q) {
      const Run& run = runs[q];
      const double w_k = k ? run.weights.weightOf(*ray.runs[q].log_odds, k) : run.weights.others_share;
      if (w_k > 0.0) {
        const double f_hit = logRatio(run.weights, model.phi_plus, model.psi_plus, w_k);
        information += std::exp(log_rho_free) * (w_k / run.weights.total) * ((f_hit + beta_free) * run.s1 + run.f_miss * run.s2);
      }
      beta_free += run.width * run.f_miss;
      log_rho_free += run.width * run.log_free;
      if (log_rho_free < -60.0) break;  // the ray is blocked: later runs add < 1e-26
    }
    return information;
  };
  double total = 0.0;
  for (uint16_t k : stored) total += classInformation(k);
  const int unstored = K - static_cast<int>(stored.size());
  if (unstored > 0) total += unstored * classInformation(0);
  return total;
}

double binaryRayInformation(const SrleRay& ray, const SemanticSensorModel& sensor) {
  // With one class a cell's log-odds vector is [0, occupancy log-odds]: no class
  // stored, all occupied mass in `others`.
  SrleRay binary;
  binary.elements = ray.elements;
  std::vector<SemanticLogOdds> occupancy;  // storage for the runs' log-odds
  occupancy.reserve(ray.runs.size());
  for (const SrleRun& r : ray.runs) {
    const SemanticLogOdds h(r.log_odds->occupancyLogOdds());
    if (!binary.runs.empty() && *binary.runs.back().log_odds == h) {
      binary.runs.back().width += r.width;
    } else {
      occupancy.push_back(h);
      binary.runs.push_back({r.width, &occupancy.back()});
    }
  }
  return rayInformation(binary, SemanticModel::make(sensor, 1, 1));
}

double rayInformationPerElement(const SrleRay& ray, const SemanticModel& model,
                                const std::vector<uint16_t>& palette_ids) {
  const size_t K = palette_ids.size();
  // Full log-odds vectors [0, h_1, ..., h_K] of every element.
  std::vector<std::vector<double>> cells;
  for (const SrleRun& r : ray.runs) {
    std::vector<double> h(K + 1, 0.0);
    const int rest = static_cast<int>(K) - r.log_odds->size();
    for (size_t k = 0; k < K; ++k) {
      const ClassLogOdds* e = r.log_odds->find(palette_ids[k]);
      h[k + 1] = e ? e->log_odds : r.log_odds->others() - std::log(static_cast<double>(rest));
    }
    for (int j = 0; j < r.width; ++j) cells.push_back(h);
  }
  auto softmax = [](const std::vector<double>& v) {
    std::vector<double> p(v.size());
    double z = 0.0;
    for (size_t i = 0; i < v.size(); ++i) z += (p[i] = std::exp(v[i]));
    for (double& x : p) x /= z;
    return p;
  };
  // f(phi, h) = KL(sigma(phi + h) || sigma(h)), element by element.
  auto kl = [&](const std::vector<double>& h, size_t hit_class) {
    std::vector<double> post = h;
    for (size_t k = 1; k <= K; ++k) post[k] += hit_class ? model.phi_plus + (k == hit_class ? model.psi_plus : 0.0)
                                                         : model.phi_minus;
    const std::vector<double> p = softmax(post), q = softmax(h);
    double d = 0.0;
    for (size_t i = 0; i <= K; ++i) d += p[i] * std::log(p[i] / q[i]);
    return d;
  };
  // eq. (4.6): sum_k sum_n p(n, k) C(n, k).
  double total = 0.0;
  for (size_t k = 1; k <= K; ++k) {
    double free_before = 1.0, misses_before = 0.0;
    for (const std::vector<double>& h : cells) {
      const std::vector<double> p = softmax(h);
      total += free_before * p[k] * (kl(h, k) + misses_before);
      free_before *= p[0];
      misses_before += kl(h, 0);
    }
  }
  return total;
}

}  // namespace roam
