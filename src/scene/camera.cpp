// The camera of sections 3.4-3.5 in its two forms (VRP/VPN/VUP/PRP and look-at), and the checks
// a scene must pass before the pipeline sees it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/limits.h"
#include "geometry/viewing.h"
#include "scene/environment_read.h"
#include "scene/fixed_support.h"
#include "scene/scene_mesh.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"
#include "tessera/scene.h"

namespace tessera {

Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fovy_degrees, float aspect,
               float near_distance, float far_distance) {
    Camera c;
    // target - eye of two finite floats may overflow float, and its squared length long before
    // that: then in double.
    const glm::vec3 d = target - eye;
    const glm::vec3 forward = std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)
                                  ? normalized(d)
                                  : unit_in_double(glm::vec3(glm::dvec3(target) - glm::dvec3(eye)));
    c.vpn = -forward;  // the view plane normal points back at the viewer (Foley et al.)
    c.vrp = eye + forward;
    c.vup = up;
    c.prp = glm::vec3(0.0f, 0.0f, 1.0f);
    const float half_h = std::tan(glm::radians(fovy_degrees) * 0.5f);
    const float half_w = half_h * aspect;
    c.umin = -half_w;
    c.umax = half_w;
    c.vmin = -half_h;
    c.vmax = half_h;
    // The eye sits at n = 1 in VRC, so a plane at distance d from it is at n = 1 - d.
    c.front = 1.0f - near_distance;
    c.back = 1.0f - far_distance;
    c.projection = Projection::Perspective;
    return c;
}

glm::vec3 eye_position(const Camera& c) {
    const ViewBasis b = view_basis(c);
    if (c.projection == Projection::Parallel) return b.n;  // a direction: towards the viewer
    return c.vrp + c.prp.x * b.u + c.prp.y * b.v + c.prp.z * b.n;
}

namespace {

bool finite(float f) { return std::isfinite(f); }
bool finite(glm::vec2 v) { return finite(v.x) && finite(v.y); }
bool finite(glm::vec3 v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(glm::vec4 v) { return finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w); }

// Squared lengths of finite float vectors overflow float (|[1e20, 0, 0]|^2 = 1e40): lengths and
// cross products are taken in double.
double length(glm::vec3 v) { return glm::length(glm::dvec3(v)); }

// Validation runs every frame: a message (and the "where" of a light or material) is formatted
// only when its check fails. `where` is a string or a function returning one.
template <typename Where, typename Message>
void require(bool ok, const Where& where, const Message& what) {
    if (ok) return;
    if constexpr (std::is_invocable_v<Where>)
        throw Error(fmt::format("{}: {}", where(), what()));
    else
        throw Error(fmt::format("{}: {}", where, what()));
}

bool transparent(const Scene& s, const Object& o) {
    if (s.materials[o.material].alpha < 1.0f) return true;
    for (const glm::vec4& c : o.mesh->colours)
        if (c.a < 1.0f) return true;
    return false;
}

// Passes name objects of the scene; the stencil stage draws opaque primitives (transparent ones
// are resolved after every pass: docs/stencil.md) in tessera's own chunks.
void validate_passes(const Scene& s, const std::string& where) {
    for (std::size_t i = 0; i < s.rects.size(); ++i) {
        const ScreenRect& r = s.rects[i];
        const auto rw = [&] { return fmt::format("{}: rects[{}]", where, i); };
        require(finite(r.position) && finite(r.size) && finite(r.colour) &&
                    (!r.depth || finite(*r.depth)),
                rw, [] { return "has a number that is not finite"; });
        require(r.size.x > 0 && r.size.y > 0, rw, [] { return "size must be > 0"; });
        require(std::abs(r.position.x) <= kMaxViewport && std::abs(r.position.y) <= kMaxViewport &&
                    r.size.x <= 2 * kMaxViewport && r.size.y <= 2 * kMaxViewport,
                rw, [] { return "lies too far outside the viewport"; });
        require(glm::all(glm::greaterThanEqual(r.colour, glm::vec3(0.0f))) &&
                    glm::all(glm::lessThanEqual(r.colour, glm::vec3(1.0f))),
                rw, [] { return "colour components must lie in [0, 1]"; });
        require(!r.depth || (*r.depth >= 0.0f && *r.depth <= 1.0f), rw,
                [] { return "depth must lie in [0, 1]"; });
    }
    bool stencil = !s.passes.empty() || !s.rects.empty();
    require(s.passes.size() <= kMaxPasses, where, [&] {
        return fmt::format("{} passes, more than the limit of {}", s.passes.size(), kMaxPasses);
    });
    for (std::size_t i = 0; i < s.passes.size(); ++i)
        for (const std::string& name : s.passes[i].objects) {
            bool found = false;
            for (const Object& o : s.objects) found = found || o.name == name;
            require(found, where, [&] {
                return fmt::format("passes[{}] names object '{}', which the scene does not have", i,
                                   name);
            });
        }
    for (const Material& m : s.materials) {
        stencil = stencil || m.stencil.has_value() || m.line_stipple.has_value();
        require(!m.line_stipple || (m.line_stipple->factor >= 1 && m.line_stipple->factor <= 256),
                where, [] { return "a line stipple's factor must be 1..256"; });
    }
    if (!stencil) return;
    require(s.options.organisation == Organisation::Tessera, where, [&] {
        return fmt::format(
            "organisation {} has no stencil stage (passes, rects, stencil, line stipple): use "
            "tessera",
            to_string(s.options.organisation));
    });
    for (const Object& o : s.objects) {
        if (o.material >= s.materials.size() || !o.mesh) continue;  // reported below
        const bool in_pass = !s.passes.empty() || !s.rects.empty();
        const Material& m = s.materials[o.material];
        require(!((in_pass || m.stencil || m.line_stipple) && transparent(s, o)), where, [&] {
            return fmt::format(
                "object '{}' is transparent: passes, rects, the stencil test and line stipple "
                "draw opaque objects",
                o.name);
        });
    }
}

}  // namespace

