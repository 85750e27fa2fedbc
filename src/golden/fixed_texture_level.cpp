// Golden model, texture level determination (section 4.3): u, v at the pixel centre from their
// planes over 1/w's (2^-24), and lambda = log2 rho with OpenGL's rho (the longer of the
// footprint's two axes in level-0 texels) from the exact derivatives of the planes' ratio,
// d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, in integers: an integer log2 (7 bits of fraction of
// log2 rho^2, truncated), the sampler's bias and clamp. Under the primitive rule (section 4.3.1)
// lambda is setup's, one per primitive.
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

// The sampler's bias, then its clamp.
FixedFootprint with_bias(const FixedTexture& t, std::int64_t lambda, FixedFootprint f) {
    f.lambda = std::clamp<std::int64_t>(lambda + t.lod_bias, t.min_lod, t.max_lod);
    return f;
}

}  // namespace

FixedFootprint fixed_texture_level(const FixedPrimitive& p, int px, int py) {
    const FixedTexture& t = p.texture;
    const int dx = px - p.ox, dy = py - p.oy;
    std::int64_t q = p.q.at(dx, dy);
    FixedFootprint f;
    const bool per_pixel = t.lod_rule == static_cast<std::int32_t>(LodRule::Pixel);
    // lambda of a footprint of no extent: log2 of 1e-30 as the float pipeline takes it, -100.
    std::int64_t lambda = per_pixel ? -100 * (std::int64_t{1} << kLodBits) : p.primitive_lambda;
    if (q != 0) {
        // 1/w below zero (a sliver's planes): the ratios are the same with every sign changed.
        const std::int64_t sign = q < 0 ? -1 : 1;
        q *= sign;
        const FixedPlane U = signed_plane(p.uv_w[0], sign), V = signed_plane(p.uv_w[1], sign);
        const FixedPlane Q = signed_plane(p.q, sign);
        const Int128 one = Int128{1} << kUvBits;
        f.u = clamp_uv(div_round(U.at(dx, dy) * one, q));
        f.v = clamp_uv(div_round(V.at(dx, dy) * one, q));
        if (!per_pixel) return with_bias(t, lambda, f);
        // d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, in 2^-24 per pixel.
        const auto d = [&](std::int64_t ua, std::int64_t qa, std::int64_t u) {
            return Int128{clamp_uv(div_round(ua * one - Int128{u} * qa, q))};
        };
        const Int128 dux = d(U.a, Q.a, f.u) * t.width, dvx = d(V.a, Q.a, f.v) * t.height;
        const Int128 duy = d(U.b, Q.b, f.u) * t.width, dvy = d(V.b, Q.b, f.v) * t.height;
        const Int128 rho2 = std::max(dux * dux + dvx * dvx, duy * duy + dvy * dvy);  // 2^-48
        if (rho2 > 0) lambda = log2_floor(rho2, kLodBits - 1) - (2 * kUvBits << (kLodBits - 1));
    }
    return with_bias(t, lambda, f);
}

}  // namespace tessera::golden
