// Texture sampling (section 4.7): the vector kernel for the common case, a run of trilinear
// probes (bilinear where magnified) in a texture whose sides are powers of two, compiled once per
// SIMD target (tessera/simd.h). Lanes are pixels, each with its own level of detail: its levels'
// sizes and tiles are looked up per lane, its four texels per level gathered. Every step is the
// scalar sampler's (the clamp and floor of split(), the wrap, the two lerps per level, the lerp
// between levels, the division by 255) and then combine()'s, so every target gives its bits.
#if defined(TESSERA_RASTER_TEXTURE_SAMPLE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_TEXTURE_SAMPLE_INL_H_
#undef TESSERA_RASTER_TEXTURE_SAMPLE_INL_H_
#else
#define TESSERA_RASTER_TEXTURE_SAMPLE_INL_H_
#endif

#include <algorithm>
#include <cstdint>

#include <hwy/highway.h>

#include "core/limits.h"
#include "raster/texture_sample.h"
#include "raster/texture_storage.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;

using LevelTables = Texture::Storage::LevelTables;

// split(): x clamped to +-2^30 (NaN to -2^30), floor(x) and the fraction. Floor rounds in
// float, exactly (beyond 2^24 every float is whole), so it is the int that split() truncates to.
HWY_INLINE VI Split(DF df, VF x, VF& frac) {
    const DI di;
    const auto k = hn::Set(df, 1073741824.0f);
    x = hn::Min(hn::IfThenElse(hn::Gt(x, hn::Neg(k)), x, hn::Neg(k)), k);
    const VF whole = hn::Floor(x);
    frac = hn::Sub(x, whole);
    return hn::ConvertTo(di, whole);
}

// wrap() for power-of-two sizes, per lane.
HWY_INLINE VI Wrap(TextureWrap mode, VI i, VI size) {
    const DI di;
    const auto one = hn::Set(di, 1);
    switch (mode) {
        case TextureWrap::Repeat: return hn::And(i, hn::Sub(size, one));
        case TextureWrap::Clamp: return hn::Min(hn::Max(i, hn::Zero(di)), hn::Sub(size, one));
        case TextureWrap::Mirror: {
            VI r = hn::Sub(hn::And(i, hn::Sub(hn::Add(size, size), one)), size);
            r = hn::IfThenElse(hn::Gt(r, hn::Set(di, -1)), r, hn::Sub(hn::Neg(r), one));
            return hn::Sub(hn::Sub(size, one), r);
        }
    }
    return i;
}

// The channels of gathered RGBA8 texels as floats 0..255 (R in the low byte).
HWY_INLINE void Unpack(hn::Vec<DU> t, VF c[4]) {
    const DF df;
    const DU du;
    const auto mask = hn::Set(du, 0xFFu);
    c[0] = hn::ConvertTo(df, hn::BitCast(DI(), hn::And(t, mask)));
    c[1] = hn::ConvertTo(df, hn::BitCast(DI(), hn::And(hn::ShiftRight<8>(t), mask)));
    c[2] = hn::ConvertTo(df, hn::BitCast(DI(), hn::And(hn::ShiftRight<16>(t), mask)));
    c[3] = hn::ConvertTo(df, hn::BitCast(DI(), hn::ShiftRight<24>(t)));
}

// Each lane's level's first texel, t.first_texel[l]: with a vector of 16 lanes or 8, a lane
// permutation of the 16-entry table (twice for 8, choosing by l's top bit), where a gather would
// load it lane by lane; elsewhere the gather.
HWY_INLINE VI FirstTexel(const LevelTables& t, VI l) {
    const DI di;
    constexpr std::size_t kLanes = hn::MaxLanes(DI());
    if constexpr (kLanes == 16) {
        return hn::TableLookupLanes(hn::Load(di, t.first_texel), hn::IndicesFromVec(di, l));
    } else if constexpr (kLanes == 8) {
        const auto low = hn::IndicesFromVec(di, hn::And(l, hn::Set(di, 7)));
        const VI lo = hn::TableLookupLanes(hn::Load(di, t.first_texel), low);
        const VI hi = hn::TableLookupLanes(hn::Load(di, t.first_texel + 8), low);
        return hn::IfThenElse(hn::Gt(l, hn::Set(di, 7)), hi, lo);
    } else {
        return hn::GatherIndex(di, t.first_texel, l);
    }
}

