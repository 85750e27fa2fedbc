// A planar quadrilateral as a mesh, for tests that need a few flat faces with known corners
// (shadow_scene.h and reference/shadow_reference_test.cpp).
#pragma once

#include <memory>

#include "tessera/scene.h"

namespace tessera {

// Corners q[0..3] counter-clockwise seen from the front: two triangles, the face normal at every
// vertex.
inline std::shared_ptr<Mesh> flat_quad(const glm::vec3 (&q)[4]) {
    auto m = std::make_shared<Mesh>();
    const glm::vec3 n = glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));
    for (const glm::vec3& p : q) {
        m->positions.push_back(p);
        m->normals.push_back(n);
    }
    m->triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    return m;
}

}  // namespace tessera
