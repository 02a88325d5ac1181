#include "roam_consensus/team_mean_map.h"

#include <stdexcept>

#include "roam_consensus/log_odds_expansion.h"

namespace roam {

TeamMeanMap::TeamMeanMap(int64_t round, const std::vector<const SemanticOcTree*>& maps,
                         const SemanticOcTreeOptions& map)
    : round_(round), map_(map) {
  map.validate();
  if (maps.empty()) throw std::invalid_argument("TeamMeanMap: no maps");
  for (const SemanticOcTree* m : maps)
    if (m == nullptr || !sameMapParameters(m->options(), map))
      throw std::invalid_argument("TeamMeanMap: a map is missing or has another resolution, K_s, palette or prior");
  const LogOddsExpansion expansion(map.palette, map.num_stored_classes);
  const int K = expansion.numClasses();
  std::vector<float> prior(K), mean(K);
  expansion.expand(SemanticLogOdds(map.sensor_model.priorLogOdds()), prior.data());

  std::vector<LeafField> fields;
  fields.reserve(maps.size());
  for (const SemanticOcTree* m : maps) fields.push_back(expansion.field(*m));
  std::vector<const LeafField*> pointers;
  for (const LeafField& f : fields) pointers.push_back(&f);
  const double share = 1.0 / static_cast<double>(maps.size());
  forEachPiece(pointers, [&](uint64_t start, uint64_t end, const long* cover) {
    for (int k = 0; k < K; ++k) {
      double sum = 0.0;  // robot by robot, in the order given: the same floats everywhere
      for (size_t j = 0; j < fields.size(); ++j) sum += cover[j] >= 0 ? fields[j].values(cover[j])[k] : prior[k];
      mean[k] = static_cast<float>(sum * share);
    }
    const SemanticLogOdds s = expansion.truncate(mean.data());
    forEachAlignedCube(start, end, [&](uint64_t cube, unsigned depth) {
      leaves_.push_back({cube, static_cast<uint8_t>(depth), s});
    });
  });
}

void TeamMeanMap::writeTo(SemanticOcTree& out) const {
  if (!sameMapParameters(out.options(), map_))
    throw std::invalid_argument("TeamMeanMap: the output map has another resolution, K_s, palette or prior");
  std::vector<LeafAssignment> leaves = leaves_;  // assignLeaves moves them out
  out.assignLeaves(leaves);
}

}  // namespace roam
