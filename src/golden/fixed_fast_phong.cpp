// Golden model, Fast Phong shading (section 4.5): each light's N.L and specular cosine from the
// Taylor polynomials setup made, at the pixel centre, then Od lit by them. The float pipeline
// steps the polynomials by forward differences; here each is evaluated directly and exactly, which
// is the same integer a hardware unit gets by stepping the exact differences (the offsets are
// whole multiples of 2^-16 pixel, so every difference of the polynomial is an exact integer).
#include <algorithm>
#include <cmath>

#include "golden/fixed_stages.h"

namespace tessera::golden {
namespace {

constexpr std::int64_t kMaxCosine = std::int64_t{16} << kColourBits;

// x / 2^n rounded to nearest, halves up, for 128-bit x.
Int128 round_shift128(Int128 x, int n) { return (x + (Int128{1} << (n - 1))) >> n; }

// c0 + cu u + cv v + cuu u^2 + cuv u v + cvv v^2 with u, v in 2^-16 pixel and the coefficients in
// 2^-48 per pixel^k: exact at 2^-80 (coefficients under 2^62, offsets under 2^32: each term below
// 2^126, the sum below 2^127), rounded to 1.0 = 2^16.
std::int64_t cosine(const std::int64_t (&q)[6], std::int64_t u, std::int64_t v) {
    const Int128 one = Int128{1} << kCentreBits;
    const Int128 sum = q[0] * one * one + q[1] * one * u + q[2] * one * v + Int128{q[3]} * u * u +
                       Int128{q[4]} * u * v + Int128{q[5]} * v * v;
    return static_cast<std::int64_t>(
        round_shift128(sum, 2 * kCentreBits + kPolyBits - kColourBits));
}

// The specular table's entry i of 2^10: round(2^16 (i / 2^10)^n). A ROM per exponent in
// hardware; computed here in double, the one floating-point step after setup.
std::int64_t table_entry(float n, std::int64_t i) {
    const double c = static_cast<double>(i) / (1 << kSpecularIndexBits);
    return std::llrint(std::ldexp(std::pow(c, static_cast<double>(n)), kColourBits));
}

// cos^n from the table, linearly interpolated with the cosine's six bits below the index:
// 0 at or below 0, the last entry at or above 1 (the float table's lookup).
std::int64_t specular(float n, std::int64_t c) {
    if (c <= 0) return 0;
    if (c >= kColourOne) return table_entry(n, std::int64_t{1} << kSpecularIndexBits);
    constexpr int kFraction = kColourBits - kSpecularIndexBits;
    const std::int64_t i = c >> kFraction, f = c & ((1 << kFraction) - 1);
    const std::int64_t t0 = table_entry(n, i), t1 = table_entry(n, i + 1);
    return t0 + round_shift((t1 - t0) * f, kFraction);
}

}  // namespace

FixedColour fixed_fast_phong(const FixedFastPhong& f, const FixedColour& od, int px, int py) {
    const std::int64_t half = std::int64_t{1} << (kCentreBits - 1);
    const std::int64_t u = (std::int64_t{px} << kCentreBits) + half - f.cx;
    const std::int64_t v = (std::int64_t{py} << kCentreBits) + half - f.cy;
    // Sums in 2^-48: a coefficient (2^-16) times Od (2^-16) times a cosine (2^-16).
    Int128 sum[3];
    for (int k = 0; k < 3; ++k) sum[k] = Int128{f.ambient[k]} * od.c[k] * kColourOne;
    for (int i = 0; i < f.lights; ++i) {
        // A polynomial may pass 1 a little; capped far above that so that the products below
        // stay in 128 bits.
        const std::int64_t nl = std::min(cosine(f.n_dot_l[i], u, v), kMaxCosine);
        if (nl <= 0) continue;  // the light is behind the surface: no diffuse, no highlight
        const std::int64_t s = specular(f.exponent, cosine(f.spec_cos[i], u, v));
        for (int k = 0; k < 3; ++k)
            sum[k] +=
                Int128{f.diffuse[i][k]} * od.c[k] * nl + Int128{f.specular[i][k]} * s * kColourOne;
    }
    FixedColour out;
    const Int128 top = Int128{kColourOne} * kColourOne * kColourOne;
    for (int k = 0; k < 3; ++k)
        out.c[k] = static_cast<std::int64_t>(
            round_shift128(std::clamp<Int128>(sum[k], 0, top), 2 * kColourBits));
    out.c[3] = od.c[3];
    return out;
}

}  // namespace tessera::golden
