#include "roam_consensus/map_discrepancy.h"

#include <cmath>
#include <stdexcept>

#include "roam_consensus/log_odds_expansion.h"

namespace roam {

MapDifference compareMaps(const SemanticOcTree& a, const SemanticOcTree& b) {
  if (!sameMapParameters(a.options(), b.options()))
    throw std::invalid_argument("compareMaps: maps of different parameters");
  const LogOddsExpansion expansion(a.palette(), a.options().num_stored_classes);
  const int K = expansion.numClasses();
  std::vector<float> prior(K);
  expansion.expand(a.prior(), prior.data());
  const LeafField fa = expansion.field(a), fb = expansion.field(b);
  MapDifference d;
  forEachPiece({&fa, &fb}, [&](uint64_t start, uint64_t end, const long* cover) {
    const float* ha = cover[0] >= 0 ? fa.values(cover[0]) : prior.data();
    const float* hb = cover[1] >= 0 ? fb.values(cover[1]) : prior.data();
    double squared = 0.0;
    for (int k = 0; k < K; ++k) {
      const double diff = static_cast<double>(ha[k]) - hb[k];
      d.max_abs = std::max(d.max_abs, std::fabs(diff));
      squared += diff * diff;
    }
    d.squared += squared * static_cast<double>(end - start);
  });
  return d;
}

}  // namespace roam