// The vectors of a block of TrilinearRun: eight measured fastest here (four and sixteen slower).
constexpr int kBlock = 8;

// Where linear() at one level reads, for the lanes of one vector: the four texels' indices
// (t00, t10, t01, t11) and the weights along u and v.
struct alignas(64) LinearProbe {
    std::int32_t texel[4][kMaxSimdLanes];
    float a[kMaxSimdLanes], b[kMaxSimdLanes];
};

// linear()'s addresses at level `l` of each lane: the 2x2 texels around (u w - 1/2, v h - 1/2),
// wrapped. Every lane reads inside the level, whatever its u and v (NaN included): the wraps keep
// each index there.
HWY_INLINE void LinearAddress(const LevelTables& t, const Sampler& sm, VI l, VF u, VF v,
                              LinearProbe& out) {
    const DF df;
    const DI di;
    // The level's sizes from level 0's: each level halves, rounded down, at least 1 (texture.cpp).
    const VI w = hn::Max(hn::Set(di, t.width[0]) >> l, hn::Set(di, 1));
    const VI h = hn::Max(hn::Set(di, t.height[0]) >> l, hn::Set(di, 1));
    const VF fw = hn::ConvertTo(df, w), fh = hn::ConvertTo(df, h);
    const VI tiles_x = hn::ShiftRight<kTileShift>(hn::Add(w, hn::Set(di, kTileMask)));
    const VI first = FirstTexel(t, l);
    VF a, b;
    const auto half = hn::Set(df, 0.5f);
    VI i0 = Split(df, hn::Sub(hn::Mul(u, fw), half), a);
    VI j0 = Split(df, hn::Sub(hn::Mul(v, fh), half), b);
    const auto one = hn::Set(di, 1);
    VI i1 = Wrap(sm.wrap_s, hn::Add(i0, one), w), j1 = Wrap(sm.wrap_t, hn::Add(j0, one), h);
    i0 = Wrap(sm.wrap_s, i0, w);
    j0 = Wrap(sm.wrap_t, j0, h);
    // Texel index: first + (row of tiles * tiles_x + column of tiles) * 16, plus the place in
    // the tile (row * 4 + column).
    const auto tile_row = [&](VI j) {
        return hn::Add(first, hn::ShiftLeft<4>(hn::Mul(hn::ShiftRight<kTileShift>(j), tiles_x)));
    };
    const auto index = [&](VI row, VI i, VI j) {
        const VI tile = hn::ShiftLeft<4>(hn::ShiftRight<kTileShift>(i));
        const VI in = hn::Add(hn::ShiftLeft<kTileShift>(hn::And(j, hn::Set(di, kTileMask))),
                              hn::And(i, hn::Set(di, kTileMask)));
        return hn::Add(hn::Add(row, tile), in);
    };
    const VI row0 = tile_row(j0), row1 = tile_row(j1);
    hn::Store(index(row0, i0, j0), di, out.texel[0]);
    hn::Store(index(row0, i1, j0), di, out.texel[1]);
    hn::Store(index(row1, i0, j1), di, out.texel[2]);
    hn::Store(index(row1, i1, j1), di, out.texel[3]);
    hn::Store(a, df, out.a);
    hn::Store(b, df, out.b);
}

