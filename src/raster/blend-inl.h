// Alpha blending (section 4.8): the vector kernels of the resolve, compiled once per SIMD target
// (tessera/simd.h). Classify: a pixel's samples are lanes, their IDs compared with the first's,
// their depths' minimum. A minimum of lanes can differ from classify_pixel's running minimum only
// in which of +0 and -0 it keeps, or around NaN; a pixel with either among its depths is left to
// classify_pixel, so every target gives its bits. Composite of the pixels without fragments: a
// sample's RGBA are four lanes, the samples added one after another in sample order as
// composite_pixel adds them, so the sums round as its do.
#if defined(TESSERA_RASTER_BLEND_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_BLEND_INL_H_
#undef TESSERA_RASTER_BLEND_INL_H_
#else
#define TESSERA_RASTER_BLEND_INL_H_
#endif

#include <cstdint>

#include <hwy/highway.h>

#include "raster/blend.h"
#include "raster/fragment.h"
#include "raster/surface.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <int N>
void ClassifyRows(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                  float* depth_out) {
    const hn::CappedTag<float, N> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const ChunkRect& r = dc.rect;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const std::uint32_t* sid = dc.id + pixel * N;
            const float* sdepth = dc.depth + pixel * N;
            const auto first = hn::Set(du, sid[0]);
            auto same = hn::Eq(hn::LoadU(du, sid), first);
            auto nearest = hn::LoadU(df, sdepth);
            // +0 and -0 both equal 0.
            auto special = hn::Or(hn::IsNaN(nearest), hn::Eq(nearest, hn::Zero(df)));
            for (int s = lanes; s < N; s += lanes) {
                same = hn::And(same, hn::Eq(hn::LoadU(du, sid + s), first));
                const auto d = hn::LoadU(df, sdepth + s);
                special = hn::Or(special, hn::Or(hn::IsNaN(d), hn::Eq(d, hn::Zero(df))));
                nearest = hn::Min(nearest, d);
            }
            if (!hn::AllFalse(df, special)) {
                classify_pixel(sid, sdepth, N, surface[pixel], depth_out[pixel]);
                continue;
            }
            surface[pixel] = hn::AllTrue(du, same) ? sid[0] : kMixedSurface;
            depth_out[pixel] = hn::GetLane(hn::MinOfLanes(df, nearest));
        }
    }
}

// glm::clamp(v, 0, 1) as glm computes it, (v < 0 ? 0 : v), then (1 < v ? 1 : v): NaN and -0 pass
// through, where a vector Max or Min may give 0 for either.
template <class D, class V>
HWY_INLINE V Clamp01(D d, V v) {
    v = hn::IfThenElse(hn::Lt(v, hn::Zero(d)), hn::Zero(d), v);
    return hn::IfThenElse(hn::Lt(hn::Set(d, 1.0f), v), hn::Set(d, 1.0f), v);
}

#if HWY_TARGET != HWY_SCALAR  // the composite kernel's lanes are a pixel's four channels
// One sample as composite_pixel resolves it with no fragment in front: 0 + its colour (which
// makes -0 +0, as there), opaque, or (kLayer) transparent where the sample's opacity is 0.
template <bool kLayer, class D, class M>
HWY_INLINE hn::Vec<D> OpaqueSample(D d, M rgb, const glm::vec4& sample) {
    const auto c = hn::LoadU(d, &sample.x);
    const auto one = hn::Set(d, 1.0f);
    return hn::IfThenElse(rgb, hn::Add(hn::Zero(d), c),
                          kLayer ? hn::IfThenZeroElse(hn::Eq(c, hn::Zero(d)), one) : one);
}

// A mixed pixel without fragments: the first sample itself where every sample equals it (NaN
// equals nothing), else the samples' sum, from 0 in sample order, over N; clamped. Sample s
// shows colour[entry[s]].
template <bool kLayer, int N, class D, class M>
HWY_INLINE hn::Vec<D> MixedPixel(D d, M rgb, const glm::vec4* colour, const std::uint8_t* entry) {
    const auto first = OpaqueSample<kLayer>(d, rgb, colour[entry[0]]);
    const auto second = OpaqueSample<kLayer>(d, rgb, colour[entry[1]]);
    auto sum = hn::Add(hn::Add(hn::Zero(d), first), second);
    auto same = hn::Eq(second, first);
    for (int s = 2; s < N; ++s) {
        const auto v = OpaqueSample<kLayer>(d, rgb, colour[entry[s]]);
        sum = hn::Add(sum, v);
        same = hn::And(same, hn::Eq(v, first));
    }
    if (hn::AllTrue(d, same)) return Clamp01(d, first);
    return Clamp01(d, hn::Div(sum, hn::Set(d, static_cast<float>(N))));
}

