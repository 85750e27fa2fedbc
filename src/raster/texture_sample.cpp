// Texture sampling, the inner loop of texture mapping (section 4.7): texture, sampler, (u, v) and
// lambda -> filtered RGBA. OpenGL's formulas (4.6 core, section 8.14): level selection, the
// bilinear footprint i0 = floor(u w - 1/2), and wrap modes applied per texel index.
#include "raster/texture_sample.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/texture_sample.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/texture_sample-inl.h"

#if HWY_ONCE
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/texture_storage.h"

namespace tessera {
namespace {

using Storage = Texture::Storage;

// Texel coordinates are clamped to +-2^30 before the conversion to int: far beyond any texture
// (a float has no fraction left there), and floor(x) + 1 still fits an int. NaN goes to -2^30.
constexpr float kMaxCoord = 1073741824.0f;

// floor(x) for |x| <= 2^30 by truncation: std::floor is a library call on baseline x86-64.
inline int floor_int(float x) {
    const int i = static_cast<int>(x);
    return x < static_cast<float>(i) ? i - 1 : i;
}

// x split into floor(x) as an int and the fraction in [0, 1).
inline int split(float x, float& frac) {
    if (!(x > -kMaxCoord)) x = -kMaxCoord;
    if (x > kMaxCoord) x = kMaxCoord;
    const int i = floor_int(x);
    frac = x - static_cast<float>(i);
    return i;
}

// R, G, B, A as one vector of four floats (GCC's and Clang's vector extension: SSE2 on x86-64,
// NEON on ARM), so that a texel is unpacked and filtered in a few instructions. Each lane is IEEE
// single precision, as scalar code is: the same bits.
using Lanes = float __attribute__((vector_size(16)));
using Bytes = std::uint8_t __attribute__((vector_size(4)));

// RGBA in byte units (0..255); the caller divides by 255 once at the end.
inline Lanes unpack(std::uint32_t t) {
    Bytes b;
    std::memcpy(&b, &t, sizeof b);  // R in the low byte
    return __builtin_convertvector(b, Lanes);
}

inline glm::vec4 to_vec4(Lanes v) { return {v[0], v[1], v[2], v[3]}; }

inline void count(SampleCounters& c, int level, std::uint64_t texels) {
    c.texels += texels;
    c.level_reads[level] += texels;
}

// Where the texels come from: an uncompressed texture's tiles, read in place, or a compressed
// texture's blocks through the chunk's decoded-block cache. The filters are the same code for
// both, so a compressed texture is filtered exactly as its decoded texels would be.
struct Tiles {
    const Storage& s;
    static constexpr bool kCompressed = false;
    std::uint32_t fetch(int l, int x, int y) const { return s.fetch(l, x, y); }
};

struct Blocks {
    const Storage& s;
    DecodedBlockCache& cache;
    static constexpr bool kCompressed = true;
    std::uint32_t fetch(int l, int x, int y) const {
        int slot = 0;
        const std::size_t b = s.block_index(l, x, y, slot);
        return cache.get(s, b).texel[slot];
    }
};

inline void count(SampleCounters& c, int level, std::uint64_t texels, bool compressed) {
    count(c, level, texels);
    if (compressed) c.compressed_texels += texels;
}

// GL_NEAREST in level l: the texel containing (u w, v h).
template <typename Source>
Lanes nearest(const Source& src, const Sampler& sm, int l, float u, float v, SampleCounters& c) {
    const Storage::Level& lv = src.s.level[l];
    float fu, fv;
    int i = split(u * lv.fwidth, fu), j = split(v * lv.fheight, fv);
    if (static_cast<unsigned>(i) >= static_cast<unsigned>(lv.width))
        i = wrap(sm.wrap_s, i, lv.width);
    if (static_cast<unsigned>(j) >= static_cast<unsigned>(lv.height))
        j = wrap(sm.wrap_t, j, lv.height);
    count(c, l, 1, Source::kCompressed);
    return unpack(src.fetch(l, i, j));
}

// GL_LINEAR in level l: the 2x2 texels around (u w - 1/2, v h - 1/2), each index wrapped.
template <typename Source>
inline Lanes linear(const Source& src, const Sampler& sm, int l, float u, float v,
                    SampleCounters& c) {
    const Storage& s = src.s;
    const Storage::Level& lv = s.level[l];
    float a, b;
    int i0 = split(u * lv.fwidth - 0.5f, a);
    int j0 = split(v * lv.fheight - 0.5f, b);
    int i1 = i0 + 1, j1 = j0 + 1;
    // Inside the level no index needs wrapping, whatever the mode: the common case.
    if (i0 < 0 || i1 >= lv.width) {
        i1 = wrap(sm.wrap_s, i1, lv.width);
        i0 = wrap(sm.wrap_s, i0, lv.width);
    }
    if (j0 < 0 || j1 >= lv.height) {
        j1 = wrap(sm.wrap_t, j1, lv.height);
        j0 = wrap(sm.wrap_t, j0, lv.height);
    }
    count(c, l, 4, Source::kCompressed);
    Lanes t00, t10, t01, t11;
    if constexpr (Source::kCompressed) {
        t00 = unpack(src.fetch(l, i0, j0));
        t10 = unpack(src.fetch(l, i1, j0));
        t01 = unpack(src.fetch(l, i0, j1));
        t11 = unpack(src.fetch(l, i1, j1));
    } else {
        // The four texels' rows of tiles and places in them, computed once for both rows and
        // columns.
        const TexelTile* row0 =
            &s.tiles[lv.first_tile + static_cast<std::size_t>(j0 >> kTileShift) * lv.tiles_x];
        const TexelTile* row1 =
            &s.tiles[lv.first_tile + static_cast<std::size_t>(j1 >> kTileShift) * lv.tiles_x];
        const int c0 = i0 >> kTileShift, c1 = i1 >> kTileShift;
        const int in0 = i0 & kTileMask, in1 = i1 & kTileMask;
        const int r0 = (j0 & kTileMask) * kTileSide, r1 = (j1 & kTileMask) * kTileSide;
        t00 = unpack(row0[c0].texel[r0 + in0]);
        t10 = unpack(row0[c1].texel[r0 + in1]);
        t01 = unpack(row1[c0].texel[r1 + in0]);
        t11 = unpack(row1[c1].texel[r1 + in1]);
    }
    // (1-a)(1-b) t00 + a(1-b) t10 + (1-a)b t01 + ab t11, as two lerps: equal texels give exactly
    // themselves back, whatever a and b.
    const Lanes bottom = t00 + (t10 - t00) * a;
    const Lanes top = t01 + (t11 - t01) * a;
    return bottom + (top - bottom) * b;
}

// GL_LINEAR_MIPMAP_LINEAR (magnified: GL_LINEAR in level 0). A level whose weight is zero is not
// read.
template <typename Source>
inline Lanes trilinear(const Source& src, const Sampler& sm, float u, float v, float lambda,
                       SampleCounters& c) {
    const int last = src.s.levels - 1;
    if (!(lambda > 0.0f)) return linear(src, sm, 0, u, v, c);
    if (lambda >= static_cast<float>(last)) return linear(src, sm, last, u, v, c);
    const int d = floor_int(lambda);  // 0 <= lambda < last here
    const float f = lambda - static_cast<float>(d);
    const Lanes t1 = linear(src, sm, d, u, v, c);
    if (f == 0.0f) return t1;
    const Lanes t2 = linear(src, sm, d + 1, u, v, c);
    return t1 * (1.0f - f) + t2 * f;
}

// fn(source) with the texture's texel source.
template <typename Fn>
inline auto with_source(const Storage& s, SampleCounters& c, Fn&& fn) {
    if (s.format == TextureFormat::RGBA8) return fn(Tiles{s});
    return fn(Blocks{s, c.blocks});
}

Lanes filter(const Storage& s, const Sampler& sampler, float u, float v, float lambda,
             SampleCounters& counters) {
    return with_source(s, counters, [&](const auto& src) {
        switch (sampler.filter) {
            case TextureFilter::Nearest:
            case TextureFilter::Bilinear: {
                // The nearest level: d = ceil(lambda + 1/2) - 1, 0 when magnified, at most the
                // last.
                int d = 0;
                if (lambda > 0.0f) {
                    const float l = std::min(lambda, static_cast<float>(s.levels - 1));
                    d = std::min(-floor_int(-(l + 0.5f)) - 1, s.levels - 1);  // ceil = -floor(-x)
                }
                return sampler.filter == TextureFilter::Nearest
                           ? nearest(src, sampler, d, u, v, counters)
                           : linear(src, sampler, d, u, v, counters);
            }
            case TextureFilter::Trilinear:
            case TextureFilter::Anisotropic:  // one probe: sample_anisotropic takes more
            default: return trilinear(src, sampler, u, v, lambda, counters);
        }
    });
}

}  // namespace

glm::vec4 sample(const Texture& texture, const Sampler& sampler, float u, float v, float lambda,
                 SampleCounters& counters) {
    return to_vec4(filter(texture.storage(), sampler, u, v, lambda, counters) / 255.0f);
}

HWY_EXPORT(TrilinearRun);

void sample_run(const Texture& texture, const Sampler& sampler, const Footprints& f, int n,
                TextureMode mode, glm::vec4* colour, SampleCounters& counters) {
    const bool anisotropic = sampler.filter == TextureFilter::Anisotropic;
    const auto one_probe = [&] {
        int most = 1;
        for (int j = 0; j < n; ++j) most = std::max(most, f.taps[j]);
        return most <= 1;
    };
    if (sampler.filter == TextureFilter::Trilinear || (anisotropic && one_probe())) {
        const Storage& s = texture.storage();
        // The common case: trilinear (or its magnified bilinear) per pixel, in vector code where
        // the wraps are masks (sides that are powers of two); else inlined here.
        const auto pow2 = [](int x) { return (x & (x - 1)) == 0; };
        if (pow2(texture.width()) && pow2(texture.height()) && s.format == TextureFormat::RGBA8) {
            HWY_DYNAMIC_DISPATCH(TrilinearRun)(s, sampler, f, n, mode, colour, counters);
            return;
        }
        with_source(s, counters, [&](const auto& src) {
            for (int j = 0; j < n; ++j) {
                const Lanes t = trilinear(src, sampler, f.u[j], f.v[j], f.lambda[j], counters);
                colour[j] = combine(mode, colour[j], to_vec4(t / 255.0f));
            }
        });
        return;
    }
    for (int j = 0; j < n; ++j) {
        const glm::vec4 t =
            anisotropic && f.taps[j] > 1
                ? sample_anisotropic(texture, sampler, f.u[j], f.v[j], f.lambda[j],
                                     {f.axis_u[j], f.axis_v[j]}, f.taps[j], counters)
                : sample(texture, sampler, f.u[j], f.v[j], f.lambda[j], counters);
        colour[j] = combine(mode, colour[j], t);
    }
}

glm::vec4 sample_anisotropic(const Texture& texture, const Sampler& sampler, float u, float v,
                             float lambda, glm::vec2 axis, int taps, SampleCounters& counters) {
    return with_source(texture.storage(), counters, [&](const auto& src) {
        if (taps <= 1) return to_vec4(trilinear(src, sampler, u, v, lambda, counters) / 255.0f);
        taps = std::min(taps, 16);
        // Probe k at offset (k + 1/2) / taps - 1/2 of the axis: evenly spread over the
        // one-pixel-long axis, symmetric about (u, v).
        Lanes sum = {0.0f, 0.0f, 0.0f, 0.0f};
        const float step = 1.0f / static_cast<float>(taps);
        for (int k = 0; k < taps; ++k) {
            const float t = (static_cast<float>(k) + 0.5f) * step - 0.5f;
            sum += trilinear(src, sampler, u + axis.x * t, v + axis.y * t, lambda, counters);
        }
        return to_vec4(sum / (static_cast<float>(taps) * 255.0f));
    });
}

}  // namespace tessera
#endif  // HWY_ONCE
