// Every fixed limit of the pipeline, each with the reason it has the value it has. The raster
// half's fixed-point arithmetic is exact only inside these limits; the geometry half guarantees
// them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tessera {

// Sub-pixel precision of the rasterizer: screen positions snap to 1/256 pixel. 8 bits keeps
// slivers from collapsing (a triangle whose vertices all snap to one sub-pixel line has zero
// area and is skipped) and is what OpenGL implementations commonly use (llvmpipe: 8).
inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;

// The largest viewport side, kMaxViewport, is public: tessera/scene.h.

// Passes a scene may have (docs/stencil.md): each copies the scene's materials and draws its
// objects again, so the frame's triangles and materials grow with the count; a pass index fits
// DrawState's 16 bits with room to spare.
inline constexpr std::size_t kMaxPasses = 64;

// The guard band: after clipping (or, when scissoring, after clipping against these planes alone)
// every screen coordinate lies in [-kGuardBand, kGuardBand] pixels. Overflow budget of the edge
// functions, in 1/256 pixel units: a coordinate needs 15 + 8 + 1 = 24 bits, a difference of two 25,
// a product of two differences 50, the sum of two products 51, and stepping it across the screen
// another 24 at most: 52 bits < 63. int64 never overflows.
inline constexpr float kGuardBand = 32768.0f;

// Mesh vertex indices are 32-bit; 2^31 keeps every index arithmetic in int range with room left.
inline constexpr std::size_t kMaxMeshVertices = std::size_t{1} << 31;

// Chunk sides allowed. Chunks are square; the thesis uses 32 (section 4). Larger than 128 would
// make the per-thread depth chunk (chunk^2 * 8 bytes) outgrow L2.
inline constexpr int kMaxChunkSize = 128;

// The most 32-bit lanes a vector kernel uses (AVX-512: 16). A kernel's last vector along a chunk's
// row may reach past the row's end, reading and writing back unchanged what lies there; the
// per-thread chunk buffers are padded by this many elements so that it stays inside them.
inline constexpr int kMaxSimdLanes = 16;

// A Sutherland-Hodgman pass adds at most one vertex per plane: a triangle clipped by six planes
// has at most 3 + 6 = 9 vertices.
inline constexpr int kMaxClippedVertices = 9;

// The fragment pool of a chunk (section 4.2's transparent chunk): a fixed number of fragments
// per pixel of the chunk on average, so its memory is fixed per chunk whatever the screen size
// (as the thesis and Talisman intend). A chunk that needs more is rendered again in two halves,
// each with the whole pool (docs/antialiasing.md). 8 per pixel: 32x32 chunk, 8192 fragments of
// 32 bytes = 256 KiB, within L2 (1 MiB a core here); the transparent bench scene (4.7 fragments
// a pixel on average) then needs no split, where with 4 a quarter of its chunks split and made
// a third more fragments.
inline constexpr int kFragmentPoolPerPixel = 8;
// The most fragments one pixel keeps: past it, its two farthest are merged into one (where the
// fragments in front hide most of the error a merge makes).
inline constexpr int kMaxFragmentsPerPixel = 16;

// Primitive IDs are 32-bit; this one marks "no primitive" in the depth chunk.
inline constexpr std::uint32_t kNoPrimitive = 0xffffffffu;

}  // namespace tessera
