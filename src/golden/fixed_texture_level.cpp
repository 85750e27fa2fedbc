// Golden model, texture level determination (section 4.3): u, v at the pixel centre from their
// planes over 1/w's (2^-24), and lambda = log2 rho with OpenGL's rho (the longer of the
// footprint's two axes in level-0 texels) from the exact derivatives of the planes' ratio,
// d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, in integers: an integer log2 (7 bits of fraction of
// log2 rho^2, truncated), the sampler's bias and clamp.
#include <algorithm>

#include "golden/fixed_stages.h"

namespace tessera::golden {
namespace {

// Texture coordinates and derivatives are kept within +-2^40 (2^16 textures' widths, 2^-24
// units): the products below then stay inside 128 bits.
constexpr std::int64_t kMaxUv = std::int64_t{1} << 40;

std::int64_t clamp_uv(Int128 v) {
    return static_cast<std::int64_t>(v > kMaxUv ? kMaxUv : (v < -kMaxUv ? -kMaxUv : v));
}

// floor(2^frac log2 x) for x > 0: the integer part from the highest set bit, the fraction bit
// by bit by squaring the mantissa (kept to 62 bits).
std::int64_t log2_fixed(Int128 x, int frac) {
    int n = 0;
    while ((x >> (n + 1)) != 0) ++n;
    const Int128 one = Int128{1} << 62;
    Int128 m = n >= 62 ? x >> (n - 62) : x << (62 - n);
    std::int64_t r = static_cast<std::int64_t>(n) << frac;
    for (int i = frac - 1; i >= 0; --i) {
        m = (m * m) >> 62;
        if (m >= 2 * one) {
            m >>= 1;
            r |= std::int64_t{1} << i;
        }
    }
    return r;
}

}  // namespace

FixedFootprint fixed_texture_level(const FixedPrimitive& p, int px, int py) {
    const FixedTexture& t = p.texture;
    const int dx = px - p.ox, dy = py - p.oy;
    std::int64_t q = p.q.at(dx, dy);
    FixedFootprint f;
    // lambda of a footprint of no extent: log2 of 1e-30 as the float pipeline takes it, -100.
    std::int64_t lambda = -100 * (std::int64_t{1} << kLodBits);
    if (q != 0) {
        // 1/w below zero (a sliver's planes): the ratios are the same with every sign changed.
        const std::int64_t sign = q < 0 ? -1 : 1;
        q *= sign;
        const FixedPlane U = signed_plane(p.uv_w[0], sign), V = signed_plane(p.uv_w[1], sign);
        const FixedPlane Q = signed_plane(p.q, sign);
        const Int128 one = Int128{1} << kUvBits;
        f.u = clamp_uv(div_round(U.at(dx, dy) * one, q));
        f.v = clamp_uv(div_round(V.at(dx, dy) * one, q));
        // d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, in 2^-24 per pixel.
        const auto d = [&](std::int64_t ua, std::int64_t qa, std::int64_t u) {
            return Int128{clamp_uv(div_round(ua * one - Int128{u} * qa, q))};
        };
        const Int128 dux = d(U.a, Q.a, f.u) * t.width, dvx = d(V.a, Q.a, f.v) * t.height;
        const Int128 duy = d(U.b, Q.b, f.u) * t.width, dvy = d(V.b, Q.b, f.v) * t.height;
        const Int128 rho2 = std::max(dux * dux + dvx * dvx, duy * duy + dvy * dvy);  // 2^-48
        if (rho2 > 0) lambda = log2_fixed(rho2, kLodBits - 1) - (2 * kUvBits << (kLodBits - 1));
    }
    f.lambda = std::clamp<std::int64_t>(lambda + t.lod_bias, t.min_lod, t.max_lod);
    return f;
}

}  // namespace tessera::golden
