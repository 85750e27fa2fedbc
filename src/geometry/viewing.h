// Viewing transformation (section 3.4) and the normalizing transformation of section 3.5.1:
// world -> view reference coordinates (VRC) -> the homogeneous canonical view volume
// -w <= x <= w, -w <= y <= w, -w <= z <= 0, in which clipping works.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

// The VRC axes in world space: n along VPN, v the part of VUP perpendicular to it, u = v x n.
struct ViewBasis {
    glm::vec3 u, v, n;
};
ViewBasis view_basis(const Camera&);

// Section 3.4: translate VRP to the origin, then rotate (u, v, n) onto (x, y, z).
glm::mat4 view_orientation(const Camera&);

// Section 3.5.1 for perspective: translate PRP to the origin, shear the window centre onto the
// z axis, scale to the canonical frustum (equation 3.3), then M (equation 3.4) maps it to the
// parallelepiped. For parallel projection: shear, translate and scale to the same volume.
glm::mat4 view_normalization(const Camera&);

struct ViewTransform {
    glm::mat4 orientation;    // world -> VRC
    glm::mat4 normalization;  // VRC -> homogeneous canonical volume
    glm::mat4 world_to_clip;  // the two composed
};
ViewTransform view_transform(const Camera&);

// Applies world_to_clip to the vertices marked in `used` (others are left untouched).
void viewing_transform(std::span<const glm::vec3> world, std::span<const std::uint8_t> used,
                       const glm::mat4& world_to_clip, std::span<glm::vec4> clip);

}  // namespace tessera