// Every pixel of the region without fragments; those with some (kFragments: the pool holds any)
// are left as they are.
template <bool kLayer, int N, bool kFragments>
void CompositeOpaqueRows(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                         const std::uint32_t* surface, const glm::vec4* colour,
                         const MixedColours& mixed, const glm::vec4& background, glm::vec4* out) {
    const hn::FixedTag<float, 4> d;
    const auto rgb = hn::Lt(hn::Iota(d, 0.0f), hn::Set(d, 3.0f));
    const auto one = hn::Set(d, 1.0f);
    const auto back = hn::LoadU(d, &background.x);
    // Locals: the stores below may alias anything, which would reload members at every pixel.
    const int w = dc.rect.w, xa = region.x0 - dc.rect.x0, xb = xa + region.w;
    const int ya = region.y0 - dc.rect.y0, yb = ya + region.h;
    for (int y = ya; y < yb; ++y) {
        for (int pixel = y * w + xa; pixel < y * w + xb; ++pixel) {
            if (kFragments && pool.count(pixel) != 0) continue;
            const std::uint32_t id = surface[pixel];
            float* o = &out[pixel].x;
            if (id == kMixedSurface)
                hn::StoreU(MixedPixel<kLayer, N>(d, rgb, mixed.colour + mixed.slot[pixel] * N,
                                                 mixed.entry + mixed.slot[pixel] * N),
                           d, o);
            else if (id == kNoPrimitive)
                hn::StoreU(back, d, o);
            else
                hn::StoreU(Clamp01(d, hn::IfThenElse(rgb, hn::LoadU(d, &colour[pixel].x), one)), d,
                           o);
        }
    }
}

// A pool without fragments (every anti-aliased chunk without transparency) has no count to read.
template <bool kLayer, int N>
void CompositeOpaqueChunk(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                          const std::uint32_t* surface, const glm::vec4* colour,
                          const MixedColours& mixed, const glm::vec4& background, glm::vec4* out) {
    if (pool.used() == 0)
        return CompositeOpaqueRows<kLayer, N, false>(dc, region, pool, surface, colour, mixed,
                                                     background, out);
    CompositeOpaqueRows<kLayer, N, true>(dc, region, pool, surface, colour, mixed, background, out);
}
#endif

// One sample a pixel: composite_centre for a vector of pixels at once, a pixel a lane. Each
// pixel's fragments are taken down its list into layers (layer k: every lane's k-th fragment),
// sorted by depth in lanes and composited front to back with composite_centre's operations in its
// order. Where two of a pixel's fragments share a depth (composite_centre orders them by colour)
// or one is NaN, the pixel is left for the scalar code: its bit in `redo` is set and its output is
// not written.

// A vector of pixels' fragments, layer by layer: depth and straight RGBA.
template <class DF>
struct CentreLayers {
    hn::Vec<DF> depth[kMaxFragmentsPerPixel], r[kMaxFragmentsPerPixel], g[kMaxFragmentsPerPixel],
        b[kMaxFragmentsPerPixel], a[kMaxFragmentsPerPixel];
};

// Layers 0 .. layers-1 of the pixels whose lists start at `head` and hold `count` fragments. A
// layer that is one primitive's consecutive records for consecutive pixels (the common case: the
// depth check appends a primitive's row of fragments in order) is loaded; any other is gathered.
// Lanes past a pixel's count are never read.
template <class DF, class VI>
HWY_INLINE void TakeLayers(DF df, const FragmentPool& pool, VI head, VI count, int layers,
                           CentreLayers<DF>& l) {
    const hn::RebindToSigned<DF> di;
    const auto lane = hn::Iota(di, 0);
    const float* const words = reinterpret_cast<const float*>(&pool.at(0));
    const std::int32_t* const ints = reinterpret_cast<const std::int32_t*>(&pool.at(0));
    const float* const colours = &pool.colour(0).x;
    auto f = head;
    for (int k = 0; k < layers; ++k) {
        const auto in_layer = hn::Gt(count, hn::Set(di, k));
        const std::int32_t first = hn::GetLane(f);
        if (hn::GetLane(count) > k &&
            hn::AllTrue(di,
                        hn::Or(hn::Not(in_layer), hn::Eq(f, hn::Add(hn::Set(di, first), lane))))) {
            hn::Vec<DF> prim, next, mask_pixel;
            hn::LoadInterleaved4(df, words + 4 * first, prim, next, l.depth[k], mask_pixel);
            hn::LoadInterleaved4(df, colours + 4 * first, l.r[k], l.g[k], l.b[k], l.a[k]);
            f = hn::BitCast(di, next);
            continue;
        }
        const auto word = hn::ShiftLeft<2>(hn::IfThenElseZero(in_layer, f));
        l.depth[k] = hn::GatherIndex(df, words + 2, word);
        l.r[k] = hn::GatherIndex(df, colours, word);
        l.g[k] = hn::GatherIndex(df, colours + 1, word);
        l.b[k] = hn::GatherIndex(df, colours + 2, word);
        l.a[k] = hn::GatherIndex(df, colours + 3, word);
        if (k + 1 < layers) f = hn::GatherIndex(di, ints + 1, word);
    }
}

