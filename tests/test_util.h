// Helpers the tests share: scratch files, catching tessera::Error messages, and coverage counts
// through the raster stages.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/setup.h"
#include "tessera/simd.h"
#include "tessera/tessera.h"

// A fresh, empty directory under the system's temporary directory, removed when the test binary
// exits.
std::string make_temp_dir();

// Writes `text` to a file called `name` in a fresh temporary directory; returns the file's path.
std::string write_temp_file(const std::string& name, const std::string& text);

// Writes `text` to `dir`/`name` (creating folders in `name` as needed); returns the path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text);

// Runs `f` and returns the message of the tessera::Error it throws. Records a test failure (and
// returns "") if it throws nothing or something else.
std::string error_message(const std::function<void()>& f);

// The path of a file in the source tree, from the repository root.
std::string source_path(const std::string& relative);

// `s` rendered with chunks of `chunk` pixels on `threads` threads (0: all).
tessera::FrameBuffer render_at(tessera::Scene s, int chunk, int threads);

// A w x h scene under a parallel camera whose window is [-1, 1]^2 of the z = 0 plane, lit by an
// ambient light of 1 alone (with ka = 1 a surface shows its colour); its one material is the
// default.
tessera::Scene parallel_ambient_scene(int w, int h);

// A scene looking level down -z from `eye` at a square of side 2 half centred `distance` ahead,
// one unlit colour (vertex colours and no normals: Ia ka C with an ambient light of 1).
struct FacingQuad {
    int width, height;
    glm::vec3 eye;
    float distance, half;
    float fovy, near_distance, far_distance;
    glm::vec4 colour;  // RGBA; alpha below 1 makes the quad transparent
    glm::vec3 background;
};
tessera::Scene facing_quad_scene(const FacingQuad& q);

// A triangle in window coordinates (pixels, y down).
using ScreenTriangle = std::array<glm::vec2, 3>;

// Per pixel of a w x h viewport, how many of `tris` cover its centre under `rule`, through setup
// and the depth check stage (depth function always: every covered pixel passes and records the
// triangle).
std::vector<int> coverage_count(const std::vector<ScreenTriangle>& tris, int w, int h,
                                tessera::FillRule rule = tessera::FillRule::TopLeft);

// The two triangles of each cell of an (n+1) x (n+1) row-major grid of vertices, the diagonal and
// the winding alternating from cell to cell, so that every edge orientation occurs.
std::vector<ScreenTriangle> grid_triangles(const std::vector<glm::vec2>& grid, int n);

// Runs `body` once per SIMD target this build and machine have (tessera/simd.h), with the
// kernels' dispatch restricted to it, then restores the best target.
void for_each_simd_target(const std::function<void()>& body);

// Each channel's bits the same, or both NaN: which of two NaNs a sum keeps (x86 keeps its first
// operand's) follows the order the compiler gives an addition's operands, in the scalar code as in
// the vector code; no output keeps a NaN's sign or payload (the frame buffer quantizes NaN to 0).
bool same_bits_or_both_nan(const glm::vec4& a, const glm::vec4& b);
