// Test vectors of the golden model's stages (docs/fixed-point.md, "Test vectors"): per chunk and
// per stage, each call's inputs and outputs as one line of hexadecimal integers, recorded while
// the fixed-point chunk runs, and their replay through the same stage functions.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "golden/fixed_stages.h"

namespace tessera::golden {

enum class Stage {
    Setup,
    Coverage,
    DepthCheck,
    Shade,
    TextureLevel,
    TexelAddress,
    TextureFilter,
    Blend,
    Resolve
};
inline constexpr int kStages = 9;
// The file each stage's lines go to, in a chunk's folder: "<name>.txt".
extern const std::array<const char*, kStages> kStageNames;

struct VectorLine {
    std::vector<std::int64_t> in, out;
};

// One chunk's recorded lines, stage by stage, in the order the stages ran.
struct ChunkVectors {
    bool wanted = false;
    std::array<std::vector<VectorLine>, kStages> lines;

    void setup(std::uint32_t id, const SetupInput& in, FixedPrimitive out);
    void coverage(std::uint32_t id, int px, int py, CoverageMask out);
    void depth(std::uint32_t id, int px, int py, int sample, std::int64_t stored,
               const DepthResult& out);
    void shade(std::uint32_t id, int px, int py, const FixedColour& out);
    void texture_level(std::uint32_t id, int px, int py, const FixedFootprint& out);
    void texel_address(std::uint32_t id, const FixedFootprint& in, int probe,
                       const TexelAddress& out);
    void texture_filter(std::uint32_t id, std::span<const TexelProbe> probes,
                        const FixedColour& shaded, const FixedColour& out);
    void blend(const FixedColour& opaque, std::span<const BlendFragment> in,
               const FixedColour& out);
    void resolve(std::span<const FixedColour> in, const Rgb8& out);
};

// What a frame's vectors need besides their lines: the sample pattern and the depth test.
struct VectorFrame {
    Antialias antialias = Antialias::None;
    DepthFunc depth_func = DepthFunc::Less;
    bool depth_clip = false;
};

// The chunks a frame records, indexed like the chunk grid; each chunk's worker writes only its
// own entry, so any thread count records the same lines.
struct VectorRecorder {
    VectorFrame frame;
    std::vector<ChunkVectors> chunks;
};

// The encodings the lines use, both ways (the decoders set `ok` false for a wrong field count).
std::vector<std::int64_t> encode_setup(SetupInput in);
SetupInput decode_setup(std::span<const std::int64_t> v, bool& ok);
std::vector<std::int64_t> encode_primitive(FixedPrimitive p);
FixedPrimitive decode_primitive(std::span<const std::int64_t> v, bool& ok);
std::vector<std::int64_t> encode_address(TexelAddress a);
TexelAddress decode_address(std::span<const std::int64_t> v, bool& ok);

}  // namespace tessera::golden