// linear() from its addresses: the four texels blended by two lerps along u and one along v.
HWY_INLINE void LinearFilter(const std::uint32_t* texels, const LinearProbe& p, VF out[4]) {
    const DF df;
    const DI di;
    const DU du;
    VF t00[4], t10[4], t01[4], t11[4];
    Unpack(hn::GatherIndex(du, texels, hn::Load(di, p.texel[0])), t00);
    Unpack(hn::GatherIndex(du, texels, hn::Load(di, p.texel[1])), t10);
    Unpack(hn::GatherIndex(du, texels, hn::Load(di, p.texel[2])), t01);
    Unpack(hn::GatherIndex(du, texels, hn::Load(di, p.texel[3])), t11);
    const VF a = hn::Load(df, p.a), b = hn::Load(df, p.b);
    for (int k = 0; k < 4; ++k) {
        const VF bottom = hn::Add(t00[k], hn::Mul(hn::Sub(t10[k], t00[k]), a));
        const VF top = hn::Add(t01[k], hn::Mul(hn::Sub(t11[k], t01[k]), a));
        out[k] = hn::Add(bottom, hn::Mul(hn::Sub(top, bottom), b));
    }
}

// combine() of each lane's texel t with the shaded colour cf, channel by channel, in place in cf;
// the same operations in the same order as the scalar function.
HWY_INLINE void Combine(TextureMode mode, const VF t[4], VF cf[4]) {
    const DF df;
    switch (mode) {
        case TextureMode::Off: return;
        case TextureMode::Replace:
            for (int k = 0; k < 4; ++k) cf[k] = t[k];
            return;
        case TextureMode::Blend:
            for (int k = 0; k < 3; ++k) cf[k] = hn::Mul(cf[k], t[k]);
            return;
        case TextureMode::Decal: {
            const VF keep = hn::Sub(hn::Set(df, 1.0f), t[3]);  // glm::mix(x, y, a)
            for (int k = 0; k < 3; ++k) cf[k] = hn::Add(hn::Mul(cf[k], keep), hn::Mul(t[k], t[3]));
            return;
        }
    }
}

// Counts lanes `active` reading level d1 and, where `second`, level d1 + 1: four texels each.
HWY_INLINE void CountReads(VI d1, hn::Mask<DI> active, hn::Mask<DI> second,
                           SampleCounters& counters) {
    const DI di;
    const std::uint64_t firsts = hn::CountTrue(di, active);
    const std::uint64_t seconds = hn::CountTrue(di, second);
    counters.texels += 4 * (firsts + seconds);
    const int first = hn::GetLane(d1);  // lane 0 is always active
    if (hn::AllTrue(di, hn::Or(hn::Eq(d1, hn::Set(di, first)), hn::Not(active)))) {
        // Every lane at one level, most often.
        counters.level_reads[first] += 4 * firsts;
        if (first + 1 < kMaxMipLevels) counters.level_reads[first + 1] += 4 * seconds;
        return;
    }
    const VI none = hn::Set(di, kMaxMipLevels);
    const int lo = hn::GetLane(hn::MinOfLanes(di, hn::IfThenElse(active, d1, none)));
    const int hi = hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(active, d1)));
    for (int l = lo; l <= hi; ++l) {
        const auto at = hn::Eq(d1, hn::Set(di, l));
        counters.level_reads[l] += 4 * hn::CountTrue(di, hn::And(at, active));
        if (l + 1 < kMaxMipLevels)
            counters.level_reads[l + 1] += 4 * hn::CountTrue(di, hn::And(at, second));
    }
}

// p[0 .. m) in the first m lanes, zero in the rest. A short vector goes through the stack: the
// run's end may be its array's, and a masked load may read a whole vector (and on some targets
// needs it aligned).
HWY_INLINE VF LoadFirst(const float* p, int m) {
    const DF df;
    if (m == static_cast<int>(hn::Lanes(df))) return hn::LoadU(df, p);
    HWY_ALIGN float part[kMaxSimdLanes] = {};
    std::copy_n(p, m, part);
    return hn::Load(df, part);
}

