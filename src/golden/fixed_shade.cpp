// Golden model, Gouraud and flat shading (section 4.4): the perspective-correct colour at a pixel
// centre, colour/w over 1/w from their planes (both in the primitive's raw units, so the ratio
// needs no rescaling), rounded to 1.0 = 2^16 and clamped to [0, 1] as the float pipeline clamps.
// A Fast Phong primitive's planes hold its unlit Od, which section 4.5's stage then lights.
#include "golden/fixed_stages.h"

namespace tessera::golden {
namespace {

FixedColour interpolated(const FixedPrimitive& p, int px, int py) {
    FixedColour out;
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

}  // namespace

FixedColour fixed_shade(const FixedPrimitive& p, int px, int py) {
    if (p.flat) {
        FixedColour out;
        for (int k = 0; k < 4; ++k) out.c[k] = p.flat_colour[k];
        return out;
    }
    if (!p.fast.on) return interpolated(p, px, py);
    FixedColour od;
    if (p.fast.constant_od)
        for (int k = 0; k < 4; ++k) od.c[k] = p.fast.od[k];
    else
        od = interpolated(p, px, py);
    return fixed_fast_phong(p.fast, od, px, py);
}

}  // namespace tessera::golden
