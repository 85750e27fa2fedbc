// Shadow maps: the light's views fitted to the casters, and percentage-closer filtering.
#include "raster/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/viewing.h"
#include "geometry/viewport.h"

namespace tessera {

namespace {

// An up vector not parallel to `forward`.
glm::vec3 up_for(const glm::vec3& forward) {
    return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

std::array<glm::vec3, 8> corners(const ShadowBounds& b) {
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[i] = glm::vec3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                         i & 4 ? b.max.z : b.min.z);
    return c;
}

// Near and far distances from `eye` along `axis` enclosing the box, for a perspective view.
void fit_depth(const glm::vec3& eye, const glm::vec3& axis, const ShadowBounds& b,
               std::optional<float> near, float& n, float& f) {
    float lo = std::numeric_limits<float>::max(), hi = 0.0f;
    for (const glm::vec3& c : corners(b)) {
        const float d = glm::dot(c - eye, axis);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    // Margins keep the casters off the clipping planes; the near plane stays short of the
    // nearest caster and never nearer than a thousandth of the far one, where window depth's
    // float resolution would be spent.
    f = std::max(hi, 1e-3f) * 1.01f + 1e-3f;
    n = near ? *near : std::max(lo * 0.9f, f * 1e-3f);
    f = std::max(f, n * 1.01f);
}

ShadowFace face(const Camera& c) {
    ShadowFace f;
    f.camera = c;
    f.world_to_clip = view_transform(c).world_to_clip;
    return f;
}

}  // namespace

bool shadow_casts(const Scene& scene, const Object& o) {
    return !o.mesh->triangles.empty() && scene.materials[o.material].alpha >= 1.0f;
}

ShadowBounds shadow_caster_bounds(const Scene& scene) {
    ShadowBounds b{glm::vec3(std::numeric_limits<float>::max()),
                   glm::vec3(-std::numeric_limits<float>::max())};
    for (const Object& o : scene.objects) {
        if (!shadow_casts(scene, o)) continue;
        for (const glm::vec3& p : o.mesh->positions) {
            const glm::vec3 w(o.transform * glm::vec4(p, 1.0f));
            b.min = glm::min(b.min, w);
            b.max = glm::max(b.max, w);
        }
    }
    if (!(b.min.x <= b.max.x)) b = ShadowBounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
    return b;
}

ShadowMap shadow_map_views(const Light& light, const ShadowBounds& casters) {
    const LightShadow& s = *light.shadow;
    ShadowMap m;
    m.size = s.size;
    m.pcf = s.pcf;
    m.slope_bias = s.slope_bias;
    m.position = light.position;
    float depth_range = 0.0f;
    if (light.type == LightType::Directional) {
        // An orthographic view along the light, its window a square about the box's centre.
        m.projection = ShadowProjection::Orthographic;
        const ShadowBounds b = s.bounds.value_or(casters);
        const glm::vec3 centre = 0.5f * (b.min + b.max);
        const glm::vec3 forward = glm::normalize(light.direction);
        const ViewBasis basis = view_basis(Camera{centre, -forward, up_for(forward)});
        float half = 0.0f, deep = 0.0f;
        for (const glm::vec3& c : corners(b)) {
            const glm::vec3 d = c - centre;
            half = std::max({half, std::abs(glm::dot(d, basis.u)), std::abs(glm::dot(d, basis.v))});
            deep = std::max(deep, std::abs(glm::dot(d, basis.n)));
        }
        half = std::max(half, 1e-6f) * 1.01f;
        deep = std::max(deep, 1e-6f) * 1.01f;
        Camera c;
        c.vrp = centre;
        c.vpn = -forward;
        c.vup = up_for(forward);
        c.prp = glm::vec3(0.0f, 0.0f, 2.0f * deep);
        c.umin = c.vmin = -half;
        c.umax = c.vmax = half;
        c.front = deep;
        c.back = -deep;
        c.projection = Projection::Parallel;
        m.faces.push_back(face(c));
        m.texel = 2.0f * half / static_cast<float>(s.size);
        depth_range = 2.0f * deep;
    } else if (light.type == LightType::Spot && light.spot_cutoff <= kShadowMaxSpotMap) {
        // One perspective view down the cone, a little wider than it so that its edge is mapped.
        m.projection = ShadowProjection::Perspective;
        m.axis = glm::normalize(light.direction);
        float n = 0, f = 0;
        fit_depth(light.position, m.axis, casters, s.near, n, f);
        const float fovy = 2.0f * light.spot_cutoff + 2.0f;
        m.faces.push_back(face(
            look_at(light.position, light.position + m.axis, up_for(m.axis), fovy, 1.0f, n, f)));
        m.texel = 2.0f * std::tan(glm::radians(fovy) * 0.5f) / static_cast<float>(s.size);
        depth_range = f - n;
    } else {
        // Six 90-degree views, one per cube face, sharing their edges.
        m.projection = ShadowProjection::Cube;
        float far = 0.0f;
        for (const glm::vec3& c : corners(casters))
            far = std::max(far, glm::length(c - light.position));
        const float f = std::max(far, 1e-3f) * 1.01f + 1e-3f;
        const float n = s.near ? *s.near : f * 1e-3f;
        static const glm::vec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (const glm::vec3& a : axes)
            m.faces.push_back(face(look_at(light.position, light.position + a, up_for(a), 90.0f,
                                           1.0f, n, std::max(f, n * 1.01f))));
        m.texel = 2.0f / static_cast<float>(s.size);
        depth_range = f - n;
    }
    m.bias = s.bias.value_or(0.002f * depth_range);
    return m;
}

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
