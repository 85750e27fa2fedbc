// Golden model, anti-aliasing (section 4.6): a pixel's coverage mask from the edge functions,
// which are integers already (raster/coverage.h, the float pipeline's own test): coverage is
// the same bits in both arithmetics.
#include "golden/fixed_stages.h"

namespace tessera::golden {

CoverageMask fixed_coverage(const FixedPrimitive& p, const SamplePattern& s, int px, int py) {
    return coverage(p.edge, s, p.edge[0].at(px, py), p.edge[1].at(px, py), p.edge[2].at(px, py));
}

}  // namespace tessera::golden
