// Golden model, texture level determination (section 4.3): u, v at the pixel centre from their
// planes over 1/w's (2^-24), and lambda = log2 rho with OpenGL's rho (the longer of the
// footprint's two axes in level-0 texels) from the exact derivatives of the planes' ratio,
// d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, in integers: an integer log2 (7 bits of fraction of
// log2 rho^2, truncated), the sampler's bias and clamp. Under the primitive rule (section 4.3.1)
// lambda is setup's, one per primitive. The anisotropic filter (EXT_texture_filter_anisotropic,
// as the float pipeline's texel_footprint): N = ceil(major / minor) probes, at most the sampler's
// limit, along the major axis, each at log2(major / N).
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
        const Int128 du_dx = d(U.a, Q.a, f.u), dv_dx = d(V.a, Q.a, f.v);
        const Int128 du_dy = d(U.b, Q.b, f.u), dv_dy = d(V.b, Q.b, f.v);
        const Int128 dux = du_dx * t.width, dvx = dv_dx * t.height;  // 2^-24 texels per pixel
        const Int128 duy = du_dy * t.width, dvy = dv_dy * t.height;
        const Int128 rx2 = dux * dux + dvx * dvx, ry2 = duy * duy + dvy * dvy;  // 2^-48 texel^2
        const Int128 rho2 = std::max(rx2, ry2);
        if (t.filter == static_cast<std::int32_t>(TextureFilter::Anisotropic) &&
            rho2 > Int128{1} << (2 * kUvBits)) {
            // Minified (rho > 1 texel): the least N with N minor >= major, squared, exact.
            const Int128 minor2 = std::min(rx2, ry2);
            const int most = std::clamp<std::int32_t>(t.max_anisotropy, 1, kMaxProbes);
            f.taps = most;
            for (int n = 1; n < most; ++n) {
                if (Int128{n} * n * minor2 >= rho2) {
                    f.taps = n;
                    break;
                }
            }
            f.axis_u = static_cast<std::int64_t>(rx2 >= ry2 ? du_dx : du_dy);
            f.axis_v = static_cast<std::int64_t>(rx2 >= ry2 ? dv_dx : dv_dy);
            // log2(rho / N) = log2(rho^2 2^8 / N^2) / 2 - 4: 8 more bits before the division
            // (rho^2 < 2^113: within 128 bits).
            const Int128 r2 = (rho2 << 8) / (Int128{f.taps} * f.taps);
            return with_bias(
                t, log2_floor(r2, kLodBits - 1) - ((2 * kUvBits + 8) << (kLodBits - 1)), f);
        }
        if (rho2 > 0) lambda = log2_floor(rho2, kLodBits - 1) - (2 * kUvBits << (kLodBits - 1));
    }
    return with_bias(t, lambda, f);
}

}  // namespace tessera::golden