// trilinear() for footprints f[0 .. n), each texel combined by `mode` with colour[j], into
// colour[j]; counting the texels read. In blocks of vectors: first every vector's addresses, then
// every vector's texels, so that a gather waits on a load, not on the arithmetic that made its
// address.
void TrilinearRun(const Texture::Storage& s, const Sampler& sm, const Footprints& f, int n,
                  TextureMode mode, glm::vec4* colour, SampleCounters& counters) {
    const DF df;
    const DI di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const LevelTables& t = s.tables;
    const auto* texel_base = reinterpret_cast<const std::uint32_t*>(s.tiles.data());
    const int last = s.levels - 1;
    LinearProbe probe[kBlock][2];
    HWY_ALIGN float level_weight[kBlock][kMaxSimdLanes];
    bool two[kBlock];
    HWY_ALIGN float part[4 * kMaxSimdLanes];
    for (int b0 = 0; b0 < n; b0 += kBlock * lanes) {
        const int vectors = std::min(kBlock, (n - b0 + lanes - 1) / lanes);
        for (int k = 0; k < vectors; ++k) {
            const int j0 = b0 + k * lanes;
            const int m = n - j0 < lanes ? n - j0 : lanes;
            const auto active = hn::FirstN(di, static_cast<std::size_t>(m));
            const VF u = LoadFirst(f.u + j0, m), v = LoadFirst(f.v + j0, m),
                     lambda = LoadFirst(f.lambda + j0, m);
            // Level d1 and the weight f of level d1 + 1: magnified (lambda <= 0, or NaN) level 0
            // alone, past the last level the last alone, else floor(lambda) and its fraction.
            const auto mag = hn::Not(hn::Gt(lambda, hn::Zero(df)));
            const auto top = hn::Ge(lambda, hn::Set(df, static_cast<float>(last)));
            VF frac;
            const VI fl = Split(df, lambda, frac);
            const auto alone = hn::Or(mag, top);
            const VI d1 =
                hn::IfThenElse(hn::RebindMask(di, mag), hn::Zero(di),
                               hn::IfThenElse(hn::RebindMask(di, top), hn::Set(di, last), fl));
            const VF fw = hn::IfThenElse(alone, hn::Zero(df), frac);
            const auto second = hn::And(active, hn::RebindMask(di, hn::Ne(fw, hn::Zero(df))));
            LinearAddress(t, sm, d1, u, v, probe[k][0]);
            two[k] = !hn::AllFalse(di, second);  // some lane between two levels
            if (two[k]) {
                const VI d2 = hn::Min(hn::Add(d1, hn::Set(di, 1)), hn::Set(di, last));
                LinearAddress(t, sm, d2, u, v, probe[k][1]);
            }
            hn::Store(fw, df, level_weight[k]);
            CountReads(d1, active, second, counters);
        }
        if (mode == TextureMode::Off) continue;
        for (int k = 0; k < vectors; ++k) {
            const int j0 = b0 + k * lanes;
            const int m = n - j0 < lanes ? n - j0 : lanes;
            VF t1[4], c[4];
            LinearFilter(texel_base, probe[k][0], t1);
            const auto scale = hn::Set(df, 255.0f);
            if (!two[k]) {
                for (int ch = 0; ch < 4; ++ch) c[ch] = hn::Div(t1[ch], scale);
            } else {
                VF t2[4];
                LinearFilter(texel_base, probe[k][1], t2);
                const VF fw = hn::Load(df, level_weight[k]);
                const auto blend = hn::Ne(fw, hn::Zero(df));
                const VF one_minus = hn::Sub(hn::Set(df, 1.0f), fw);
                for (int ch = 0; ch < 4; ++ch) {
                    const VF mixed = hn::Add(hn::Mul(t1[ch], one_minus), hn::Mul(t2[ch], fw));
                    c[ch] = hn::Div(hn::IfThenElse(blend, mixed, t1[ch]), scale);
                }
            }
            // The shaded colours, combined in lanes; a short last vector through `part`, since
            // a whole vector's load or store would pass the run's end.
            float* at = m == lanes ? &colour[j0].x : part;
            if (m < lanes) std::copy_n(&colour[j0].x, 4 * m, part);
            VF cf[4];
            if (mode != TextureMode::Replace)
                hn::LoadInterleaved4(df, at, cf[0], cf[1], cf[2], cf[3]);
            Combine(mode, c, cf);
            hn::StoreInterleaved4(cf[0], cf[1], cf[2], cf[3], df, at);
            if (m < lanes) std::copy_n(part, 4 * m, &colour[j0].x);
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_TEXTURE_SAMPLE_INL_H_
