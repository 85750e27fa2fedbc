// Golden model, texture mapping (section 4.7), in two halves an HDL design would pipeline apart:
// addressing (level selection as OpenGL's, the nearest texel or the bilinear 2x2 with 8-bit
// weights, wrap modes; per probe of the anisotropic filter) and filtering (bilinear as two lerps,
// the level blend, the probes' mean, the texture environment), all in integers.
#include <algorithm>

#include "golden/fixed_stages.h"
#include "raster/texture_sample.h"

namespace tessera::golden {
namespace {

// Texel coordinates are clamped to +-2^30 texels as the float sampler clamps them.
constexpr std::int64_t kMaxTexel = std::int64_t{1} << (30 + kUvBits);

int level_side(int side, int level) { return std::max(1, side >> level); }

// Level `l`'s texels at u (one axis): nearest = floor(u size), bilinear = the pair around
// u size - 1/2 with the weight toward the second in 1/256.
void axis(std::int64_t u, int size, TextureWrap wrap_mode, bool linear, std::int32_t& i0,
          std::int32_t& i1, std::int32_t& w) {
    const std::int64_t t = std::clamp(u * size, -kMaxTexel, kMaxTexel);  // 2^-24 texels
    if (!linear) {
        i0 = i1 = wrap(wrap_mode, static_cast<int>(t >> kUvBits), size);
        w = 0;
        return;
    }
    const std::int64_t s = round_shift(t, kUvBits - kSubtexelBits) - (1 << (kSubtexelBits - 1));
    const int i = static_cast<int>(s >> kSubtexelBits);
    i0 = wrap(wrap_mode, i, size);
    i1 = wrap(wrap_mode, i + 1, size);
    w = static_cast<std::int32_t>(s & ((1 << kSubtexelBits) - 1));
}

void address_level(const FixedTexture& t, const FixedFootprint& f, bool linear, int k, int level,
                   TexelAddress& a) {
    a.level[k] = level;
    axis(f.u, level_side(t.width, level), static_cast<TextureWrap>(t.wrap_s), linear, a.x0[k],
         a.x1[k], a.wx[k]);
    axis(f.v, level_side(t.height, level), static_cast<TextureWrap>(t.wrap_t), linear, a.y0[k],
         a.y1[k], a.wy[k]);
}

// a + (b - a) w / 256, the lerp of the float sampler, in units 256 times finer than a and b.
std::int64_t lerp8(std::int64_t a, std::int64_t b, std::int64_t w) {
    return (a << kSubtexelBits) + (b - a) * w;
}

}  // namespace

TexelAddress fixed_texel_address(const FixedTexture& t, const FixedFootprint& probes, int probe) {
    // Probe k of N at (k + 1/2) / N - 1/2 of the axis (one pixel long), about (u, v), as the
    // float sampler spreads them; each probe trilinear.
    FixedFootprint f = probes;
    if (f.taps > 1) {
        const std::int64_t k = 2 * probe + 1 - f.taps, n = 2 * std::int64_t{f.taps};
        f.u += div_round(Int128{f.axis_u} * k, n);
        f.v += div_round(Int128{f.axis_v} * k, n);
    }
    TexelAddress a;
    const int last = t.levels - 1;
    const std::int64_t one = std::int64_t{1} << kLodBits;
    auto filter = static_cast<TextureFilter>(t.filter);
    if (filter == TextureFilter::Anisotropic) filter = TextureFilter::Trilinear;
    if (filter != TextureFilter::Trilinear) {
        // The nearest level: ceil(lambda + 1/2) - 1, 0 when magnified, at most the last.
        int d = 0;
        if (f.lambda > 0) {
            const std::int64_t l = std::min<std::int64_t>(f.lambda, last * one);
            d = std::min(static_cast<int>((l + one / 2 + one - 1) >> kLodBits) - 1, last);
        }
        address_level(t, f, filter == TextureFilter::Bilinear, 0, d, a);
        return a;
    }
    if (f.lambda <= 0 || f.lambda >= last * one) {
        address_level(t, f, true, 0, f.lambda <= 0 ? 0 : last, a);
        return a;
    }
    const int d = static_cast<int>(f.lambda >> kLodBits);
    address_level(t, f, true, 0, d, a);
    a.level_weight = static_cast<std::int32_t>(f.lambda & (one - 1));
    if (a.level_weight != 0) {
        a.count = 2;
        address_level(t, f, true, 1, d + 1, a);
    }
    return a;
}

FixedColour fixed_texture_filter(const FixedTexture& t, std::span<const TexelProbe> probes,
                                 const FixedColour& shaded) {
    // Each probe's value per channel, in texel bytes times 2^16, summed over the probes.
    std::int64_t sum[4] = {};
    for (const TexelProbe& p : probes) {
        const TexelAddress& a = p.address;
        std::int64_t level[2][4] = {};
        for (int k = 0; k < a.count; ++k) {
            for (int ch = 0; ch < 4; ++ch) {
                const auto byte = [&](int i) {
                    return std::int64_t{(p.texels[k][i] >> (8 * ch)) & 255};
                };
                const std::int64_t bottom = lerp8(byte(0), byte(1), a.wx[k]);
                const std::int64_t top = lerp8(byte(2), byte(3), a.wx[k]);
                level[k][ch] = lerp8(bottom, top, a.wy[k]);
            }
        }
        for (int ch = 0; ch < 4; ++ch) {
            std::int64_t v = level[0][ch];
            if (a.count == 2)
                v = round_shift(lerp8(v, level[1][ch], a.level_weight), kSubtexelBits);
            sum[ch] += v;
        }
    }
    FixedColour texel;
    const std::int64_t n = static_cast<std::int64_t>(probes.size());
    // Bytes times 2^16 over 255 and the probes' number: 1.0 = 2^16.
    for (int ch = 0; ch < 4; ++ch) texel.c[ch] = div_round(sum[ch], 255 * n);
    FixedColour out = shaded;
    switch (static_cast<TextureMode>(t.mode)) {
        case TextureMode::Off: break;
        case TextureMode::Replace: out = texel; break;
        case TextureMode::Blend:
            for (int ch = 0; ch < 3; ++ch)
                out.c[ch] = round_shift(shaded.c[ch] * texel.c[ch], kColourBits);
            break;
        case TextureMode::Decal:
            for (int ch = 0; ch < 3; ++ch)
                out.c[ch] = shaded.c[ch] +
                            round_shift((texel.c[ch] - shaded.c[ch]) * texel.c[3], kColourBits);
            break;
    }
    return out;
}

}  // namespace tessera::golden
