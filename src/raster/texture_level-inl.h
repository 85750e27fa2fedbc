// Texture level determination (section 4.3): the vector kernel for a run of one primitive's
// pixels along a row under the per-pixel rule with an isotropic filter, compiled once per SIMD
// target (tessera/simd.h). Lanes are pixels; each is texel_footprint's arithmetic (the planes,
// three IEEE divisions by q and two square roots, level_log2's steps, the bias and clamp), so
// every target gives its bits.
#if defined(TESSERA_RASTER_TEXTURE_LEVEL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_TEXTURE_LEVEL_INL_H_
#undef TESSERA_RASTER_TEXTURE_LEVEL_INL_H_
#else
#define TESSERA_RASTER_TEXTURE_LEVEL_INL_H_
#endif

#include <cstdint>
#include <limits>

#include <hwy/highway.h>

#include "raster/texture_level.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// level_log2 per lane.
template <class DF, class V>
HWY_INLINE V LevelLog2(DF df, V x) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const auto bits = hn::BitCast(du, x);
    auto e = hn::Sub(hn::BitCast(di, hn::ShiftRight<23>(bits)), hn::Set(di, 127));
    auto m =
        hn::BitCast(df, hn::Or(hn::And(bits, hn::Set(du, 0x7FFFFFu)), hn::Set(du, 0x3F800000u)));
    const auto high = hn::Gt(m, hn::Set(df, 1.41421356f));
    m = hn::IfThenElse(high, hn::Mul(m, hn::Set(df, 0.5f)), m);
    e = hn::IfThenElse(hn::RebindMask(di, high), hn::Add(e, hn::Set(di, 1)), e);
    const auto one = hn::Set(df, 1.0f);
    const auto t = hn::Div(hn::Sub(m, one), hn::Add(m, one)), t2 = hn::Mul(t, t);
    auto s = hn::Add(hn::Mul(t2, hn::Set(df, 1.0f / 9.0f)), hn::Set(df, 1.0f / 7.0f));
    s = hn::Add(hn::Mul(s, t2), hn::Set(df, 1.0f / 5.0f));
    s = hn::Add(hn::Mul(s, t2), hn::Set(df, 1.0f / 3.0f));
    s = hn::Add(hn::Mul(s, t2), one);
    const auto r = hn::Add(hn::ConvertTo(df, e), hn::Mul(hn::Mul(t, s), hn::Set(df, 2.88539008f)));
    return hn::IfThenElse(hn::Lt(x, hn::Set(df, std::numeric_limits<float>::infinity())), r, x);
}

// std::max(a, b): b where a < b, else a (NaN in a kept, NaN in b not).
template <class V>
HWY_INLINE V MaxAsStd(V a, V b) {
    return hn::IfThenElse(hn::Lt(a, b), b, a);
}

HWY_INLINE void Isotropic(const Primitive& p, int px0, int py, int n, const Sampler& sampler,
                          glm::vec2 size, const Footprints& out) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const float fy = static_cast<float>(py - p.oy);
    const PlaneEquation &Q = p.inv_w, &U = p.uv_w[0], &V = p.uv_w[1];
    const auto q_row = hn::Set(df, Q.row(fy)), u_row = hn::Set(df, U.row(fy)),
               v_row = hn::Set(df, V.row(fy));
    const auto qa = hn::Set(df, Q.a), qb = hn::Set(df, Q.b), ua = hn::Set(df, U.a),
               ub = hn::Set(df, U.b), va = hn::Set(df, V.a), vb = hn::Set(df, V.b);
    const auto sx = hn::Set(df, size.x), sy = hn::Set(df, size.y);
    const auto tiny = hn::Set(df, 1e-30f), bias = hn::Set(df, sampler.lod_bias),
               lo = hn::Set(df, sampler.min_lod), hi = hn::Set(df, sampler.max_lod);
    const auto lane = hn::Iota(di, 0);
    for (int j = 0; j < n; j += lanes) {
        const auto fx = hn::ConvertTo(df, hn::Add(hn::Set(di, px0 + j - p.ox), lane));
        const auto q = hn::Add(q_row, hn::Mul(qa, fx));
        const auto u = hn::Div(hn::Add(u_row, hn::Mul(ua, fx)), q);
        const auto v = hn::Div(hn::Add(v_row, hn::Mul(va, fx)), q);
        // uv_derivatives, then footprint_lengths.
        const auto dxu = hn::Mul(hn::Div(hn::Sub(ua, hn::Mul(u, qa)), q), sx);
        const auto dxv = hn::Mul(hn::Div(hn::Sub(va, hn::Mul(v, qa)), q), sy);
        const auto dyu = hn::Mul(hn::Div(hn::Sub(ub, hn::Mul(u, qb)), q), sx);
        const auto dyv = hn::Mul(hn::Div(hn::Sub(vb, hn::Mul(v, qb)), q), sy);
        const auto rx = hn::Sqrt(hn::Add(hn::Mul(dxu, dxu), hn::Mul(dxv, dxv)));
        const auto ry = hn::Sqrt(hn::Add(hn::Mul(dyu, dyu), hn::Mul(dyv, dyv)));
        const auto rho = MaxAsStd(rx, ry);
        auto lambda = hn::Add(LevelLog2(df, MaxAsStd(rho, tiny)), bias);
        // std::clamp(lambda, lo, hi): lo where lambda < lo, else hi where hi < lambda.
        lambda =
            hn::IfThenElse(hn::Lt(lambda, lo), lo, hn::IfThenElse(hn::Lt(hi, lambda), hi, lambda));
        if (n - j >= lanes) {
            hn::StoreU(u, df, out.u + j);
            hn::StoreU(v, df, out.v + j);
            hn::StoreU(lambda, df, out.lambda + j);
            hn::StoreU(hn::Zero(df), df, out.axis_u + j);
            hn::StoreU(hn::Zero(df), df, out.axis_v + j);
            hn::StoreU(hn::Set(di, 1), di, out.taps + j);
            continue;
        }
        // A short last vector stores its lanes alone: the run's end may be the array's.
        const auto keep = hn::FirstN(df, static_cast<std::size_t>(n - j));
        hn::BlendedStore(u, keep, df, out.u + j);
        hn::BlendedStore(v, keep, df, out.v + j);
        hn::BlendedStore(lambda, keep, df, out.lambda + j);
        hn::BlendedStore(hn::Zero(df), keep, df, out.axis_u + j);
        hn::BlendedStore(hn::Zero(df), keep, df, out.axis_v + j);
        hn::BlendedStore(hn::Set(di, 1), hn::RebindMask(di, keep), di, out.taps + j);
    }
}

void IsotropicRun(const Primitive& p, int px0, int py, int n, const Sampler& sampler,
                  glm::vec2 size, const Footprints& out) {
    Isotropic(p, px0, py, n, sampler, size, out);
}

void IsotropicRuns(const LevelRun* runs, int count) {
    for (int k = 0; k < count; ++k) {
        const LevelRun& r = runs[k];
        Isotropic(*r.p, r.px0, r.py, r.n, *r.sampler, r.size, r.out);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_TEXTURE_LEVEL_INL_H_
