#include "roam_consensus/map_consensus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "roam_consensus/map_objective.h"

namespace roam {
namespace {

/// Alg. 1 line 12 on a compressed cell, as SemanticLogOdds clamps it: every stored
/// class and `others`.
SemanticLogOdds clamped(const SemanticLogOdds& s, float lo, float hi) {
  ClassLogOdds entries[SemanticModel::kMaxStoredClasses];
  int n = 0;
  for (const ClassLogOdds& e : s) entries[n++] = {e.class_id, std::clamp(e.log_odds, lo, hi)};
  SemanticLogOdds out;
  out.assign(entries, n, s.others() == SemanticLogOdds::kEmpty ? s.others() : std::clamp(s.others(), lo, hi));
  return out;
}

}  // namespace

MapLocalStep mapLocalStepFromString(const std::string& name) {
  if (name == "evidence") return MapLocalStep::kEvidence;
  if (name == "gradient") return MapLocalStep::kGradient;
  throw std::invalid_argument("unknown map consensus local step '" + name + "' (evidence, gradient)");
}

void MapConsensusOptions::validate() const {
  if (!(consensus_step >= 0.0 && consensus_step <= 1.0))
    throw std::invalid_argument("MapConsensusOptions: consensus_step (eps_m) must be in [0, 1]");
  if (!(gradient_step >= 0.0)) throw std::invalid_argument("MapConsensusOptions: gradient_step must not be negative");
  if (!(log_odds_step >= 0.0f && log_odds_step <= 1.0f))
    throw std::invalid_argument("MapConsensusOptions: log_odds_step must be in [0, 1]");
}

MapConsensus::MapConsensus(const MapConsensusOptions& options, const SemanticOcTreeOptions& map,
                           const CommunicationGraph& graph, int self)
    : options_(options),
      map_(map),
      expansion_(map.palette, map.num_stored_classes),
      prior_(map.palette.size()),
      clamp_min_(map.sensor_model.clamp_min),
      clamp_max_(map.sensor_model.clamp_max),
      graph_(graph),
      self_(self),
      state_(map.palette.size()) {
  options.validate();
  map.validate();
  if (self < 0 || self >= graph.size()) throw std::invalid_argument("MapConsensus: robot outside the team");
  // The prior of unknown space is the value every SemanticOcTree gives a new voxel.
  expansion_.expand(SemanticLogOdds(map.sensor_model.priorLogOdds()), prior_.data());
}

void MapConsensus::checkMap(const SemanticOcTree& tree, const char* what) const {
  if (!sameMapParameters(tree.options(), map_))
    throw std::invalid_argument(std::string("MapConsensus: the ") + what +
                                " has another resolution, K_s, palette or prior");
}

MapIntegration MapConsensus::integrate(const SemanticOcTree& own, const SemanticOcTree& sent,
                                       const std::vector<NeighbourMap>& neighbours) {
  checkMap(own, "own map");
  checkMap(sent, "sent map");
  const size_t n = neighbours.size();
  std::vector<LeafField> received;
  received.reserve(n);
  std::vector<double> weights;
  for (size_t j = 0; j < n; ++j) {
    const int robot = neighbours[j].robot;
    if (robot == self_ || robot < 0 || robot >= graph_.size() || !graph_.adjacent(self_, robot))
      throw std::invalid_argument("MapConsensus: robot " + std::to_string(robot) + " is not a neighbour");
    for (size_t i = 0; i < j; ++i)
      if (neighbours[i].robot == robot) throw std::invalid_argument("MapConsensus: a neighbour's map given twice");
    checkMap(*neighbours[j].map, "neighbour's map");
    received.push_back(expansion_.field(*neighbours[j].map));
    weights.push_back(graph_.weight(self_, robot));
  }
  const LeafField own_field = expansion_.field(own), sent_field = expansion_.field(sent);
  std::vector<const LeafField*> fields{&own_field, &state_, &sent_field};
  for (const LeafField& r : received) fields.push_back(&r);

  const int K = expansion_.numClasses();
  const bool evidence = options_.local_step == MapLocalStep::kEvidence;
  const double eps = options_.consensus_step, team = graph_.size();
  const double alpha = options_.gradient_step / (iterations_ + 1);
  // phi of the team maps as teamMap() writes them: h = h_0 + |V| s for `evidence`, h
  // itself for `gradient`, clamped. Where several robots saw a voxel the team map sits
  // at a clamp and stays there when one robot's surface voxel flips between hits and
  // misses; without the clamp phi would stay high for as long as the robots drive
  // through ground the team has mapped.
  const float team_scale = evidence ? static_cast<float>(team) : 1.0f, offset = evidence ? 1.0f : 0.0f;
  auto team_value = [&](float state, int k) {
    return std::clamp(offset * prior_[k] + team_scale * state, clamp_min_, clamp_max_);
  };
  // Two messages of states that differ by less than this may still differ by a step
  // of the messages' log-odds (options().log_odds_step): not a disagreement to correct.
  const double rounding = 1.5 * options_.log_odds_step;
  std::vector<double> phi(n, 0.0), gradient(K), sigma(K);
  std::vector<float> mine(K), mine_team(K), value(K), exchanged(K);
  std::vector<double> step(K);
  LeafField next(K);
  next.reserve(state_.size() + own_field.size());

  forEachPiece(fields, [&](uint64_t start, uint64_t end, const long* cover) {
    const float* own_h = cover[0] >= 0 ? own_field.values(cover[0]) : nullptr;
    const float* state = cover[1] >= 0 ? state_.values(cover[1]) : nullptr;
    const float* sent_h = cover[2] >= 0 ? sent_field.values(cover[2]) : nullptr;
    if (evidence && state == nullptr && n == 0) return;  // nothing to correct
    // This robot's side of the step as its neighbours hold it, s^i = y^i + e^i (or
    // h^i) when it sent, h_0 where its message left the piece unknown (s = 0).
    for (int k = 0; k < K; ++k) {
      const float h = sent_h ? sent_h[k] : prior_[k];
      mine[k] = evidence ? h - prior_[k] : h;
      mine_team[k] = team_value(mine[k], k);
    }
    // Line 4 in difference form, eps sum_j A_ij (h^j - h^i); a neighbour that does not
    // know the piece holds h_0 there (s = 0).
    std::fill(step.begin(), step.end(), 0.0);
    const double voxels = static_cast<double>(end - start);
    for (size_t j = 0; j < n; ++j) {
      const float* theirs = cover[3 + j] >= 0 ? received[j].values(cover[3 + j]) : nullptr;
      double squared = 0.0;
      for (int k = 0; k < K; ++k) {
        const float t = theirs ? (evidence ? theirs[k] - prior_[k] : theirs[k]) : (evidence ? 0.0f : prior_[k]);
        const double d = static_cast<double>(t) - mine[k];
        if (std::fabs(d) > rounding) step[k] += eps * weights[j] * d;
        const double team_d = static_cast<double>(team_value(t, k)) - mine_team[k];
        squared += team_d * team_d;
      }
      phi[j] += weights[j] * squared * voxels;
    }
    if (evidence) {
      // y^i(k+1) = y^i + the step: the corrections, apart from the robot's own evidence,
      // such that s^i = y^i + e^i is a K_s vector (LogOddsExpansion) as the messages
      // carry it. The neighbours only ever see truncated states; a remainder below the
      // K_s largest classes that only this robot holds would stay in s^i, its message
      // would differ from theirs in every voxel of more than K_s classes after every
      // step, and those voxels would never stop moving (the deltas grew round by round
      // with noisy labels).
      for (int k = 0; k < K; ++k) {
        const float e = own_h ? own_h[k] - prior_[k] : 0.0f;
        exchanged[k] = prior_[k] + static_cast<float>((state ? state[k] : 0.0) + step[k]) + e;
      }
      expansion_.expand(expansion_.truncate(exchanged.data()), exchanged.data());
      for (int k = 0; k < K; ++k) value[k] = exchanged[k] - (own_h ? own_h[k] : prior_[k]);
    } else {
      // Lines 6-11 at h~ = h + the step, towards log q_t^i, the own map (h_0 where it
      // knows nothing).
      const float* h = state ? state : own_h ? own_h : prior_.data();
      for (int k = 0; k < K; ++k) value[k] = static_cast<float>(h[k] + step[k]);
      mapObjectiveGradient(value.data(), own_h ? own_h : prior_.data(), K, gradient.data(), sigma.data());
      for (int k = 0; k < K; ++k) value[k] += static_cast<float>(alpha * gradient[k]);
    }
    forEachAlignedCube(start, end, [&](uint64_t cube, unsigned depth) {
      std::copy(value.begin(), value.end(), next.append(cube, depth));
    });
  });

  state_.swap(next);
  ++iterations_;
  MapIntegration result;
  for (size_t j = 0; j < n; ++j) result.discrepancy.emplace_back(neighbours[j].robot, phi[j]);
  return result;
}

template <class F>
void MapConsensus::writeMap(const SemanticOcTree& own, SemanticOcTree& out, bool clamp, F&& value) const {
  checkMap(own, "own map");
  checkMap(out, "output map");
  const LeafField own_field = expansion_.field(own);  // read before `out` is replaced (it may be `own`)
  const int K = expansion_.numClasses();
  std::vector<float> h(K);
  std::vector<LeafAssignment> leaves;
  leaves.reserve(own_field.size() + state_.size());
  forEachPiece({&own_field, &state_}, [&](uint64_t start, uint64_t end, const long* cover) {
    value(cover[0] >= 0 ? own_field.values(cover[0]) : nullptr, cover[1] >= 0 ? state_.values(cover[1]) : nullptr,
          h.data());
    SemanticLogOdds s = expansion_.truncate(h.data());
    if (clamp) s = clamped(s, clamp_min_, clamp_max_);
    forEachAlignedCube(start, end, [&](uint64_t cube, unsigned depth) {
      leaves.push_back({cube, static_cast<uint8_t>(depth), s});
    });
  });
  out.assignLeaves(leaves);
}

void MapConsensus::exchangedMap(const SemanticOcTree& own, SemanticOcTree& out) const {
  const int K = expansion_.numClasses();
  if (options_.local_step == MapLocalStep::kEvidence) {
    writeMap(own, out, false, [&](const float* own_h, const float* y, float* h) {
      for (int k = 0; k < K; ++k) h[k] = prior_[k] + (y ? y[k] : 0.0f) + (own_h ? own_h[k] - prior_[k] : 0.0f);
    });
  } else {
    writeMap(own, out, false, [&](const float* own_h, const float* state, float* h) {
      std::copy_n(state ? state : own_h, K, h);
    });
  }
}

void MapConsensus::teamMap(const SemanticOcTree& own, SemanticOcTree& out) const {
  const int K = expansion_.numClasses();
  if (options_.local_step == MapLocalStep::kEvidence) {
    const float team = static_cast<float>(graph_.size());
    writeMap(own, out, true, [&](const float* own_h, const float* y, float* h) {
      for (int k = 0; k < K; ++k)
        h[k] = prior_[k] + team * ((y ? y[k] : 0.0f) + (own_h ? own_h[k] - prior_[k] : 0.0f));
    });
  } else {
    writeMap(own, out, true, [&](const float* own_h, const float* state, float* h) {
      std::copy_n(state ? state : own_h, K, h);
    });
  }
}

}  // namespace roam
