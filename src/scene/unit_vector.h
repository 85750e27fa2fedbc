// Scene input: unit vectors of finite float vectors of any size (directions, normals, the
// look-at frame). The squared length of [0, 0, 1e20] overflows float and that of [1e-30, 0, 0]
// underflows; there the vector is normalised in double. Elsewhere the float formula the loaders
// have always used is kept, so that every image that rendered before keeps its bits.
#pragma once

#include <cmath>
#include <glm/glm.hpp>

namespace tessera {

// Whether |v|^2 is a normal float, so the float formulas below are exact to rounding.
inline bool float_length_is_safe(glm::vec3 v) {
    const float q = glm::dot(v, v);
    return std::isnormal(q);
}

inline glm::vec3 unit_in_double(glm::vec3 v) {
    const glm::dvec3 d(v);
    return glm::vec3(d / glm::length(d));
}

// As glm::normalize (v times the inverse square root of |v|^2); the zero vector stays zero.
inline glm::vec3 normalized(glm::vec3 v) {
    if (float_length_is_safe(v)) return glm::normalize(v);
    return v == glm::vec3(0.0f) ? v : unit_in_double(v);
}

// As v / |v|; the zero vector stays zero.
inline glm::vec3 divided_by_length(glm::vec3 v) {
    if (float_length_is_safe(v)) return v / glm::length(v);
    return v == glm::vec3(0.0f) ? v : unit_in_double(v);
}

}  // namespace tessera
