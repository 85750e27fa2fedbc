// Trivial accept/reject and clipping of line segments (sections 3.2 and 3.5 for Tayra's lines):
// a segment both of whose ends lie outside one plane of the view volume is dropped; one crossing
// a plane of the clipping mode (clip.h's ClipPlanes: the view volume, or when scissoring the
// front plane and the guard band) is cut where it crosses, parametrically, in the corners'
// (world) space in double as triangles are. Consumes outcodes and world positions, produces
// index pairs into the object's vertices (new ends appended to them).
#pragma once

#include <cstdint>
#include <span>

#include "geometry/types.h"

namespace tessera {

// A segment after clipping: indices into the object's clip-space vertices, and the index of the
// mesh line it is (or is the visible part of).
struct IndexLine {
    std::uint32_t v[2];
    std::uint32_t source;
};

struct LineClipCounters {
    std::uint64_t rejected = 0;  // both ends outside one plane, or clipped to nothing
    std::uint64_t clipped = 0;   // cut by a plane
};

// Marks the ends of every segment that trivial reject does not drop in `used` (which trivial
// reject of the triangles has cleared and filled before).
void mark_line_vertices(std::span<const Line> lines, std::span<const std::uint8_t> codes,
                        std::span<std::uint8_t> used);

// The segments that may be seen, clipped, into `out` (cleared first). Vertex data as for
// clip_object: `world` positions, `clip` coordinates, `attributes`; new ends appended to `clip`,
// `used` and `attributes`.
LineClipCounters clip_lines(std::span<const Line> lines, std::span<const std::uint8_t> codes,
                            std::span<const glm::vec3> world, const ClipPlanes& planes,
                            FrameVector<glm::vec4>& clip, FrameVector<std::uint8_t>& used,
                            FrameVector<VertexAttributes>& attributes, FrameVector<IndexLine>& out);

}  // namespace tessera
