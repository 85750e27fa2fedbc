// The golden model's value types and number formats (docs/fixed-point.md): the rasterization half
// after setup in integer fixed point only, one scalar function per stage, so that every compiler,
// optimisation level and thread count gives the same bits (thesis chapter 6: "a fixed point
// software implementation ... to be sure" before an HDL design).
#pragma once

#include <cstdint>

#include "raster/pixel_lighting.h"
#include "raster/types.h"

namespace tessera::golden {

__extension__ typedef __int128 Int128;  // GCC and Clang on 64-bit targets; the wide products

// Formats. "raw" is a plane's unit: its value's unit times 2^-kPlaneExtraBits, so that the
// plane's coefficients keep 16 bits below the value's last bit.
inline constexpr int kPlaneExtraBits = 16;
inline constexpr int kDepthBits = 24;  // depth: unsigned, 1.0 = 2^24 (the clear value)
inline constexpr std::int64_t kDepthOne = std::int64_t{1} << kDepthBits;
// 1/w and attribute/w: per primitive scaled by a power of two 2^s so that 1/w over the
// bounding box stays below 1, then 30 bits of fraction (raw: 46).
inline constexpr int kPerspectiveBits = 30;
inline constexpr int kColourBits = 16;  // colour channels: unsigned, 1.0 = 2^16
inline constexpr std::int64_t kColourOne = std::int64_t{1} << kColourBits;
inline constexpr int kUvBits = 24;       // texture coordinates: signed, 1.0 = 2^24
inline constexpr int kSubtexelBits = 8;  // bilinear weights: 1/256 texel
inline constexpr int kLodBits = 8;       // lambda: signed, 1.0 = 2^8
inline constexpr int kAlphaMax = 255;    // blending's alpha: 8 bits, 255 = opaque
inline constexpr int kMaxProbes = 16;    // anisotropic probes: max_anisotropy's limit (scenes)
// A plane stays exact in int64 when its gradients are at most 2^48 raw per pixel and its value at
// the reference pixel at most 2^61 raw: c + a dx + b dy with dx, dy < 2^13 (kMaxFixedViewport) is
// below 3 * 2^61 < 2^63. Setup saturates coefficients beyond (FixedPrimitive::saturated).
inline constexpr int kMaxFixedViewport = 8192;
inline constexpr std::int64_t kMaxGradient = std::int64_t{1} << 48;
inline constexpr std::int64_t kMaxValue = std::int64_t{1} << 61;

// x / 2^n rounded to nearest, halves up (>> floors in C++20).
inline std::int64_t round_shift(std::int64_t x, int n) {
    return (x + (std::int64_t{1} << (n - 1))) >> n;
}

// num / den rounded to nearest, halves up, for den > 0; 128-bit so that num may be a product.
inline std::int64_t div_round(Int128 num, Int128 den) {
    Int128 q = (2 * num + den) / (2 * den);
    if ((2 * num + den) % (2 * den) != 0 && (2 * num + den) < 0) --q;  // floor, not truncation
    return static_cast<std::int64_t>(q);
}

// floor(2^frac log2 x) for x > 0: the integer part from the highest set bit, the fraction bit by
// bit by squaring the mantissa (kept to 62 bits): exact, the floor of the true value.
inline std::int64_t log2_floor(Int128 x, int frac) {
    int n = 0;
    while ((x >> (n + 1)) != 0) ++n;
    const Int128 one = Int128{1} << 62;
    Int128 m = n >= 62 ? x >> (n - 62) : x << (62 - n);
    std::int64_t r = static_cast<std::int64_t>(n) * (std::int64_t{1} << frac);
    for (int i = frac - 1; i >= 0; --i) {
        m = (m * m) >> 62;
        if (m >= 2 * one) {
            m >>= 1;
            r |= std::int64_t{1} << i;
        }
    }
    return r;
}

// An affine plane in raw units: f = c + a (px - ox) + b (py - oy) at pixel centres.
struct FixedPlane {
    std::int64_t a = 0, b = 0, c = 0;
    // At pixel (dx, dy) from the reference pixel, plus a sample offset (sx, sy) in 1/256 pixel,
    // whose share is rounded to the raw unit.
    std::int64_t at(int dx, int dy, int sx = 0, int sy = 0) const {
        const std::int64_t off = a * sx + b * sy;
        return c + a * dx + b * dy + (off == 0 ? 0 : round_shift(off, kSubpixelBits));
    }
};

inline FixedPlane signed_plane(const FixedPlane& p, std::int64_t sign) {
    return {sign * p.a, sign * p.b, sign * p.c};
}

// How a primitive's texture is sampled, in the golden model's terms (from its RasterMaterial).
struct FixedTexture {
    std::int32_t width = 0, height = 0, levels = 0;  // level 0, texels; levels of the chain
    std::int32_t filter = 0;                         // TextureFilter: nearest, bilinear, trilinear
    std::int32_t wrap_s = 0, wrap_t = 0;             // TextureWrap
    std::int32_t mode = 0;                           // TextureMode
    std::int32_t lod_rule = 0;                       // LodRule: per pixel or per primitive
    std::int32_t max_anisotropy = 0;                 // the anisotropic filter's most probes
    std::int32_t lod_bias = 0, min_lod = 0, max_lod = 0;  // lambda units (2^-8)
};

// Fast Phong shading (section 4.5): setup's Taylor expansion of each light's cosines about the
// triangle's centre, in fixed point. The cosines come out in 1.0 = 2^16 (kColourBits).
inline constexpr int kCentreBits = 16;  // the centre and pixel offsets: 2^-16 pixel
// The centre within 2^15 pixels of the origin (saturated beyond): offsets below 2^32, so a
// coefficient (under 2^62) times an offset squared stays below 2^126.
inline constexpr std::int64_t kMaxCentre = std::int64_t{1} << (15 + kCentreBits);
inline constexpr int kPolyBits = 48;           // Taylor coefficients: 2^-48 per pixel^k
inline constexpr int kSpecularIndexBits = 10;  // the specular table: 2^10 intervals over [0, 1]
struct FixedFastPhong {
    std::int32_t on = 0;  // the primitive is Fast Phong shaded
    std::int32_t lights = 0, constant_od = 0;
    std::int64_t cx = 0, cy = 0;   // expansion centre, 2^-16 pixel
    std::int64_t od[4] = {};       // Od when the same at the three vertices, 1.0 = 2^16
    std::int64_t ambient[3] = {};  // the ambient sum times ka, 1.0 = 2^16
    std::int64_t diffuse[kFastPhongMaxLights][3] = {};   // fatt Ip kd, 1.0 = 2^16
    std::int64_t specular[kFastPhongMaxLights][3] = {};  // fatt Is ks Os, 1.0 = 2^16
    // c0 cu cv cuu cuv cvv of N.L and of the specular cosine, 2^-48 per pixel^k.
    std::int64_t n_dot_l[kFastPhongMaxLights][6] = {};
    std::int64_t spec_cos[kFastPhongMaxLights][6] = {};
    float exponent = 1.0f;  // n of the specular table (its entries: fixed_fast_phong.cpp)
};

// A primitive after the golden model's setup: the float planes in fixed point.
struct FixedPrimitive {
    EdgeFunction edge[3];
    std::int32_t xmin = 0, ymin = 0, xmax = 0, ymax = 0, ox = 0, oy = 0;
    FixedPlane z;                                // window depth, raw 2^-40
    FixedPlane q;                                // 1/w times 2^s, raw 2^-46
    FixedPlane colour_w[4];                      // RGBA / w, the same units as q
    FixedPlane uv_w[2];                          // u / w, v / w, the same units as q
    std::int64_t flat_colour[4] = {0, 0, 0, 0};  // 1.0 = 2^16
    std::int32_t flat = 0, textured = 0, transparent = 0;
    std::int32_t saturated = 0;  // some coefficient was out of range and saturated
    // The primitive rule's lambda (section 4.3.1), before bias and clamp: floor(2^7 log2 ratio)
    // of the texel area ratio, 1.0 = 2^8.
    std::int64_t primitive_lambda = 0;
    FixedTexture texture;
    FixedFastPhong fast;