// The layers in depth order, each lane's own: an insertion network (every adjacent pair's strict
// compare and exchange), which orders distinct depths as composite_centre's insertion does.
// Returns the lanes that the scalar code must take instead: two equal depths (+0 and -0 among
// them; neighbours once sorted) or a NaN.
template <class DF, class VI>
HWY_INLINE hn::Mask<DF> SortLayers(DF df, VI count, int layers, CentreLayers<DF>& l) {
    const hn::RebindToSigned<DF> di;
    const auto in_layer = [&](int k) { return hn::RebindMask(df, hn::Gt(count, hn::Set(di, k))); };
    for (int i = 1; i < layers; ++i) {
        for (int j = i; j > 0; --j) {
            const auto swap = hn::And(in_layer(j), hn::Lt(l.depth[j], l.depth[j - 1]));
            if (hn::AllFalse(df, swap)) continue;
            const auto exchange = [&](hn::Vec<DF>* v) {
                const auto lower = hn::IfThenElse(swap, v[j], v[j - 1]);
                v[j] = hn::IfThenElse(swap, v[j - 1], v[j]);
                v[j - 1] = lower;
            };
            exchange(l.depth), exchange(l.r), exchange(l.g), exchange(l.b), exchange(l.a);
        }
    }
    auto odd = hn::And(in_layer(0), hn::IsNaN(l.depth[0]));
    for (int k = 1; k < layers; ++k)
        odd = hn::Or(odd, hn::And(in_layer(k), hn::Or(hn::IsNaN(l.depth[k]),
                                                      hn::Eq(l.depth[k], l.depth[k - 1]))));
    return odd;
}

// composite_centre's front-to-back sum over the sorted layers, then over the opaque colour o:
// clamped RGBA into c.
template <bool kLayer, class DF, class VI>
HWY_INLINE void FrontToBack(DF df, VI count, int layers, const CentreLayers<DF>& l,
                            const hn::Vec<DF> o[4], hn::Vec<DF> c[4]) {
    const hn::RebindToSigned<DF> di;
    const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    auto r = zero, g = zero, b = zero, a = zero;
    for (int k = 0; k < layers; ++k) {
        const auto take =
            hn::And(hn::RebindMask(df, hn::Gt(count, hn::Set(di, k))), hn::Lt(a, one));
        // (1 - a) * alpha, then times each channel, as composite_centre groups them.
        const auto t = hn::Mul(hn::Sub(one, a), l.a[k]);
        r = hn::IfThenElse(take, hn::Add(r, hn::Mul(t, l.r[k])), r);
        g = hn::IfThenElse(take, hn::Add(g, hn::Mul(t, l.g[k])), g);
        b = hn::IfThenElse(take, hn::Add(b, hn::Mul(t, l.b[k])), b);
        a = hn::IfThenElse(take, hn::Add(a, t), a);
    }
    const auto rest = hn::Sub(one, a);
    c[0] = Clamp01(df, hn::Add(r, hn::Mul(rest, o[0])));
    c[1] = Clamp01(df, hn::Add(g, hn::Mul(rest, o[1])));
    c[2] = Clamp01(df, hn::Add(b, hn::Mul(rest, o[2])));
    c[3] = Clamp01(df, kLayer ? hn::IfThenElse(hn::Eq(o[3], zero), a, one) : one);
}

