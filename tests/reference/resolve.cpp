// The reference's CPU side: transparent layers composited by depth, supersampled images averaged.
#include "resolve.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace tessera::reference {

bool depth_passes(DepthFunc func, float z, float stored) {
    switch (func) {
        case DepthFunc::Never: return false;
        case DepthFunc::Less: return z < stored;
        case DepthFunc::Equal: return z == stored;
        case DepthFunc::LessEqual: return z <= stored;
        case DepthFunc::Greater: return z > stored;
        case DepthFunc::NotEqual: return z != stored;
        case DepthFunc::GreaterEqual: return z >= stored;
        case DepthFunc::Always: return true;
    }
    return false;
}

void composite_layers(std::vector<Layer>& layers, std::span<std::uint8_t> base) {
    std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) {
        if (a.pixel != b.pixel) return a.pixel < b.pixel;
        if (a.depth != b.depth) return a.depth < b.depth;
        return std::lexicographical_compare(a.rgba, a.rgba + 4, b.rgba, b.rgba + 4);
    });
    for (std::size_t i = 0; i < layers.size();) {
        const std::uint32_t pixel = layers[i].pixel;
        double c[3] = {0, 0, 0}, a = 0;
        for (; i < layers.size() && layers[i].pixel == pixel; ++i) {
            const double as = layers[i].rgba[3] / 255.0;
            for (int k = 0; k < 3; ++k) c[k] += (1 - a) * as * (layers[i].rgba[k] / 255.0);
            a += (1 - a) * as;
        }
        std::uint8_t* out = base.data() + static_cast<std::size_t>(pixel) * 4;
        for (int k = 0; k < 3; ++k) {
            const double v = c[k] + (1 - a) * (out[k] / 255.0);
            out[k] = static_cast<std::uint8_t>(std::clamp(std::floor(v * 255.0 + 0.5), 0.0, 255.0));
        }
        out[3] = 255;
    }
}

std::vector<std::uint8_t> downsample(std::span<const std::uint8_t> src, int width, int height,
                                     int factor, Antialias antialias) {
    const std::size_t src_width = static_cast<std::size_t>(width) * factor;
    const int src_height = height * factor;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * 4);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            unsigned sum[4] = {0, 0, 0, 0}, n = 0;
            // Block row j counts from the top of the pixel, as tessera's sample rows do; the
            // source's rows count from the bottom.
            for (int j = 0; j < factor; ++j) {
                const std::size_t row = static_cast<std::size_t>(src_height - 1 - (y * factor + j));
                for (int i = 0; i < factor; ++i) {
                    if (antialias == Antialias::ABuffer8 && (i + j) % 2 != 0) continue;
                    const std::uint8_t* p = src.data() + (row * src_width + x * factor + i) * 4;
                    for (int k = 0; k < 4; ++k) sum[k] += p[k];
                    ++n;
                }
            }
            std::uint8_t* o = out.data() + (static_cast<std::size_t>(y) * width + x) * 4;
            for (int k = 0; k < 4; ++k) o[k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
        }
    }
    return out;
}

}  // namespace tessera::reference
