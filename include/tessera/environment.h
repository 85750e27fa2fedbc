// Environment maps (thesis section 1.2.4, multi-pass effects): what a reflective material shows
// in its mirror direction, from a sphere map (OpenGL's GL_SPHERE_MAP) or a cube map (OpenGL's
// GL_TEXTURE_CUBE_MAP), looked up per pixel with the reflection of the eye vector.
#pragma once

#include <array>
#include <memory>

#include "tessera/texture.h"

namespace tessera {

// sphere: one image, what a mirror ball shows under a parallel camera looking down -z, looked up
// with the eye-space reflection vector; cube: six images, looked up with the world-space one.
enum class EnvironmentKind { Sphere, Cube };

struct EnvironmentMap {
    EnvironmentKind kind = EnvironmentKind::Sphere;
    // Sphere: faces[0] only. Cube: +x, -x, +y, -y, +z, -z, each face's top row at t = 0 as
    // OpenGL's cube map images are given (docs/environment-maps.md).
    std::array<std::shared_ptr<const Texture>, 6> faces;
    // Filter and level-of-detail settings of the texture entry; wrap is clamp-to-edge both ways.
    Sampler sampler;
    // The pixel's colour becomes (1 - reflectivity) * surface + reflectivity * environment.
    float reflectivity = 1.0f;
};

}  // namespace tessera
