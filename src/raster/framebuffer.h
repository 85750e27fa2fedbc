// Frame buffer (section 4.9): finished chunks -> the image. The frame buffer's format is RGBA8,
// colours quantized with rounding and stored as computed (no gamma), as fixed-function OpenGL
// stores them; depth is 32-bit float.
#pragma once

#include <cstdint>

#include "raster/types.h"

namespace tessera {

// A colour channel in [0,1] to 8 bits, rounding to nearest; NaN (which shading can make from
// finite but extreme input) is 0, as below zero.
inline std::uint32_t quantize(float c) {
    c = c > 0.0f ? (c > 1.0f ? 1.0f : c) : 0.0f;
    return static_cast<std::uint32_t>(c * 255.0f + 0.5f);
}

inline std::uint32_t pack_rgba8(const glm::vec4& c) {
    return quantize(c.r) | quantize(c.g) << 8 | quantize(c.b) << 16 | quantize(c.a) << 24;
}

// A finished chunk: its colours quantized, its depths (one per pixel, laid out as the chunk is)
// copied.
void write_chunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb);

// write_chunk's depth half alone, for a chunk whose colours shading wrote to the frame itself
// (shade_chunk_to_frame, shade.h).
void write_chunk_depth(const ChunkRect& rect, const float* depth, const FrameTarget& fb);

// A chunk no primitive touches: the background colour and the cleared depth (1), directly.
void write_empty_chunk(const ChunkRect& rect, const glm::vec4& background, const FrameTarget& fb);

// The outputs besides colour (docs/outputs.md): what a primitive stands for in the scene, kept
// beside the frame's primitives (same index) only in frames that ask for outputs.
struct PrimitiveSource {
    std::uint32_t object;    // 1-based index into Scene::objects
    std::uint32_t triangle;  // 1-based index into that object's Mesh::triangles (clipping's
                             // pieces keep their triangle's)
    glm::vec3 normal;        // world-space unit normal of the whole triangle, by its winding
};

// Where a frame's outputs go and how window depth becomes eye depth. A null image is not
// requested. Built once per frame; every chunk reads it and writes only its own pixels.
struct OutputTarget {
    const Primitive* primitives;
    const PrimitiveSource* sources;
    // Window coordinates (x, y in pixels, depth in [0,1]) -> view reference coordinates: eye
    // depth is the distance from the plane of the projection reference point along -VPN.
    glm::dmat4 window_to_vrc;
    double prp_n;           // the projection reference point's n coordinate in VRC
    glm::dvec3 prp;         // the projection reference point in VRC
    float* eye_depth;       // width * height; +inf where nothing was drawn
    std::uint32_t* object;  // width * height; 0 where nothing was drawn
    std::uint32_t* primitive;
    float* normal;                   // width * height * 3; 0 where nothing was drawn
    std::uint32_t* coverage_object;  // width * height * 2 (FrameBuffer::coverage_object)
    float* coverage;                 // width * height * 2
    int width, height;
};

// A chunk's outputs from its depth chunk, after the depth check: each pixel describes the opaque
// primitive most of its samples show (ties to the earlier primitive, and to a primitive over the
// background), its depth taken at the pixel centre. With one sample a pixel that is simply the
// primitive the depth check kept, at the depth it kept.
void write_chunk_outputs(const DepthChunk& dc, const OutputTarget& out);

// A chunk no primitive touches: background in every output.
void write_empty_chunk_outputs(const ChunkRect& rect, const OutputTarget& out);

}  // namespace tessera