    // Every field in one order: the vectors' encoding (vectors.cpp) walks it both ways.
    template <typename F>
    void fields(F&& f) {
        for (EdgeFunction& e : edge) f(e.c), f(e.dx), f(e.dy);
        f(xmin), f(ymin), f(xmax), f(ymax), f(ox), f(oy);
        for (FixedPlane* p :
             {&z, &q, &colour_w[0], &colour_w[1], &colour_w[2], &colour_w[3], &uv_w[0], &uv_w[1]})
            f(p->a), f(p->b), f(p->c);
        for (std::int64_t& c : flat_colour) f(c);
        f(flat), f(textured), f(transparent), f(saturated), f(primitive_lambda);
        FixedTexture& t = texture;
        f(t.width), f(t.height), f(t.levels), f(t.filter), f(t.wrap_s), f(t.wrap_t), f(t.mode);
        f(t.lod_rule), f(t.max_anisotropy);
        f(t.lod_bias), f(t.min_lod), f(t.max_lod);
        f(fast.on), f(fast.lights), f(fast.constant_od), f(fast.cx), f(fast.cy);
        for (std::int64_t& c : fast.od) f(c);
        for (std::int64_t& c : fast.ambient) f(c);
        for (int i = 0; i < kFastPhongMaxLights; ++i) {
            for (std::int64_t& c : fast.diffuse[i]) f(c);
            for (std::int64_t& c : fast.specular[i]) f(c);
            for (std::int64_t& c : fast.n_dot_l[i]) f(c);
            for (std::int64_t& c : fast.spec_cos[i]) f(c);
        }
        f(fast.exponent);
    }
};

// An RGBA colour in the golden model's format (1.0 = 2^16 a channel).
struct FixedColour {
    std::int64_t c[4] = {0, 0, 0, 0};
};

// Where texture level determination puts a pixel: u, v (2^-24) and lambda (2^-8); for the
// anisotropic filter, its probes along the footprint's major axis (u, v per pixel, 2^-24).
struct FixedFootprint {
    std::int64_t u = 0, v = 0, lambda = 0;
    std::int32_t taps = 1;
    std::int64_t axis_u = 0, axis_v = 0;
};

// Texture addressing's output: one or two levels, each a 2x2 of texel indices with weights
// (nearest: the four the same, weights 0), and the second level's weight.
struct TexelAddress {
    std::int32_t count = 1;  // levels read, 1 or 2
    std::int32_t level[2] = {0, 0};
    std::int32_t x0[2] = {0, 0}, x1[2] = {0, 0}, y0[2] = {0, 0}, y1[2] = {0, 0};
    std::int32_t wx[2] = {0, 0}, wy[2] = {0, 0};  // 1/256 toward x1, y1
    std::int32_t level_weight = 0;                // 1/256 toward level[1]
};

// One probe of texture filtering: its address and the texels fetched there (RGBA8, R in the low
// byte; [level][x0y0, x1y0, x0y1, x1y1]).
struct TexelProbe {
    TexelAddress address;
    std::uint32_t texels[2][4] = {};
};

}  // namespace tessera::golden
