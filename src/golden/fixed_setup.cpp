// Golden model, end of triangle setup (section 4.1): the float plane equations of a Primitive to
// the fixed-point FixedPrimitive every later stage reads. The only stage with floating point: each
// conversion scales a float by a power of two (exact) and rounds it to the nearest integer, ties
// to even (llrint in the default rounding mode).
#include <algorithm>
#include <cmath>

#include "golden/fixed_stages.h"

namespace tessera::golden {
namespace {

// v 2^shift rounded, saturated to [-limit, limit] (NaN: 0); `saturated` is set when either
// happened.
std::int64_t to_fixed(double v, int shift, std::int64_t limit, std::int32_t& saturated) {
    const double d = std::ldexp(v, shift);
    if (!(d == d)) {
        saturated = 1;
        return 0;
    }
    const double l = static_cast<double>(limit);
    if (d > l || d < -l) {
        saturated = 1;
        return d > 0 ? limit : -limit;
    }
    return std::llrint(d);
}

FixedPlane plane(const PlaneEquation& p, int shift, std::int32_t& saturated) {
    return {to_fixed(p.a, shift, kMaxGradient, saturated),
            to_fixed(p.b, shift, kMaxGradient, saturated),
            to_fixed(p.c, shift, kMaxValue, saturated)};
}

// The primitive rule's lambda = log2(texel area ratio) / 2 for ratios below 2^-100 (the float
// pipeline's floor is 1e-30, 2^-99.66): -50.
constexpr int kMinRatioExponent = -100;

// The primitive rule's lambda = log2(ratio) / 2 in 2^-8: the float ratio is exactly M 2^(e - 24)
// with M its 24-bit significand, so floor(2^7 log2 ratio) = floor(2^7 log2 M) + 2^7 (e - 24),
// exact. Ratios below 2^-100 (zero, NaN) count as 2^-100; infinity saturates to 2^128.
std::int64_t primitive_lambda(float ratio, std::int32_t& saturated) {
    constexpr std::int64_t kHalfUnits = std::int64_t{1} << (kLodBits - 1);
    if (std::isinf(ratio)) {
        saturated = 1;
        return 128 * kHalfUnits;
    }
    if (!(ratio >= std::ldexp(1.0f, kMinRatioExponent))) return kMinRatioExponent * kHalfUnits;
    int e = 0;
    const std::int64_t m = std::llrint(std::ldexp(std::frexp(ratio, &e), 24));
    return log2_floor(m, kLodBits - 1) + (e - 24) * kHalfUnits;
}

std::int32_t lod_fixed(float v) {
    return static_cast<std::int32_t>(
        std::llrint(std::ldexp(std::clamp(v, -4096.0f, 4096.0f), kLodBits)));
}

// Fast Phong's expansion (section 4.5): the centre to 2^-16 pixel (within 2^15 pixels), the colour
// terms to 2^-16 and the Taylor coefficients to 2^-48 per pixel^k, saturated at 2^61 like planes.
FixedFastPhong fast_phong(const FastPhongTerms& t, float exponent, std::int32_t& saturated) {
    FixedFastPhong f;
    f.on = 1;
    f.lights = std::clamp(t.lights, 0, kFastPhongMaxLights);
    f.constant_od = t.constant_od ? 1 : 0;
    const auto colour = [&](float v) { return to_fixed(v, kColourBits, kMaxValue, saturated); };
    f.cx = to_fixed(t.cx, kCentreBits, kMaxCentre, saturated);
    f.cy = to_fixed(t.cy, kCentreBits, kMaxCentre, saturated);
    for (int k = 0; k < 4; ++k)
        f.od[k] = std::llrint(std::ldexp(std::clamp(t.od[k], 0.0f, 1.0f), kColourBits));
    for (int k = 0; k < 3; ++k) f.ambient[k] = colour(t.ambient[k]);
    for (int i = 0; i < f.lights; ++i) {
        for (int k = 0; k < 3; ++k) {
            f.diffuse[i][k] = colour(t.diffuse[i][k]);
            f.specular[i][k] = colour(t.specular[i][k]);
        }
        const auto poly = [&](const Quadratic& q, std::int64_t(&out)[6]) {
            const float c[6] = {q.c0, q.cu, q.cv, q.cuu, q.cuv, q.cvv};
            for (int j = 0; j < 6; ++j) out[j] = to_fixed(c[j], kPolyBits, kMaxValue, saturated);
        };
        poly(t.n_dot_l[i], f.n_dot_l[i]);
        poly(t.spec_cos[i], f.spec_cos[i]);
    }
    f.exponent = exponent;
    return f;
}

}  // namespace

SetupInput setup_input(const Primitive& p, std::uint32_t id, const ShadingContext& shading) {
    const std::span<const RasterMaterial> materials = shading.materials;
    SetupInput in;
    in.primitive = p;
    // Setup leaves unspecified what a primitive does not use (its texture planes when untextured,
    // its colour planes when flat, its flat colour otherwise): zero, so that its vector line is
    // the same bits in every run and from every compiler.
    if (!p.textured) {
        in.primitive.uv_w[0] = in.primitive.uv_w[1] = PlaneEquation{};
        in.primitive.texel_area_ratio = 0;
    }
    if (p.flat)
        for (PlaneEquation& q : in.primitive.colour_w) q = PlaneEquation{};
    else
        in.primitive.flat_colour = glm::vec4(0.0f);
    const RasterMaterial& m = materials[p.material];
    if (p.textured && m.texture) {
        FixedTexture& t = in.texture;
        t.width = m.texture->width();
        t.height = m.texture->height();
        t.levels = m.texture->levels();
        t.filter = static_cast<std::int32_t>(m.sampler.filter);
        t.wrap_s = static_cast<std::int32_t>(m.sampler.wrap_s);
        t.wrap_t = static_cast<std::int32_t>(m.sampler.wrap_t);
        t.mode = static_cast<std::int32_t>(m.sampler.mode);
        t.lod_rule = static_cast<std::int32_t>(m.sampler.lod);
        t.max_anisotropy = m.sampler.max_anisotropy;
        in.lod_bias = m.sampler.lod_bias;
        in.min_lod = m.sampler.min_lod;
        in.max_lod = m.sampler.max_lod;
    }
    if (p.lit == PixelLit::FastPhong) {
        in.fast_phong = 1;
        in.fast = shading.fast[id];
        in.specular_exponent = shading.tables[p.material].n;
    }
    return in;
}

FixedPrimitive fixed_setup(const SetupInput& in) {
    const Primitive& p = in.primitive;
    FixedPrimitive f;
    for (int i = 0; i < 3; ++i) f.edge[i] = p.edge[i];
    f.xmin = p.xmin, f.ymin = p.ymin, f.xmax = p.xmax, f.ymax = p.ymax, f.ox = p.ox, f.oy = p.oy;
    f.z = plane(p.z, kDepthBits + kPlaneExtraBits, f.saturated);
    // 2^s: the bound on |1/w| over the box (one pixel more each way for the samples) just below
    // 1, so that 1/w keeps 30 significant bits at its largest and every attribute/w shares it.
    const double bound = std::abs(static_cast<double>(p.inv_w.c)) +
                         std::abs(static_cast<double>(p.inv_w.a)) * (p.xmax - p.ox + 1) +
                         std::abs(static_cast<double>(p.inv_w.b)) * (p.ymax - p.oy + 1);
    int e = 0;
    if (bound > 0 && std::isfinite(bound))
        std::frexp(bound, &e);
    else
        f.saturated = 1;
    const int shift = kPerspectiveBits + kPlaneExtraBits - e;
    f.q = plane(p.inv_w, shift, f.saturated);
    f.flat = p.flat, f.textured = p.textured, f.transparent = p.transparent;
    for (int k = 0; k < 4; ++k) {
        if (p.flat)
            f.flat_colour[k] =
                std::llrint(std::ldexp(std::clamp(p.flat_colour[k], 0.0f, 1.0f), kColourBits));
        else
            f.colour_w[k] = plane(p.colour_w[k], shift, f.saturated);
    }
    if (p.textured) {
        for (int k = 0; k < 2; ++k) f.uv_w[k] = plane(p.uv_w[k], shift, f.saturated);
        f.texture = in.texture;
        f.primitive_lambda = primitive_lambda(p.texel_area_ratio, f.saturated);
        f.texture.lod_bias = lod_fixed(in.lod_bias);
        f.texture.min_lod = lod_fixed(in.min_lod);
        f.texture.max_lod = lod_fixed(in.max_lod);
    }
    if (in.fast_phong) f.fast = fast_phong(in.fast, in.specular_exponent, f.saturated);
    return f;
}

}  // namespace tessera::golden