template <bool kLayer>
void CompositeCentreRows(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                         const std::uint32_t* surface, const glm::vec4* colour,
                         const glm::vec4& background, glm::vec4* out, std::uint64_t* redo) {
    using DF = hn::ScalableTag<float>;
    const DF df;
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const hn::Rebind<std::uint16_t, decltype(di)> d16;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const auto one = hn::Set(df, 1.0f);
    const hn::Vec<decltype(df)> back[4] = {hn::Set(df, background.r), hn::Set(df, background.g),
                                           hn::Set(df, background.b), hn::Set(df, background.a)};
    const bool any_fragments = pool.used() > 0;
    // A group's inputs and outputs pass through here where it is shorter than a vector (the
    // chunk's colour and surface arrays are not padded).
    HWY_ALIGN float in[4 * kMaxSimdLanes], result[4 * kMaxSimdLanes];
    HWY_ALIGN std::uint32_t ids[kMaxSimdLanes];
    CentreLayers<DF> layers;
    const int w = dc.rect.w, xa = region.x0 - dc.rect.x0, xb = xa + region.w;
    for (int y = region.y0 - dc.rect.y0; y < region.y0 - dc.rect.y0 + region.h; ++y) {
        for (int x = xa; x < xb; x += lanes) {
            const int pixel = y * w + x;
            const int n = std::min(lanes, xb - x);
            const bool whole = n == lanes;
            if (!whole) {
                std::copy_n(&colour[pixel].x, 4 * n, in);
                std::copy_n(surface + pixel, n, ids);
            }
            hn::Vec<decltype(df)> o[4];
            hn::LoadInterleaved4(df, whole ? &colour[pixel].x : in, o[0], o[1], o[2], o[3]);
            const auto id = hn::LoadU(du, whole ? surface + pixel : ids);
            auto count = hn::Zero(di);
            if (any_fragments)
                count =
                    hn::IfThenElseZero(hn::FirstN(di, static_cast<std::size_t>(n)),
                                       hn::PromoteTo(di, hn::LoadU(d16, pool.counts() + pixel)));
            const int deepest = any_fragments ? hn::GetLane(hn::MaxOfLanes(di, count)) : 0;
            // No fragment: the surface's colour, opaque, or the background.
            const auto none = hn::RebindMask(df, hn::Eq(id, hn::Set(du, kNoPrimitive)));
            hn::Vec<decltype(df)> c[4];
            for (int k = 0; k < 3; ++k) c[k] = hn::IfThenElse(none, back[k], Clamp01(df, o[k]));
            c[3] = hn::IfThenElse(none, back[3], one);
            hn::Mask<decltype(df)> left = hn::FirstN(df, 0);
            if (deepest > 0) {
                TakeLayers(df, pool, hn::BitCast(di, hn::LoadU(du, pool.heads() + pixel)), count,
                           deepest, layers);
                left = SortLayers(df, count, deepest, layers);
                hn::Vec<decltype(df)> blended[4];
                FrontToBack<kLayer>(df, count, deepest, layers, o, blended);
                const auto some = hn::RebindMask(df, hn::Gt(count, hn::Zero(di)));
                for (int k = 0; k < 4; ++k) c[k] = hn::IfThenElse(some, blended[k], c[k]);
            }
            const bool all_done = hn::AllFalse(df, left);
            if (whole && all_done) {
                hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, &out[pixel].x);
                continue;
            }
            hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, result);
            std::uint64_t left_bits = 0;
            if (!all_done) hn::StoreMaskBits(df, left, reinterpret_cast<std::uint8_t*>(&left_bits));
            for (int i = 0; i < n; ++i) {
                if (left_bits >> i & 1) {
                    redo[(pixel + i) / 64] |= std::uint64_t{1} << ((pixel + i) % 64);
                    continue;
                }
                std::copy_n(result + 4 * i, 4, &out[pixel + i].x);
            }
        }
    }
}

// False where the target's vectors are wider than the pool's padding: composite then runs its
// reference alone.
bool CompositeCentre(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                     const std::uint32_t* surface, const glm::vec4* colour,
                     const glm::vec4& background, glm::vec4* out, std::uint64_t* redo) {
    if (hn::Lanes(hn::ScalableTag<float>()) > static_cast<std::size_t>(kMaxSimdLanes)) return false;
    (background.a == 0.0f
         ? CompositeCentreRows<true>
         : CompositeCentreRows<false>)(dc, region, pool, surface, colour, background, out, redo);
    return true;
}

// False where the kernel has no lanes for the sample count or the target (one sample a pixel has
// no mixed pixel; the scalar target has no four lanes): composite then runs its reference alone.
bool CompositeOpaque(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                     const std::uint32_t* surface, const glm::vec4* colour,
                     const MixedColours& mixed, const glm::vec4& background, glm::vec4* out) {
#if HWY_TARGET == HWY_SCALAR
    (void)dc, (void)region, (void)pool, (void)surface, (void)colour, (void)mixed, (void)background,
        (void)out;
    return false;
#else
    const bool layer = background.a == 0.0f;
    switch (dc.samples) {
        case 8:
            (layer ? CompositeOpaqueChunk<true, 8>
                   : CompositeOpaqueChunk<false, 8>)(dc, region, pool, surface, colour, mixed,
                                                     background, out);
            return true;
        case 16:
            (layer ? CompositeOpaqueChunk<true, 16>
                   : CompositeOpaqueChunk<false, 16>)(dc, region, pool, surface, colour, mixed,
                                                      background, out);
            return true;
        default: return false;
    }
#endif
}

// False for a sample count the kernel has no lanes for; classify_pixels then runs the reference.
bool ClassifyPixels(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                    float* depth_out) {
    switch (dc.samples) {
        case 8: ClassifyRows<8>(dc, region, surface, depth_out); return true;
        case 16: ClassifyRows<16>(dc, region, surface, depth_out); return true;
        default: return false;
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_BLEND_INL_H_
