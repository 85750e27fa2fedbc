// Lighting at vertices (section 3.3): world-space positions and normals, the lights and the
// material -> a colour per vertex by equations 3.1 and 3.2 (lighting/light_model.h), or under
// per-pixel shading the unlit inputs the raster half lights with. Runs after trivial reject, so
// only vertices of triangles that may be seen are lit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "geometry/types.h"
#include "lighting/light_model.h"

namespace tessera {

// Lights the vertices marked in `used`; returns how many. `colours` (per-vertex Od, may be
// empty: then the material's Od is used) and `normals` are the mesh's; a mesh without normals is
// lit by its ambient term alone.
std::uint64_t light_vertices(std::span<const glm::vec3> positions,
                             std::span<const glm::vec3> normals, std::span<const glm::vec4> colours,
                             std::span<const std::uint8_t> used, const LightingMaterial& m,
                             const LightingEnvironment& env, std::span<glm::vec4> out);
// Whether light_points takes material m under env's lights: Phong's or Blinn's model, point and
// directional lights with neither a cone nor a shadow map (what lighting-inl.h's kernel does).
bool lit_in_lanes(const LightingMaterial& m, const LightingEnvironment& env);
// light_point at n points (normals unit, od's alpha taken as light_point takes it), a vector of
// points at a time: light_point's bits at each. Only where lit_in_lanes(m, env).
void light_points(const glm::vec3* positions, const glm::vec3* normals, const glm::vec4* od,
                  std::size_t n, const LightingMaterial& m, const LightingEnvironment& env,
                  glm::vec4* out);

// The same a vertex at a time: the reference the vector kernel (lighting-inl.h) is tested
// against, and what lights the cases it leaves (other models, spot lights, shadow maps).
std::uint64_t light_vertices_reference(std::span<const glm::vec3> positions,
                                       std::span<const glm::vec3> normals,
                                       std::span<const glm::vec4> colours,
                                       std::span<const std::uint8_t> used,
                                       const LightingMaterial& m, const LightingEnvironment& env,
                                       std::span<glm::vec4> out);

// The vertices marked in `used` of a mesh with neither faces nor normals (lines and points alone,
// as a wireframe or a point cloud comes): not lit, their colour is Od (per vertex, else the
// material's) plus the emission, clamped, with alpha times the material's. Returns how many.
std::uint64_t unlit_vertices(std::span<const glm::vec4> colours, std::span<const std::uint8_t> used,
                             const LightingMaterial& m, std::span<glm::vec4> out);

// Constant (flat) shading, section 1.15: each triangle lit once, at its centroid, with its face
// normal; Od is the mean of its vertices' colours (or the material's). Writes one colour per
// triangle whose class is not Reject.
void light_faces(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                 std::span<const TriangleClass> classes, std::span<const glm::vec4> colours,
                 const LightingMaterial& m, const LightingEnvironment& env,
                 std::span<glm::vec4> out);

// What each used vertex carries into clipping: its lit colour (`lit`, from light_vertices) and
// texture coordinates; under per-pixel shading its unlit Od (alpha times the material's) with
// its world-space normal and position instead of a lit colour.
void vertex_attributes(const Mesh& mesh, const WorldMesh& world, std::span<const glm::vec4> lit,
                       std::span<const std::uint8_t> used, const LightingMaterial& m,
                       bool per_pixel, std::span<VertexAttributes> out);

}  // namespace tessera
