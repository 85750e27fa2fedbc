// Shadow maps: the cube face of a direction, and percentage-closer filtering of a map.
#include "raster/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/viewing.h"
#include "geometry/viewport.h"

namespace tessera {

int cube_face(const glm::vec3& d) {
    const glm::vec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0f ? 2 : 3;
    return d.z >= 0.0f ? 4 : 5;
}

float pcf_fraction(const std::vector<float>& depth, int size, int pcf, float x, float y, float z,
                   std::uint64_t& reads) {
    const auto lit = [&](int i, int j) {
        i = std::clamp(i, 0, size - 1);
        j = std::clamp(j, 0, size - 1);
        return z <= depth[static_cast<std::size_t>(j) * size + i] ? 1.0f : 0.0f;
    };
    if (pcf == 1) {
        ++reads;
        return lit(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
    }
    // The mean of (pcf-1)^2 bilinear taps one texel apart is separable: along each axis a texel
    // of the block gets (1 - f) from the tap it starts and f from the one before, over pcf - 1,
    // so the block's pcf^2 texels are each read once.
    const float first = -0.5f * static_cast<float>(pcf - 2);
    const float sx = x - 0.5f + first, sy = y - 0.5f + first;
    const float x0 = std::floor(sx), y0 = std::floor(sy);
    const float fx = sx - x0, fy = sy - y0;
    const int i0 = static_cast<int>(x0), j0 = static_cast<int>(y0);
    const auto weight = [pcf](int m, float f) {
        return ((m < pcf - 1) ? 1.0f - f : 0.0f) + (m > 0 ? f : 0.0f);
    };
    // A block all lit (or all shadowed) is exactly 1 (or 0), whatever the weights' rounding: an
    // unoccluded surface's light keeps its bits.
    float lit_at[kShadowMaxPcf][kShadowMaxPcf];
    int lit_count = 0;
    for (int m = 0; m < pcf; ++m)
        for (int k = 0; k < pcf; ++k) lit_count += (lit_at[m][k] = lit(i0 + k, j0 + m)) > 0.0f;
    reads += static_cast<std::uint64_t>(pcf * pcf);
    if (lit_count == 0 || lit_count == pcf * pcf) return lit_count == 0 ? 0.0f : 1.0f;
    float sum = 0.0f;
    for (int m = 0; m < pcf; ++m) {
        float row = 0.0f;
        for (int k = 0; k < pcf; ++k) row += weight(k, fx) * lit_at[m][k];
        sum += weight(m, fy) * row;
    }
    const auto taps = static_cast<float>(pcf - 1);
    return sum / (taps * taps);
}

float shadow_lit_fraction(const ShadowMaps& maps, int index, const glm::vec3& p, const glm::vec3& n,
                          const glm::vec3& l) {
    const ShadowMap& m = maps.maps[static_cast<std::size_t>(index)];
    int f = 0;
    float texel = m.texel;
    if (m.projection != ShadowProjection::Orthographic) {
        const glm::vec3 d = p - m.position;
        if (m.projection == ShadowProjection::Cube) {
            f = cube_face(d);
            texel *= std::abs(d[f / 2]);
        } else {
            texel *= glm::dot(d, m.axis);
        }
    }
    // Receiver-side slope-scaled bias: over the filter's reach (pcf/2 texels a side, sqrt 2 on
    // the diagonal) a plane at incidence angle theta changes depth by reach * texel * tan theta.
    const float c = glm::dot(n, l);
    const float tan_theta =
        c > 0.0f ? std::min(std::sqrt(std::max(0.0f, 1.0f - c * c)) / c, 8.0f) : 8.0f;
    const float reach = 0.70710678f * static_cast<float>(m.pcf) * texel;
    const glm::vec3 q = p + l * (m.bias + m.slope_bias * reach * tan_theta);
    const ShadowFace& face = m.faces[static_cast<std::size_t>(f)];
    const glm::vec4 clip = face.world_to_clip * glm::vec4(q, 1.0f);
    if (!(clip.w > 0.0f)) return 1.0f;
    const ScreenVertex s = to_screen(clip, m.size, m.size);
    const auto side = static_cast<float>(m.size);
    if (!(s.x >= 0.0f && s.x < side && s.y >= 0.0f && s.y < side && s.z <= 1.0f)) return 1.0f;
    std::uint64_t reads = 0;
    const float lit = pcf_fraction(face.depth, m.size, m.pcf, s.x, s.y, s.z, reads);
    if (maps.counters) {
        ShadowCounters& k = maps.counters->local();
        ++k.lookups;
        k.texel_reads += reads;
    }
    return lit;
}

}  // namespace tessera
