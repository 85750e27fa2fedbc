// The shadow pass's views: casters, their box, and each light's map faces fitted to it.
#include "shadow_views.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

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

// A face looking as `c` does: its camera for the pass, its world -> clip matrix for the lookups.
void add_face(ShadowViews& v, const Camera& c) {
    v.cameras.push_back(c);
    ShadowFace f;
    f.world_to_clip = view_transform(c).world_to_clip;
    v.map.faces.push_back(std::move(f));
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

ShadowViews shadow_views(const Light& light, const ShadowBounds& casters) {
    const LightShadow& s = *light.shadow;
    ShadowViews v;
    ShadowMap& m = v.map;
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
        add_face(v, c);
        m.texel = 2.0f * half / static_cast<float>(s.size);
        depth_range = 2.0f * deep;
    } else if (light.type == LightType::Spot && light.spot_cutoff <= kShadowMaxSpotMap) {
        // One perspective view down the cone, a little wider than it so that its edge is mapped.
        m.projection = ShadowProjection::Perspective;
        m.axis = glm::normalize(light.direction);
        float n = 0, f = 0;
        fit_depth(light.position, m.axis, casters, s.near, n, f);
        const float fovy = 2.0f * light.spot_cutoff + 2.0f;
        add_face(
            v, look_at(light.position, light.position + m.axis, up_for(m.axis), fovy, 1.0f, n, f));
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
            add_face(v, look_at(light.position, light.position + a, up_for(a), 90.0f, 1.0f, n,
                                std::max(f, n * 1.01f)));
        m.texel = 2.0f / static_cast<float>(s.size);
        depth_range = f - n;
    }
    m.bias = s.bias.value_or(0.002f * depth_range);
    return v;
}

}  // namespace tessera
