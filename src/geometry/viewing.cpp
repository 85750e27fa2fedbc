// Viewing transformation (section 3.4) and normalization to the canonical view volume (3.5.1).
// The matrices follow Foley et al. 2nd ed. section 6.5, which the thesis cites for them; the
// vertices go through the vector kernel of viewing-inl.h.
#include "geometry/viewing.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/viewing.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "geometry/viewing-inl.h"

#if HWY_ONCE
namespace tessera {

HWY_EXPORT(ViewVertices);

ViewBasis view_basis(const Camera& c) {
    const glm::vec3 n = glm::normalize(c.vpn);
    const glm::vec3 u = glm::normalize(glm::cross(c.vup, n));
    const glm::vec3 v = glm::cross(n, u);
    return {u, v, n};
}

glm::mat4 view_orientation(const Camera& c) {
    const ViewBasis b = view_basis(c);
    // Rows of the rotation are u, v, n (glm is column-major: m[col][row]).
    glm::mat4 r(1.0f);
    for (int i = 0; i < 3; ++i) {
        r[i][0] = b.u[i];
        r[i][1] = b.v[i];
        r[i][2] = b.n[i];
    }
    glm::mat4 t(1.0f);
    t[3] = glm::vec4(-c.vrp, 1.0f);
    return r * t;
}

glm::mat4 view_normalization(const Camera& c) {
    const glm::vec3 prp = c.prp;
    const float cwu = 0.5f * (c.umin + c.umax);
    const float cwv = 0.5f * (c.vmin + c.vmax);
    const float ww = c.umax - c.umin;
    const float wh = c.vmax - c.vmin;
    // Shear: the direction of projection (window centre - PRP) onto the z axis.
    const float shx = (cwu - prp.x) / prp.z;
    const float shy = (cwv - prp.y) / prp.z;
    glm::mat4 shear(1.0f);
    shear[2][0] = shx;
    shear[2][1] = shy;

    if (c.projection == Projection::Parallel) {
        glm::mat4 t(1.0f);
        t[3] = glm::vec4(-cwu, -cwv, -c.front, 1.0f);
        // Window to [-1,1]^2, front plane to z = 0, back plane to z = -1.
        const glm::mat4 s =
            glm::mat4(glm::vec4(2.0f / ww, 0, 0, 0), glm::vec4(0, 2.0f / wh, 0, 0),
                      glm::vec4(0, 0, 1.0f / (c.front - c.back), 0), glm::vec4(0, 0, 0, 1));
        // The shear acts about the view plane (n = 0); apply it before moving the front plane.
        return s * t * shear;
    }

    glm::mat4 t(1.0f);
    t[3] = glm::vec4(-prp, 1.0f);
    // After the translation the view plane lies at z = -prp.z; vrp'z is where the VRP went.
    const float vrpz = -prp.z;
    const float b = c.back;
    const float f = c.front;
    // Equation 3.3: x, y to the unit slopes of the canonical frustum, back plane to z = -1.
    const glm::mat4 s(glm::vec4(2.0f * vrpz / (ww * (vrpz + b)), 0, 0, 0),
                      glm::vec4(0, 2.0f * vrpz / (wh * (vrpz + b)), 0, 0),
                      glm::vec4(0, 0, -1.0f / (vrpz + b), 0), glm::vec4(0, 0, 0, 1));
    // Equation 3.5 and 3.4: the frustum's front plane z = zmin goes to z = 0, its apex to
    // infinity, so w = -z and clipping is against -w <= z <= 0.
    const float zmin = -(vrpz + f) / (vrpz + b);
    glm::mat4 m(1.0f);
    m[2][2] = 1.0f / (1.0f + zmin);
    m[3][2] = -zmin / (1.0f + zmin);
    m[2][3] = -1.0f;
    m[3][3] = 0.0f;
    // The shear is about the PRP, so it follows the translation.
    return m * s * shear * t;
}

ViewTransform view_transform(const Camera& c) {
    ViewTransform v;
    v.orientation = view_orientation(c);
    v.normalization = view_normalization(c);
    v.world_to_clip = v.normalization * v.orientation;
    return v;
}

void viewing_transform(std::span<const glm::vec3> world, std::span<const std::uint8_t> used,
                       const glm::mat4& world_to_clip, std::span<glm::vec4> clip) {
    HWY_DYNAMIC_DISPATCH(ViewVertices)
    (world.data(), used.data(), world.size(), world_to_clip, clip.data());
}

}  // namespace tessera
#endif  // HWY_ONCE
