// The golden model's stages (docs/fixed-point.md), each a pure function of small values so that
// a stage can be fed its recorded inputs alone (tessera vectors --check) and an HDL test bench
// can compare with the same lines. One file each, named as the thesis names the stage.
#pragma once

#include <cstdint>
#include <span>

#include "golden/fixed_types.h"
#include "raster/coverage.h"
#include "tessera/options.h"

namespace tessera::golden {

// Setup's last step (fixed_setup.cpp): the float primitive's planes to fixed point, rounded to
// nearest (ties to even), with the texture's sampling parameters of its material.
// A Fast Phong primitive (section 4.5) brings the float setup's expansion and its material's
// specular exponent.
struct SetupInput {
    Primitive primitive;
    FixedTexture texture;  // zero when untextured
    float lod_bias = 0, min_lod = 0, max_lod = 0;
    std::int32_t fast_phong = 0;
    FastPhongTerms fast{};  // zero unless fast_phong
    float specular_exponent = 1.0f;
};
// Primitive `id` of the frame with what its material and the frame's lighting give it.
SetupInput setup_input(const Primitive& p, std::uint32_t id, const ShadingContext& shading);
FixedPrimitive fixed_setup(const SetupInput& in);

// Anti-aliasing (fixed_coverage.cpp): the samples of pixel (px, py) inside the primitive.
CoverageMask fixed_coverage(const FixedPrimitive& p, const SamplePattern& s, int px, int py);

// Depth check (fixed_depth_check.cpp): the primitive's depth at sample `sample` of (px, py),
// 1.0 = 2^24, and whether it passes against the stored depth.
struct DepthResult {
    std::int64_t z = 0;
    bool pass = false;
};
DepthResult fixed_depth_check(const FixedPrimitive& p, const SamplePattern& s, DepthFunc func,
                              bool depth_clip, int px, int py, int sample, std::int64_t stored);

// Gouraud or flat shading (fixed_shade.cpp): the perspective-correct colour at (px, py); for a
// Fast Phong primitive, that colour as Od lit by fixed_fast_phong.
FixedColour fixed_shade(const FixedPrimitive& p, int px, int py);

// Fast Phong shading (fixed_fast_phong.cpp): the expansion's cosines at (px, py) and the colour
// they light Od to.
FixedColour fixed_fast_phong(const FixedFastPhong& f, const FixedColour& od, int px, int py);

// Texture level determination (fixed_texture_level.cpp): u, v and lambda at (px, py).
FixedFootprint fixed_texture_level(const FixedPrimitive& p, int px, int py);

// Texture mapping, first half (fixed_texture_map.cpp): the level(s), texels and weights of probe
// `probe` (0 .. f.taps - 1; the anisotropic filter's probes lie along its axis).
TexelAddress fixed_texel_address(const FixedTexture& t, const FixedFootprint& f, int probe = 0);
// Texture mapping, second half: the probes' fetched texels filtered, averaged, and combined with
// the shaded colour by the texture's mode.
FixedColour fixed_texture_filter(const FixedTexture& t, std::span<const TexelProbe> probes,
                                 const FixedColour& shaded);

// Alpha blending (fixed_blend.cpp): one sample's fragments (any order; sorted here by depth, then
// colour) composited front to back over the opaque colour. Returns RGB, 1.0 = 2^16.
struct BlendFragment {
    std::int64_t z = 0;
    FixedColour colour;
};
FixedColour fixed_blend(const FixedColour& opaque, std::span<const BlendFragment> fragments);

// Frame buffer (fixed_blend.cpp): a pixel's samples averaged and quantized to 8 bits.
struct Rgb8 {
    std::int64_t r = 0, g = 0, b = 0;
};
Rgb8 fixed_resolve(std::span<const FixedColour> samples);

// The alpha blending uses: alpha 1.0 = 2^16 to 8 bits, rounded to nearest.
inline std::int64_t alpha8(std::int64_t a16) {
    return (a16 * kAlphaMax + kColourOne / 2) >> kColourBits;
}

}  // namespace tessera::golden
