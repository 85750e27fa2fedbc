// Golden model, Gouraud and flat shading (section 4.4): the perspective-correct colour at a pixel
// centre, colour/w over 1/w from their planes (both in the primitive's raw units, so the ratio
// needs no rescaling), rounded to 1.0 = 2^16 and clamped to [0, 1] as the float pipeline clamps.
#include "golden/fixed_stages.h"

namespace tessera::golden {

FixedColour fixed_shade(const FixedPrimitive& p, int px, int py) {
    FixedColour out;
    if (p.flat) {
        for (int k = 0; k < 4; ++k) out.c[k] = p.flat_colour[k];
        return out;
    }
    const int dx = px - p.ox, dy = py - p.oy;
    std::int64_t q = p.q.at(dx, dy);
    if (q == 0) return out;  // no colour to divide out: black (docs/fixed-point.md)
    // A sliver's planes may give 1/w below zero at a pixel it covers (as the float planes do);
    // the ratio is the same with both signs changed.
    const std::int64_t sign = q < 0 ? -1 : 1;
    q *= sign;
    for (int k = 0; k < 4; ++k) {
        std::int64_t cw = sign * p.colour_w[k].at(dx, dy);
        cw = cw < 0 ? 0 : (cw > q ? q : cw);  // the clamp to [0, 1] before the division
        out.c[k] = div_round(static_cast<Int128>(cw) << kColourBits, q);
    }
    return out;
}

}  // namespace tessera::golden
