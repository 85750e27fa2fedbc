// Scene input: the memory a scene will need, estimated from what is known before anything is
// allocated (triangle and vertex counts, image headers, file sizes), against the caller's limit
// (LoadOptions::max_memory, the CLI's --max-memory). The estimates are upper bounds measured on
// this pipeline (docs/scene-format.md, "Limits").
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace tessera::memory {

// A mesh vertex: position, normal, colour and texture coordinate (12 + 12 + 16 + 8 bytes).
inline constexpr std::uint64_t kBytesPerVertex = 48;
// A mesh triangle: three 32-bit indices.
inline constexpr std::uint64_t kBytesPerMeshTriangle = 12;
// A triangle drawn once in a frame: its world, lit, clipped and screen forms, its setup and its
// bin entries. Measured: a plane of 8.4 million triangles (4.2 million vertices) peaks at 2.68 GB
// rendered at 640x480, 284 bytes a drawn triangle once its mesh is taken off; rounded up.
inline constexpr std::uint64_t kFrameBytesPerTriangle = 300;
// A texture while it is decoded and its mip chain built: the decoded RGBA8 image (4 bytes a
// texel, growing by half while a JPEG is read), the chain (4/3 of 4 bytes) and two float levels
// in linear light (16 bytes a texel of level 1 and 2). Measured: a 16384^2 PNG peaks at 3.8 GB,
// 14.2 bytes a texel.
inline constexpr std::uint64_t kTextureLoadBytesPerTexel = 16;
// A texture kept for rendering: its mip chain, 4/3 of 4 bytes a texel, rounded up.
inline constexpr std::uint64_t kTextureBytesPerTexel = 6;
// An OBJ file while tinyobjloader reads it: the text twice (as read and normalised), its
// attribute arrays (under 1 byte of float per byte of text) and its index lists (12 bytes per
// corner of "f a b c", at least 2 bytes of text each); 8 bytes a byte of file is above all of it.
inline constexpr std::uint64_t kObjBytesPerFileByte = 8;
// A scene file while it is parsed: nlohmann's values (16 bytes each, plus 24 for each array and
// object and its heap block) for JSON text that spends 2 to 8 bytes on each. Measured: 24 MB of
// "[0,1,2]," positions peak at 544 MB with their mesh, 22 bytes a byte; rounded up.
inline constexpr std::uint64_t kJsonBytesPerFileByte = 24;
// A frame: RGBA8 colour and float depth per pixel, plus the pipeline's fixed buffers.
inline constexpr std::uint64_t kFrameBytesPerPixel = 8;
inline constexpr std::uint64_t kFixedFrameBytes = 64ull << 20;

// Half the machine's physical memory: a render that needs more would push other programs out or
// be killed by the kernel part way.
std::uint64_t default_limit();

// "1.5 GiB": a byte count for messages.
std::string format_bytes(std::uint64_t bytes);

// Counts estimated bytes against a limit. charge() throws tessera::Error with `where()` + ": "
// + what the limit is, when the total would pass it.
class Budget {
  public:
    explicit Budget(std::uint64_t limit) : limit_(limit) {}
    void charge(std::uint64_t bytes, const std::function<std::string()>& where);
    std::uint64_t used() const { return used_; }
    std::uint64_t limit() const { return limit_; }
    std::uint64_t remaining() const { return used_ < limit_ ? limit_ - used_ : 0; }

  private:
    std::uint64_t limit_;
    std::uint64_t used_ = 0;
};

}  // namespace tessera::memory
