// Differential tests of texturing: each filter, wrap and level-of-detail rule against llvmpipe
// with tessera's own mip levels uploaded (reference.cpp). Thresholds in docs/testing.md.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <random>
#include <string>

#include "differential.h"
#include "raster/texture_block.h"

namespace tessera::reference {
namespace {

// The scene with texture coordinates spanning 0..`span` remapped to -1.5..2.5: four repeats,
// mirrors or smeared edges, on both sides of the texture.
Scene with_texcoords(Scene s, float span) {
    for (Object& o : s.objects) {
        Mesh m = *o.mesh;
        for (glm::vec2& t : m.texcoords) t = t / span * 4.0f - 1.5f;
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    return s;
}

Threshold level0_threshold(TextureFilter f) {
    if (f == TextureFilter::Nearest) return kNoOutliers;  // 81.13 dB, none over
    return {53.0, 0.0125};  // 56.25 dB, 506 pixels over, all near the horizon
}
Threshold wrap_threshold(TextureFilter) { return kNoOutliers; }
// The receding plane with four repeats, each wrap: measured over the three wraps, then set a
// little below; the differences are the level selection's (docs/testing.md, item 11).
Threshold receding_threshold(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest: return kNoOutliers;  // 81.56-81.96 dB, none over
        case TextureFilter::Bilinear:
            return {44.0, 0.01};       // 45.70-46.78 dB, 390-399 pixels over (level boundaries)
        default: return {50.0, 0.02};  // 52.07-54.00 dB, 827-846 pixels over (frac(lambda))
    }
}
Threshold steep_threshold() { return {50.0, 0.005}; }  // 52.97 dB, 169 pixels over (levels)
// Anisotropic filtering: set from the measurement (docs/testing.md).
constexpr Threshold kAnisotropic{33.0, 0.21};  // 34.56 dB, 9,512 pixels (19.4%) over

// ---- textures ----------------------------------------------------------------------------------

// The gallery's receding checkerboard (24 repeats of an 8x8 checker on a 60x60 plane) under each
// filter: magnified near the eye, minified through every level towards the horizon.
class TexturedPlane : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(TexturedPlane, MatchesLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) m.sampler.filter = GetParam();
    expect_within(s, fmt::format("textured plane/{}", to_string(GetParam())),
                  textured_plane_threshold(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Reference, TexturedPlane,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// The same plane with its checker stored compressed: llvmpipe is given the decoded texels of
// every level (reference.cpp uploads Texture::texel), so this compares the sampling of blocks
// through the decoded-block cache with GL's sampling of those texels, trilinear, at the
// uncompressed threshold.
class CompressedPlane : public ::testing::TestWithParam<TextureFormat> {};

TEST_P(CompressedPlane, MatchesLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials)
        if (m.texture) m.texture = Texture::compress(m.texture, GetParam());
    expect_within(s, fmt::format("textured plane/{}", to_string(GetParam())),
                  textured_plane_threshold(TextureFilter::Trilinear));
}

INSTANTIATE_TEST_SUITE_P(Reference, CompressedPlane,
                         ::testing::Values(TextureFormat::BC1, TextureFormat::BC7),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Teeth: a renderer reading one level too coarse (lod_bias 1) must fail each filter's threshold.
TEST(ThresholdTeeth, TexturedPlaneThresholdsRejectALevelTooCoarse) {
    for (const TextureFilter f :
         {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear}) {
        Scene s = gallery_scene("checker_plane");
        s.options.threads = 1;
        for (Material& m : s.materials) m.sampler.filter = f;
        const FrameBuffer ref = render_reference(s);
        for (Material& m : s.materials) m.sampler.lod_bias = 1.0f;
        Renderer r;
        FrameBuffer ours;
        r.render(s, ours);
        const Comparison c = compare(ours, ref);
        const Threshold t = textured_plane_threshold(f);
        std::cout << fmt::format("[teeth] textured plane/{} lod_bias 1: PSNR {:.2f} dB, {} over\n",
                                 to_string(f), c.psnr, c.over);
        EXPECT_FALSE(c.psnr >= t.min_psnr && c.over_fraction() <= t.max_over) << to_string(f);
    }
}

// The same plane with the level of detail clamped to level 0 (max_lod 0): every pixel samples
// level 0, so the filters and texture coordinates are compared without the level selection.
class TexturedPlaneLevel0 : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(TexturedPlaneLevel0, MatchesLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) {
        m.sampler.filter = GetParam();
        m.sampler.max_lod = 0.0f;
    }
    expect_within(s, fmt::format("textured plane, level 0/{}", to_string(GetParam())),
                  level0_threshold(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Reference, TexturedPlaneLevel0,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Each wrap under each filter on the receding plane: texture coordinates -1.5..2.5 across it
// (four repeats of the 8x8 checker, mirrored, or the edge texels smeared), magnified near the
// eye and minified through the levels towards the horizon.
struct RecedingCase {
    TextureWrap wrap;
    TextureFilter filter;
};
class RecedingWraps : public ::testing::TestWithParam<RecedingCase> {};

TEST_P(RecedingWraps, MatchLlvmpipe) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) {
        m.sampler.wrap_s = m.sampler.wrap_t = GetParam().wrap;
        m.sampler.filter = GetParam().filter;
    }
    s = with_texcoords(s, 24.0f);  // the gallery's 0..24
    expect_within(s,
                  fmt::format("receding wrap/{} {}", to_string(GetParam().wrap),
                              to_string(GetParam().filter)),
                  receding_threshold(GetParam().filter));
}

INSTANTIATE_TEST_SUITE_P(
    Reference, RecedingWraps,
    ::testing::Values(RecedingCase{TextureWrap::Repeat, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Nearest},
                      RecedingCase{TextureWrap::Repeat, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Bilinear},
                      RecedingCase{TextureWrap::Repeat, TextureFilter::Trilinear},
                      RecedingCase{TextureWrap::Clamp, TextureFilter::Trilinear},
                      RecedingCase{TextureWrap::Mirror, TextureFilter::Trilinear}),
    [](const auto& p) {
        return fmt::format("{}_{}", to_string(p.param.wrap), to_string(p.param.filter));
    });

// The stone quad facing the camera with texture coordinates -1.5..2.5 on both axes: four
// repeats, mirrored, or the edge texels smeared, magnified bilinearly (and nearest).
struct WrapCase {
    TextureWrap wrap;
    TextureFilter filter;
};
class TextureWraps : public ::testing::TestWithParam<WrapCase> {};

TEST_P(TextureWraps, MatchLlvmpipe) {
    Scene s = gallery_scene("fig5_1_stone_quad");
    for (Material& m : s.materials) {
        m.sampler.wrap_s = m.sampler.wrap_t = GetParam().wrap;
        m.sampler.filter = GetParam().filter;
    }
    s = with_texcoords(s, 1.0f);
    expect_within(
        s, fmt::format("wrap/{} {}", to_string(GetParam().wrap), to_string(GetParam().filter)),
        wrap_threshold(GetParam().filter));
}

INSTANTIATE_TEST_SUITE_P(Reference, TextureWraps,
                         ::testing::Values(WrapCase{TextureWrap::Repeat, TextureFilter::Bilinear},
                                           WrapCase{TextureWrap::Clamp, TextureFilter::Bilinear},
                                           WrapCase{TextureWrap::Mirror, TextureFilter::Bilinear},
                                           WrapCase{TextureWrap::Repeat, TextureFilter::Nearest},
                                           WrapCase{TextureWrap::Clamp, TextureFilter::Nearest},
                                           WrapCase{TextureWrap::Mirror, TextureFilter::Nearest}),
                         [](const auto& p) {
                             return fmt::format("{}_{}", to_string(p.param.wrap),
                                                to_string(p.param.filter));
                         });

// The stone quad (two triangles) turned 75 degrees away from the camera: affine interpolation
// would bend the texture along the diagonal; both sides must interpolate perspective-correctly.
TEST(Reference, PerspectiveCorrectTexturedQuadAtASteepAngle) {
    Scene s = gallery_scene("fig5_1_stone_quad");
    for (Object& o : s.objects)
        o.transform = glm::rotate(glm::scale(glm::mat4(1.0f), {1.6f, 1.6f, 1.0f}),
                                  glm::radians(-75.0f), glm::vec3(1, 0, 0)) *
                      o.transform;
    for (Material& m : s.materials) m.sampler.filter = TextureFilter::Bilinear;
    expect_within(s, "steep textured quad", steep_threshold());
}

// The three wraps give three different pictures on the quad of the wrap tests (so that each
// test checks its own mode).
TEST(Reference, WrapModesAreToldApart) {
    auto render = [](TextureWrap w) {
        Scene s = gallery_scene("fig5_1_stone_quad");
        for (Material& m : s.materials) m.sampler.wrap_s = m.sampler.wrap_t = w;
        return render_reference(with_texcoords(s, 1.0f));
    };
    const FrameBuffer repeat = render(TextureWrap::Repeat), clamp = render(TextureWrap::Clamp),
                      mirror = render(TextureWrap::Mirror);
    EXPECT_GT(compare(repeat, clamp).over, 1000u);
    EXPECT_GT(compare(repeat, mirror).over, 1000u);
    EXPECT_GT(compare(clamp, mirror).over, 1000u);
}

// ---- more texture filters ----------------------------------------------------------------------

// The per-primitive level of detail (section 4.3.1): one lambda a triangle. The reference draws
// each triangle with GL's lambda clamped to the value it computes from the triangle's window and
// texture areas, so the filters compare without the per-pixel level selection's differences.
class PrimitiveLod : public ::testing::TestWithParam<TextureFilter> {};

TEST_P(PrimitiveLod, MatchesLlvmpipe) {
    // A receding plane wholly in front of the eye, 16 x 40 units from 2 to 42 units away,
    // tessellated finely enough that the level steps from triangle to triangle. Scissoring
    // rather than clipping: tessera takes the level of a clipped triangle per clipped piece,
    // whose texel-to-pixel ratio differs under perspective from the whole triangle's.
    Scene s = gallery_scene("checker_plane");
    Mesh plane = make_plane(16, 24);
    for (glm::vec2& t : plane.texcoords) t *= glm::vec2(8.0f, 20.0f);
    s.objects[0].mesh = std::make_shared<const Mesh>(std::move(plane));
    s.objects[0].transform = glm::translate(glm::mat4(1.0f), {0, 0, -18}) *
                             glm::rotate(glm::scale(glm::mat4(1.0f), {8, 1, 20}),
                                         glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.options.clip = ClipMode::Scissor;
    for (Material& m : s.materials) {
        m.sampler.filter = GetParam();
        m.sampler.lod = LodRule::Primitive;
    }
    // Nearest: a pixel centre within rounding of a texel boundary can pick the neighbour (2
    // pixels measured).
    const Threshold t =
        GetParam() == TextureFilter::Nearest ? Threshold{48.0, 0.0001} : kNoOutliers;
    expect_within(s, fmt::format("per-primitive lod/{}", to_string(GetParam())), t);
}

INSTANTIATE_TEST_SUITE_P(Reference, PrimitiveLod,
                         ::testing::Values(TextureFilter::Nearest, TextureFilter::Bilinear,
                                           TextureFilter::Trilinear),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Anisotropic filtering: llvmpipe's is an elliptical weighted average (Gaussian weights over the
// footprint's ellipse, after softpipe's), tessera's N trilinear probes along the major axis
// (EXT_texture_filter_anisotropic's outline). They keep the same detail sharp but do not agree
// texel for texel: the threshold is measured (docs/testing.md), and the comparison must show
// tessera's anisotropic image nearer llvmpipe's than tessera's trilinear image is.
TEST(Reference, AnisotropicFilteringOnTheRecedingPlane) {
    Scene s = gallery_scene("checker_plane");
    for (Material& m : s.materials) m.sampler.filter = TextureFilter::Anisotropic;
    expect_within(s, "textured plane/anisotropic", kAnisotropic);
    Scene trilinear = s;
    for (Material& m : trilinear.materials) m.sampler.filter = TextureFilter::Trilinear;
    trilinear.options.threads = s.options.threads = 1;
    Renderer renderer;
    FrameBuffer ours_anisotropic, ours_trilinear;
    renderer.render(s, ours_anisotropic);
    renderer.render(trilinear, ours_trilinear);
    const FrameBuffer theirs = render_reference(s);
    const Comparison near = compare(ours_anisotropic, theirs),
                     far = compare(ours_trilinear, theirs);
    std::cout << fmt::format(
        "[reference] textured plane: trilinear against llvmpipe's anisotropic: "
        "PSNR {:.2f} dB, {} pixels over 2/255\n",
        far.psnr, far.over);
    EXPECT_GT(near.psnr, far.psnr + 2.0);
    EXPECT_LT(near.over, far.over);
}

// ---- compressed blocks
// ----------------------------------------------------------------------------

// tessera's block decoders against Mesa's (util/format's S3TC and BPTC code), on random blocks:
// 128x128 texels, 1,024 blocks. BC7's blocks get their mode bits set in turn so that each of the
// eight modes (and the reserved ninth) gets a ninth of them, their partitions in turn, random
// rotations, selectors, endpoints, p-bits and indices; random BC1 colour halves take the three- and
// four-colour branches about equally. BC7's arithmetic is exact in its specification: equal. BC1's
// and BC3's interpolated values are rounded differently by llvmpipe (tessera's are libsquish's,
// texture_compress_test): 3,344 of the 16,384 BC1 texels differ by 1; 6,087 BC3 texels by 1 or, in
// alpha, 2.
struct BlockFormat {
    const char* name;
    TextureFormat format;
    unsigned gl;
    int bytes;
    int tolerance;
};

class CompressedBlocks : public ::testing::TestWithParam<BlockFormat> {};

TEST_P(CompressedBlocks, DecodeAsMesaDoes) {
    const BlockFormat f = GetParam();
    constexpr int kSide = 128, kBlocks = (kSide / 4) * (kSide / 4);
    std::mt19937 rng(17);
    std::vector<std::uint8_t> blocks(static_cast<std::size_t>(kBlocks) * f.bytes);
    for (auto& b : blocks) b = static_cast<std::uint8_t>(rng());
    if (f.format == TextureFormat::BC7)
        for (int k = 0; k < kBlocks; ++k) {
            // Mode k % 9 (its bit, after `mode` zeros; 8: none, reserved), then partition
            // (k / 9) % 64 in the partition field that follows the mode bits (modes 0-3 and 7,
            // 4 or 6 bits): every partition of every partitioned mode at least once.
            std::uint8_t* b = blocks.data() + static_cast<std::size_t>(k) * 16;
            const int mode = k % 9;
            const int bits = mode == 0 ? 4 : (mode <= 3 || mode == 7) ? 6 : 0;
            const unsigned partition = static_cast<unsigned>(k / 9) % (1u << bits);
            for (int i = 0; i <= mode && i < 8; ++i) {
                const bool one = i == mode;
                b[0] = static_cast<std::uint8_t>(one ? b[0] | 1u << i : b[0] & ~(1u << i));
            }
            for (int i = 0; i < bits; ++i) {
                const int at = mode + 1 + i;
                const auto bit = static_cast<std::uint8_t>(1u << (at % 8));
                b[at / 8] = static_cast<std::uint8_t>(partition >> i & 1 ? b[at / 8] | bit
                                                                         : b[at / 8] & ~bit);
            }
        }
    static ReferenceRenderer* renderer = new ReferenceRenderer;
    const std::vector<std::uint32_t> mesa = renderer->decode_blocks(f.gl, kSide, kSide, blocks);
    int wrong = 0;
    for (int k = 0; k < kBlocks; ++k) {
        std::uint32_t ours[16];
        decode_block(f.format, blocks.data() + static_cast<std::size_t>(k) * f.bytes, ours);
        const int bx = k % (kSide / 4), by = k / (kSide / 4);
        for (int i = 0; i < 16; ++i) {
            const std::uint32_t theirs =
                mesa[static_cast<std::size_t>(by * 4 + i / 4) * kSide + bx * 4 + i % 4];
            int d = 0;
            for (int c = 0; c < 32; c += 8)
                d = std::max(d, std::abs(int(ours[i] >> c & 0xFF) - int(theirs >> c & 0xFF)));
            if (d > f.tolerance && wrong++ < 5)
                ADD_FAILURE() << fmt::format("{} block {} texel {}: ours {:08x}, Mesa's {:08x}",
                                             f.name, k, i, ours[i], theirs);
        }
    }
    EXPECT_EQ(wrong, 0);
}

INSTANTIATE_TEST_SUITE_P(Reference, CompressedBlocks,
                         ::testing::Values(BlockFormat{"bc1", TextureFormat::BC1, 0x83F1, 8, 1},
                                           BlockFormat{"bc3", TextureFormat::BC3, 0x83F3, 16, 2},
                                           BlockFormat{"bc7", TextureFormat::BC7, 0x8E8C, 16, 0}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace tessera::reference
