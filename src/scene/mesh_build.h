// Helpers the mesh sources share (generators, OBJ models, inline meshes in scene files): smooth
// normals, the triangle counts the generators will produce (known before they allocate) and model
// loading within a memory budget.
#pragma once

#include <cstdint>

#include "scene/memory_budget.h"
#include "tessera/loaders.h"
#include "tessera/scene.h"

namespace tessera {

// Smooth vertex normals, each the angle-weighted sum of the normals of the triangles around the
// vertex (Thürmer and Wüthrich), so a vertex's normal does not depend on how the faces around it
// are split into triangles. A vertex no (non-degenerate) triangle uses gets (0, 0, 1).
void compute_smooth_normals(Mesh& mesh);

// Triangle counts of the generators for the given parameters, valid or not (negative counts 0).
std::uint64_t plane_triangles(int nx, int ny);
std::uint64_t cube_triangles(int subdivisions);
std::uint64_t sphere_triangles(int stacks, int slices);
std::uint64_t cone_triangles(int slices, bool cap);
std::uint64_t cylinder_triangles(int slices, bool caps);
std::uint64_t torus_triangles(int major_segments, int minor_segments);

// load_obj(), load_gltf() and load_model() charging `budget` for the file and its textures
// before they are read.
LoadedModel load_obj_within(const std::string& path, memory::Budget& budget);
LoadedModel load_gltf_within(const std::string& path, memory::Budget& budget);
LoadedModel load_model_within(const std::string& path, memory::Budget& budget);

}  // namespace tessera
