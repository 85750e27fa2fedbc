// Golden model, alpha blending (section 4.8) and the frame buffer's quantization (4.9): one
// sample's fragments front to back over the opaque colour, alpha in 8 bits (255 = opaque) and the
// transmittance in 1.0 = 2^16, each product rounded to nearest; then a pixel's samples averaged
// and rounded to 8 bits as the float pipeline rounds (c 255 + 1/2, truncated).
#include <algorithm>
#include <vector>

#include "golden/fixed_stages.h"

namespace tessera::golden {

FixedColour fixed_blend(const FixedColour& opaque, std::span<const BlendFragment> fragments) {
    // Depth order; equal depths by colour, so that the order primitives arrive in cannot matter.
    std::vector<BlendFragment> f(fragments.begin(), fragments.end());
    std::stable_sort(f.begin(), f.end(), [](const BlendFragment& a, const BlendFragment& b) {
        if (a.z != b.z) return a.z < b.z;
        return std::lexicographical_compare(a.colour.c, a.colour.c + 4, b.colour.c, b.colour.c + 4);
    });
    std::int64_t t = kColourOne;  // what still shows through
    FixedColour out;
    for (const BlendFragment& g : f) {
        if (t == 0) break;  // opaque: the rest is hidden
        const std::int64_t w = div_round(t * alpha8(g.colour.c[3]), kAlphaMax);
        for (int k = 0; k < 3; ++k) out.c[k] += round_shift(w * g.colour.c[k], kColourBits);
        t -= w;
    }
    for (int k = 0; k < 3; ++k) out.c[k] += round_shift(t * opaque.c[k], kColourBits);
    out.c[3] = kColourOne;
    return out;
}

Rgb8 fixed_resolve(std::span<const FixedColour> samples) {
    const auto n = static_cast<std::int64_t>(samples.size());
    std::int64_t mean[3];
    for (int k = 0; k < 3; ++k) {
        std::int64_t sum = 0;
        for (const FixedColour& s : samples) sum += s.c[k];
        mean[k] = std::clamp<std::int64_t>(div_round(sum, n), 0, kColourOne);
    }
    const auto byte = [](std::int64_t c) { return (c * 255 + kColourOne / 2) >> kColourBits; };
    return {byte(mean[0]), byte(mean[1]), byte(mean[2])};
}

}  // namespace tessera::golden