void validate(const Scene& s, const std::string& where) {
    require(s.width >= 1 && s.height >= 1 && s.width <= kMaxViewport && s.height <= kMaxViewport,
            where, [&] {
                return fmt::format("viewport must be 1..{} pixels a side, not {}x{}", kMaxViewport,
                                   s.width, s.height);
            });
    require(finite(s.background), where, [] { return "background is not finite"; });
    validate(s.options, where);

    const Camera& c = s.camera;
    require(finite(c.vrp) && finite(c.vpn) && finite(c.vup) && finite(c.prp) && finite(c.umin) &&
                finite(c.umax) && finite(c.vmin) && finite(c.vmax) && finite(c.front) &&
                finite(c.back),
            where, [] { return "camera has a number that is not finite"; });
    require(length(c.vpn) > 0.0, where, [] { return "camera vpn is the zero vector"; });
    require(!parallel(glm::dvec3(c.vup), glm::dvec3(c.vpn), 1e-12), where,
            [] { return "camera vup is zero or parallel to vpn"; });
    require(c.umax > c.umin && c.vmax > c.vmin, where,
            [] { return "camera window is empty (umax <= umin or vmax <= vmin)"; });
    require(c.front > c.back, where,
            [] { return "camera front plane must lie in front of the back plane (front > back)"; });
    if (c.projection == Projection::Perspective) {
        require(c.prp.z > c.front, where, [] {
            return "camera prp must lie in front of the front plane (prp.n > front) for "
                   "perspective";
        });
    } else {
        require(c.prp.z != 0.0f, where,
                [] { return "camera prp must not lie on the view plane for parallel projection"; });
    }

    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const Light& l = s.lights[i];
        const auto lw = [&] { return fmt::format("{}: lights[{}]", where, i); };
        require(finite(l.colour) && finite(l.specular) && finite(l.ambient) && finite(l.position) &&
                    finite(l.direction) && finite(l.attenuation),
                lw, [] { return "has a number that is not finite"; });
        require(l.attenuation.x >= 0 && l.attenuation.y >= 0 && l.attenuation.z >= 0 &&
                    l.attenuation.x + l.attenuation.y + l.attenuation.z > 0,
                lw, [] { return "attenuation constants must be >= 0 and not all zero"; });
        if (l.type == LightType::Directional || l.type == LightType::Spot)
            require(length(l.direction) > 0.0, lw, [] { return "direction is the zero vector"; });
        if (l.shadow) {
            const LightShadow& sh = *l.shadow;
            require(l.type != LightType::Ambient, lw,
                    [] { return "an ambient light casts no shadow"; });
            require(sh.size >= kShadowMinSize && sh.size <= kShadowMaxSize, lw,
                    [] { return "shadow size must be 16..8192"; });
            require(sh.pcf == 1 || sh.pcf == 2 || sh.pcf == 3 || sh.pcf == 5, lw,
                    [] { return "shadow pcf must be 1, 2, 3 or 5"; });
            require(finite(sh.slope_bias) && sh.slope_bias >= 0, lw,
                    [] { return "shadow slope_bias must be finite and >= 0"; });
            require(!sh.bias || (finite(*sh.bias) && *sh.bias >= 0), lw,
                    [] { return "shadow bias must be finite and >= 0"; });
            require(!sh.near || (finite(*sh.near) && *sh.near > 0), lw,
                    [] { return "shadow near must be finite and > 0"; });
            require(!sh.bounds || (finite(sh.bounds->min) && finite(sh.bounds->max) &&
                                   glm::all(glm::lessThan(sh.bounds->min, sh.bounds->max))),
                    lw, [] { return "shadow bounds must be finite with min < max"; });
        }
    }
    if (s.fog) {
        const Fog& f = *s.fog;
        const auto fw = [&] { return fmt::format("{}: fog", where); };
        require(finite(f.start) && finite(f.end) && finite(f.density) && finite(f.colour) &&
                    finite(f.height) && finite(f.scale_height) && finite(f.up),
                fw, [] { return "has a number that is not finite"; });
        require(f.scale_height > 0, fw, [] { return "scale_height must be > 0"; });
        require(!is_zero(f.up), fw, [] { return "up must not be zero"; });
        require(f.density >= 0, fw, [] { return "density must be >= 0"; });
        require(f.mode != FogMode::Linear || f.end - f.start != 0.0f, fw,
                [] { return "linear fog's end must differ from its start"; });
        require(f.colour.r >= 0 && f.colour.g >= 0 && f.colour.b >= 0 && f.colour.r <= 1 &&
                    f.colour.g <= 1 && f.colour.b <= 1,
                fw, [] { return "colour components must lie in [0, 1]"; });
    }
    require(!s.materials.empty(), where, [] { return "scene has no materials"; });
    validate_passes(s, where);
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        const auto mw = [&] { return fmt::format("{}: materials[{}]", where, i); };
        require(finite(m.ka) && finite(m.kd) && finite(m.ks) && finite(m.n) && finite(m.od) &&
                    finite(m.os) && finite(m.alpha) && finite(m.emission),
                mw, [] { return "has a number that is not finite"; });
        require(m.n >= 0, mw, [] { return "specular exponent must be >= 0"; });
        require(m.emission.x >= 0 && m.emission.y >= 0 && m.emission.z >= 0, mw,
                [] { return "emission must be >= 0"; });
        require(m.alpha >= 0 && m.alpha <= 1, mw, [] { return "alpha must lie in [0,1]"; });
        require(finite(m.roughness) && finite(m.ior) && finite(m.smoothness) &&
                    finite(m.metalness) && finite(m.transparency),
                mw, [] { return "has a lighting-model parameter that is not finite"; });
        require(m.roughness > 0 && m.roughness <= 1, mw,
                [] { return "roughness must lie in (0,1]"; });
        require(m.ior >= 1, mw, [] { return "index of refraction must be >= 1"; });
        require(m.smoothness >= 0 && m.smoothness <= 1, mw,
                [] { return "smoothness must lie in [0,1]"; });
        require(m.metalness >= 0 && m.metalness <= 1, mw,
                [] { return "metalness must lie in [0,1]"; });
        require(m.transparency >= 0 && m.transparency <= 1, mw,
                [] { return "transparency must lie in [0,1]"; });
        require(m.line_width > 0 && m.line_width <= 255, mw,
                [] { return "line width must lie in (0,255]"; });
        require(m.point_size > 0 && m.point_size <= 255, mw,
                [] { return "point size must lie in (0,255]"; });
        if (m.environment) {
            const std::string problem = environment_problem(*m.environment);
            require(problem.empty(), mw, [&] { return problem; });
        }
    }
    // A mesh shared by many objects is checked once.
    std::vector<const Mesh*> meshes;
    meshes.reserve(s.objects.size());
    for (const Object& o : s.objects) meshes.push_back(o.mesh.get());
    std::sort(meshes.begin(), meshes.end());
    meshes.erase(std::unique(meshes.begin(), meshes.end()), meshes.end());
    std::vector<std::uint8_t> checked(meshes.size(), 0);
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Object& o = s.objects[i];
        const auto fail = [&](std::string_view what) {
            throw Error(fmt::format("{}: objects[{}]{}: {}", where, i,
                                    o.name.empty() ? "" : " (" + o.name + ")", what));
        };
        if (o.mesh == nullptr) fail("has no mesh");
        if (o.material >= s.materials.size())
            fail(fmt::format("material index {} out of range (scene has {})", o.material,
                             s.materials.size()));
        for (int col = 0; col < 4; ++col)
            if (!finite(o.transform[col])) fail("transform is not finite");
        // Normals go through the inverse transpose (section 3.1): the scene loader refuses a
        // singular composite (read_transforms), and so must a scene built in code. Relative to
        // the matrix's scale, as there.
        if (!(std::fabs(relative_determinant(o.transform)) >= kMinRelativeDeterminant))
            fail("transform is singular (it flattens space)");
        const std::size_t slot = static_cast<std::size_t>(
            std::lower_bound(meshes.begin(), meshes.end(), o.mesh.get()) - meshes.begin());
        if (checked[slot]) continue;
        checked[slot] = 1;
        const Mesh& m = *o.mesh;
        const std::size_t nv = m.positions.size();
        if (nv == 0 || (m.triangles.empty() && m.lines.empty() && m.points.empty()))
            fail("mesh is empty");
        if (nv > kMaxMeshVertices) fail("mesh has too many vertices");
        if (!m.normals.empty() && m.normals.size() != nv)
            fail("normals list length differs from positions");
        if (!m.colours.empty() && m.colours.size() != nv)
            fail("colours list length differs from positions");
        if (!m.texcoords.empty() && m.texcoords.size() != nv)
            fail("texcoords list length differs from positions");
        for (const auto& p : m.positions)
            if (!finite(p)) fail("a vertex position is not finite");
        for (const auto& n : m.normals)
            if (!finite(n)) fail("a normal is not finite");
        for (const auto& c4 : m.colours)
            if (!finite(c4)) fail("a colour is not finite");
        for (const auto& t : m.texcoords)
            if (!finite(t)) fail("a texture coordinate is not finite");
        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (m.triangles[t].v[k] >= nv)
                    fail(fmt::format("triangle {} index {} out of range (mesh has {} vertices)", t,
                                     m.triangles[t].v[k], nv));
        for (std::size_t l = 0; l < m.lines.size(); ++l)
            for (int k = 0; k < 2; ++k)
                if (m.lines[l].v[k] >= nv)
                    fail(fmt::format("line {} index {} out of range (mesh has {} vertices)", l,
                                     m.lines[l].v[k], nv));
        if (!m.line_continues.empty() && m.line_continues.size() != m.lines.size())
            fail(fmt::format("line_continues has {} flags for {} lines", m.line_continues.size(),
                             m.lines.size()));
        for (std::size_t p = 0; p < m.points.size(); ++p)
            if (m.points[p] >= nv)
                fail(fmt::format("point {} index {} out of range (mesh has {} vertices)", p,
                                 m.points[p], nv));
    }
    validate_fixed_support(s, where);
}

}  // namespace tessera
