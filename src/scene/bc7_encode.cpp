// BC7 encoding, mode 6 (Khronos Data Format Specification 1.3, section 21): endpoints along the
// principal axis of the block's colours, then alternating index assignment and least-squares
// endpoints, each endpoint's p-bit chosen by trying both; indices by exhaustive search against
// the decoder's own interpolation, so what is chosen is what decodes.
#include "scene/bc7_encode.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "raster/bc7_tables.h"

namespace tessera {
namespace {

using Colour = std::array<float, 4>;
using Endpoint = std::array<int, 4>;  // 8-bit values, all of one parity (the p-bit)

// Mode 6's endpoint: 7 bits and the p-bit per channel, so the 8-bit value 2q + p.
Endpoint quantize(const Colour& c, int p) {
    Endpoint e;
    for (int k = 0; k < 4; ++k) {
        const int q = static_cast<int>(std::lround((c[k] - static_cast<float>(p)) / 2.0f));
        e[k] = std::clamp(q, 0, 127) * 2 + p;
    }
    return e;
}

struct Fit {
    Endpoint e0{}, e1{};
    int index[16] = {};
    long error = -1;
};

// Indices for endpoints e0, e1, each texel the nearest of the 16 colours the decoder makes.
void assign(const std::uint8_t px[16][4], std::uint32_t mask, Fit& f) {
    int palette[16][4];
    for (int w = 0; w < 16; ++w)
        for (int k = 0; k < 4; ++k)
            palette[w][k] =
                ((64 - bc7::kWeights4[w]) * f.e0[k] + bc7::kWeights4[w] * f.e1[k] + 32) >> 6;
    f.error = 0;
    for (int i = 0; i < 16; ++i) {
        long best = -1;
        for (int w = 0; w < 16; ++w) {
            long d = 0;
            for (int k = 0; k < 4; ++k) {
                const long x = palette[w][k] - px[i][k];
                d += x * x;
            }
            if (best < 0 || d < best) {
                best = d;
                f.index[i] = w;
            }
        }
        if (mask >> i & 1) f.error += best;
    }
}

// The best of the four p-bit pairs for real-valued endpoints a, b.
Fit best_pbits(const std::uint8_t px[16][4], std::uint32_t mask, const Colour& a, const Colour& b) {
    Fit best;
    for (int p0 = 0; p0 < 2; ++p0)
        for (int p1 = 0; p1 < 2; ++p1) {
            Fit f;
            f.e0 = quantize(a, p0);
            f.e1 = quantize(b, p1);
            assign(px, mask, f);
            if (best.error < 0 || f.error < best.error) best = f;
        }
    return best;
}

// Least-squares endpoints for fixed indices: minimise sum |(1 - t) a + t b - x|^2 with
// t = weight / 64. False where every texel has the same weight (the system is singular).
bool least_squares(const std::uint8_t px[16][4], std::uint32_t mask, const int index[16], Colour& a,
                   Colour& b) {
    double aa = 0, ab = 0, bb = 0;
    double ax[4] = {}, bx[4] = {};
    for (int i = 0; i < 16; ++i) {
        if (!(mask >> i & 1)) continue;
        const double t = bc7::kWeights4[index[i]] / 64.0, s = 1.0 - t;
        aa += s * s;
        ab += s * t;
        bb += t * t;
        for (int k = 0; k < 4; ++k) {
            ax[k] += s * px[i][k];
            bx[k] += t * px[i][k];
        }
    }
    const double det = aa * bb - ab * ab;
    if (std::fabs(det) < 1e-9) return false;
    for (int k = 0; k < 4; ++k) {
        a[k] = static_cast<float>((bb * ax[k] - ab * bx[k]) / det);
        b[k] = static_cast<float>((aa * bx[k] - ab * ax[k]) / det);
    }
    return true;
}

void put(std::uint8_t block[16], int& pos, std::uint32_t value, int bits) {
    for (int i = 0; i < bits; ++i, ++pos)
        if (value >> i & 1) block[pos >> 3] |= static_cast<std::uint8_t>(1u << (pos & 7));
}

}  // namespace

void encode_bc7(const std::uint32_t texel[16], std::uint32_t mask, std::uint8_t block[16]) {
    if ((mask & 0xFFFF) == 0) mask = 0xFFFF;
    std::uint8_t px[16][4];
    for (int i = 0; i < 16; ++i)
        for (int k = 0; k < 4; ++k) px[i][k] = static_cast<std::uint8_t>(texel[i] >> (8 * k));
    // Mean and principal axis (power iteration on the covariance).
    Colour mean{};
    int n = 0;
    for (int i = 0; i < 16; ++i)
        if (mask >> i & 1) {
            for (int k = 0; k < 4; ++k) mean[k] += px[i][k];
            ++n;
        }
    for (float& m : mean) m /= static_cast<float>(n);
    float cov[4][4] = {};
    for (int i = 0; i < 16; ++i) {
        if (!(mask >> i & 1)) continue;
        float d[4];
        for (int k = 0; k < 4; ++k) d[k] = px[i][k] - mean[k];
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) cov[r][c] += d[r] * d[c];
    }
    Colour axis{1.0f, 1.0f, 1.0f, 1.0f};
    for (int it = 0; it < 8; ++it) {
        Colour next{};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) next[r] += cov[r][c] * axis[c];
        float len = 0;
        for (float x : next) len += x * x;
        if (len < 1e-12f) break;
        len = std::sqrt(len);
        for (int k = 0; k < 4; ++k) axis[k] = next[k] / len;
    }
    float lo = 0, hi = 0;
    for (int i = 0; i < 16; ++i) {
        if (!(mask >> i & 1)) continue;
        float t = 0;
        for (int k = 0; k < 4; ++k) t += (px[i][k] - mean[k]) * axis[k];
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    Colour a, b;
    for (int k = 0; k < 4; ++k) {
        a[k] = mean[k] + axis[k] * lo;
        b[k] = mean[k] + axis[k] * hi;
    }
    Fit best = best_pbits(px, mask, a, b);
    for (int it = 0; it < 3 && best.error > 0; ++it) {
        if (!least_squares(px, mask, best.index, a, b)) break;
        const Fit f = best_pbits(px, mask, a, b);
        if (f.error >= best.error) break;
        best = f;
    }
    // Texel 0's index is stored with its top bit implied zero: swap the endpoints if it is set.
    if (best.index[0] >= 8) {
        std::swap(best.e0, best.e1);
        for (int& i : best.index) i = 15 - i;
    }
    std::memset(block, 0, 16);
    int pos = 0;
    put(block, pos, 1u << 6, 7);  // mode 6
    for (int k = 0; k < 4; ++k) {
        put(block, pos, static_cast<std::uint32_t>(best.e0[k] >> 1), 7);
        put(block, pos, static_cast<std::uint32_t>(best.e1[k] >> 1), 7);
    }
    put(block, pos, static_cast<std::uint32_t>(best.e0[0] & 1), 1);
    put(block, pos, static_cast<std::uint32_t>(best.e1[0] & 1), 1);
    for (int i = 0; i < 16; ++i)
        put(block, pos, static_cast<std::uint32_t>(best.index[i]), i ? 4 : 3);
}

}  // namespace tessera
