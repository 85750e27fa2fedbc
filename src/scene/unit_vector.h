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

// Tests and turns of directions in double: |[1e20, 0, 0]|^2 overflows float, and with it every
// such test made in float.
inline bool is_zero(glm::vec3 v) { return !(glm::length(glm::dvec3(v)) > 0.0); }

// Whether x and y (neither zero) are parallel within `tolerance` (the sine of the angle).
inline bool parallel(glm::dvec3 x, glm::dvec3 y, double tolerance) {
    return !(glm::length(glm::cross(x, y)) > tolerance * glm::length(x) * glm::length(y));
}

// x turned by `radians` about the unit axis k (Rodrigues; counter-clockwise looking down k).
inline glm::dvec3 rotated(glm::dvec3 x, glm::dvec3 k, double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    return x * c + glm::cross(k, x) * s + k * glm::dot(k, x) * (1.0 - c);
}

}  // namespace tessera
