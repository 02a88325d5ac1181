#include "ssmi_planner/semantic_information.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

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

/// Runs up to this width take the sums of eq. (C.4) term by term.
constexpr int kShortRun = 16;

/// sum_{j<w} x^j and sum_{j<w} j x^j (eq. C.4) for w = 1..kShortRun, term by term:
/// s1[w - 1], s2[w - 1].
void shortGeometricSums(double x, double* s1, double* s2) {
  double sum1 = 0.0, sum2 = 0.0, power = 1.0;
  for (int j = 0; j < kShortRun; ++j, power *= x) {
    s1[j] = sum1 += power;
    s2[j] = sum2 += j * power;
  }
}

/// The same for w > kShortRun in closed form, safe as x -> 1 and for large w.
void longGeometricSums(double x, int w, double& s1, double& s2) {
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

constexpr int kMaxStored = SemanticModel::kMaxStoredClasses;

/// What Prop. 3 needs of one cell's log-odds vector h, whatever the width of its run
/// and its place along the ray: pi(q, 0) = sigma_0(h), the miss term f(phi-, h), and
/// for every class k the hit probability sigma_k(h) and hit term f(phi+ + psi+ e_k, h).
/// Classes are listed as h stores them, then one class of `others` (they all share it).
struct CellTerms {
  double p_free;    ///< sigma_0(h)
  double log_free;  ///< log sigma_0(h)
  double f_miss;    ///< f(phi-, h)
  int size;         ///< stored classes; index `size` of the arrays is a class of `others`
  double p[kMaxStored + 1];      ///< sigma_k(h); 0 for `others` when every class is stored
  double f_hit[kMaxStored + 1];  ///< f(phi+ + psi+ e_k, h) where sigma_k(h) > 0
  double s1[kShortRun], s2[kShortRun];  ///< eq. (C.4) with x = sigma_0(h) for w = 1..kShortRun
};

CellTerms cellTerms(const SemanticLogOdds& h, const SemanticModel& model) {
  if (h.size() > kMaxStored) throw std::invalid_argument("rayInformation: a cell stores more than K_s = 8 classes");
  const CellWeights c(h, model.num_classes);
  CellTerms t;
  t.p_free = c.free / c.total;
  t.log_free = std::log(t.p_free);
  t.f_miss = logRatio(c, model.phi_minus, 0.0, 0.0);
  shortGeometricSums(t.p_free, t.s1, t.s2);
  t.size = h.size();
  auto hit = [&](int i, double w) {
    t.p[i] = w / c.total;
    t.f_hit[i] = w > 0.0 ? logRatio(c, model.phi_plus, model.psi_plus, w) : 0.0;
  };
  for (int i = 0; i < t.size; ++i) hit(i, std::exp(h[i].log_odds - c.shift));
  hit(t.size, c.others_share);
  return t;
}

/// CellTerms of the log-odds vectors met lately, by value: a map holds few distinct
/// vectors (free space at the clamp, the prior h_0 of unknown space, a few per class)
/// that most runs of a pose's rays share. Direct-mapped; for one model at a time.
class CellTermsCache {
 public:
  const CellTerms& get(const SemanticLogOdds& h, const SemanticModel& model) {
    if (!(model.num_classes == model_.num_classes && model.phi_minus == model_.phi_minus &&
          model.phi_plus == model_.phi_plus && model.psi_plus == model_.psi_plus)) {
      model_ = model;
      ++epoch_;  // forgets every slot
    }
    Slot& slot = slots_[slotOf(h)];
    if (slot.epoch != epoch_ || !slot.holds(h)) {
      slot.terms = cellTerms(h, model);
      slot.others = h.others();
      std::copy(h.begin(), h.end(), slot.entries);
      slot.epoch = epoch_;
    }
    return slot.terms;
  }

 private:
  static constexpr int kBits = 9;
  struct Slot {
    uint64_t epoch = 0;
    float others;
    ClassLogOdds entries[kMaxStored];
    CellTerms terms;
    /// As SemanticLogOdds::operator==.
    bool holds(const SemanticLogOdds& h) const {
      if (terms.size != h.size() || others != h.others()) return false;
      for (int i = 0; i < terms.size; ++i)
        if (!(entries[i] == h[i])) return false;
      return true;
    }
  };
  static uint32_t bitsOf(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  static size_t slotOf(const SemanticLogOdds& h) {
    uint64_t x = bitsOf(h.others()) ^ (static_cast<uint64_t>(h.size()) << 32);
    for (const ClassLogOdds& e : h)
      x = (x ^ bitsOf(e.log_odds) ^ (static_cast<uint64_t>(e.class_id) << 32)) * 0x9E3779B97F4A7C15ull;
    return static_cast<size_t>((x * 0x9E3779B97F4A7C15ull) >> (64 - kBits));
  }

  SemanticModel model_;
  uint64_t epoch_ = 1;  ///< slots of other epochs are empty
  std::vector<Slot> slots_ = std::vector<Slot>(size_t{1} << kBits);
};

/// longGeometricSums of the long runs met lately, by (x, w): the long runs of a pose's
/// rays (free space in front of the sensor, unknown space beyond) repeat a few widths
/// of a few cells. Direct-mapped.
class LongRunSums {
 public:
  void get(double x, int w, double& s1, double& s2) {
    uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    Entry& e = entries_[((bits ^ static_cast<uint64_t>(w)) * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
    if (e.w != w || e.x != x) {
      e.x = x;
      e.w = w;
      longGeometricSums(x, w, e.s1, e.s2);
    }
    s1 = e.s1;
    s2 = e.s2;
  }

 private:
  static constexpr int kBits = 8;
  struct Entry {
    double x = 0.0, s1 = 0.0, s2 = 0.0;
    int w = 0;  ///< 0: empty (long runs are longer)
  };
  std::vector<Entry> entries_ = std::vector<Entry>(size_t{1} << kBits);
};

/// rayInformation() with what it keeps between calls: the cells' terms, the long
/// runs' sums and the per-class scratch.
class ClosedForm {
 public:
  /// eq. (4.8): sum over classes k and runs q of rho(q, k) Theta(q, k). By (4.11)
  /// rho(q, k) = sigma_k(chi_q) prod_{j<q} pi(j, 0)^w_j and beta(q, k) adds the misses
  /// sum_{j<q} w_j f(phi-, chi_j) to f(phi+ + psi+ e_k, chi_q): only sigma_k and the
  /// hit term depend on the class, so one pass over the runs serves every class.
  double information(const SrleRay& ray, const SemanticModel& model) {
    stored_.clear();
    information_.clear();
    others_information_ = 0.0;
    log_rho_free_ = beta_free_ = 0.0;
    for (const SrleRun& r : ray.runs) __builtin_prefetch(r.log_odds);  // tree nodes: likely cache misses
    size_t q = 0;
    while (q < ray.runs.size()) {
      const bool blocked = addRun(ray.runs[q++], model);
      if (blocked) break;
    }
    // Classes stored only beyond the blocked end had `others` all along.
    for (; q < ray.runs.size(); ++q)
      for (const ClassLogOdds& e : *ray.runs[q].log_odds) indexOf(e.class_id);

    double total = 0.0;
    for (double information : information_) total += information;
    const int unstored = model.num_classes - static_cast<int>(stored_.size());
    if (unstored > 0) total += unstored * others_information_;
    return total;
  }

 private:
  /// Adds run r's rho Theta to every class's sum; true once the ray is blocked (later
  /// runs add < 1e-26).
  bool addRun(const SrleRun& r, const SemanticModel& model) {
    const CellTerms& c = cells_.get(*r.log_odds, model);
    double s1 = 0.0, s2 = 0.0;  // eq. (C.4) with x = pi(q, 0)
    if (r.width > kShortRun)
      long_runs_.get(c.p_free, r.width, s1, s2);
    else if (r.width > 0)
      s1 = c.s1[r.width - 1], s2 = c.s2[r.width - 1];
    // rho's free part prod_{j<q} pi(j, 0)^w_j; exactly 1 before the first run.
    const double rho_free = log_rho_free_ == 0.0 ? 1.0 : std::exp(log_rho_free_);
    auto rhoTheta = [&](int i) {
      return c.p[i] > 0.0 ? rho_free * c.p[i] * ((c.f_hit[i] + beta_free_) * s1 + c.f_miss * s2) : 0.0;
    };
    const double others = rhoTheta(c.size);
    theta_.assign(stored_.size(), others);
    for (int i = 0; i < c.size; ++i) {
      const size_t j = indexOf((*r.log_odds)[i].class_id);
      if (j == theta_.size()) theta_.push_back(0.0);  // a class first stored here
      theta_[j] = rhoTheta(i);
    }
    for (size_t j = 0; j < stored_.size(); ++j) information_[j] += theta_[j];
    others_information_ += others;
    beta_free_ += r.width * c.f_miss;
    log_rho_free_ += r.width * c.log_free;
    return log_rho_free_ < -60.0;
  }

  /// The index of class k among the stored ones; a class first stored now starts with
  /// the sum of `others` so far (it had `others` in the runs before).
  size_t indexOf(uint16_t k) {
    const size_t j = std::find(stored_.begin(), stored_.end(), k) - stored_.begin();
    if (j == stored_.size()) {
      stored_.push_back(k);
      information_.push_back(others_information_);
    }
    return j;
  }

  CellTermsCache cells_;
  LongRunSums long_runs_;
  std::vector<uint16_t> stored_;     ///< classes some run so far stores explicitly
  std::vector<double> information_;  ///< sum over the runs so far, per stored class
  std::vector<double> theta_;        ///< the current run's rho Theta, per stored class
  double others_information_;        ///< the same for any class no run so far stores
  double log_rho_free_, beta_free_;  ///< sum_{j<q} w_j log pi(j, 0), sum_{j<q} w_j f(phi-, chi_j)
};

}  // namespace

double logRatio(const LogOddsIncrement& phi, const SemanticLogOdds& h, int num_classes) {
  const CellWeights c(h, num_classes);
  return logRatio(c, phi.all, phi.class_id ? phi.extra : 0.0, phi.class_id ? c.weightOf(h, phi.class_id) : 0.0);
}

double rayInformation(const SrleRay& ray, const SemanticModel& model) {
  // Reused between calls: a planner evaluates thousands of rays per pose. On the heap,
  // so that the calculation addresses it through a pointer rather than as a
  // thread-local object (each access a __tls_get_addr call in a shared library).
  thread_local const std::unique_ptr<ClosedForm> closed_form = std::make_unique<ClosedForm>();
  return closed_form->information(ray, model);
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
