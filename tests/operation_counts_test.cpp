// The instrumented model (docs/architecture-model.md) on hand-counted scenes: trip counts
// derived here from the algorithms' definitions (pixel centres inside edges, bounding boxes,
// chunk rectangles), and the thesis's formulas evaluated on them by hand.
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "model/texture_cache.h"
#include "model/texture_trace.h"
#include "tessera/tessera.h"

namespace tessera {
namespace {

constexpr int kSize = 64;  // viewport side, pixels

// A triangle with its corners at the given pixel positions (y down), in the plane z = 0 seen
// from z = 10 with a 60-degree field of view: one world unit is h / 2 / (10 tan 30deg) pixels.
// A corner on the screen's edge (pixel coordinate 0) would lie on a frustum plane, and whether
// clipping cuts it would hang on the last bit of tan (a library's against the compiler's folded
// constant): such a corner is kept 1/1000 pixel inside, which moves no pixel centre across an
// edge.
glm::vec3 pixel_to_world(glm::vec2 p) {
    const float s = kSize / 2.0f / (10.0f * std::tan(glm::radians(30.0f)));
    const auto inside = [](float v) { return v == 0.0f ? 1e-3f : v; };
    return {(inside(p.x) - kSize / 2.0f) / s, (kSize / 2.0f - inside(p.y)) / s, 0.0f};
}

Mesh pixel_triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    Mesh m;
    for (const glm::vec2 p : {a, b, c}) m.positions.push_back(pixel_to_world(p));
    m.normals.assign(3, {0, 0, 1});
    m.triangles = {{{0, 1, 2}}};
    return m;
}

// The square of pixels [x0, x1) x [y0, y1), textured once over: u along x, v along y.
Mesh pixel_square(float x0, float y0, float x1, float y1) {
    Mesh m;
    for (const glm::vec2 p : {glm::vec2{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}})
        m.positions.push_back(pixel_to_world(p));
    m.normals.assign(4, {0, 0, 1});
    m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
    return m;
}

Scene scene_of(std::initializer_list<Mesh> meshes, int chunk_size = 32) {
    Scene s;
    s.width = s.height = kSize;
    s.camera = look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 60.0f, 1.0f, 1.0f, 100.0f);
    Light amb;  // ambient only: no light source, so no lighting evaluations
    amb.type = LightType::Ambient;
    amb.colour = {1, 1, 1};
    s.lights = {amb};
    s.options.chunk_size = chunk_size;
    s.options.counters = true;
    for (const Mesh& m : meshes)
        s.objects.push_back({"t", std::make_shared<const Mesh>(m), glm::mat4(1.0f), 0});
    return s;
}

// Triangle A: (0,0), (16,0), (0,32). Its long edge 2x + y = 32 meets no pixel centre
// (2(i + 1/2) + (j + 1/2) is never an integer), so the centres inside are those with
// 2i + j <= 30: 31 - 2i of them in column i = 0..15, 256 in all (its area). Its box: pixels
// 0..15 by 0..31 (512), 32 scan lines. Triangle B: (0,0), (32,0), (0,16), the mirror image.
Mesh triangle_a() { return pixel_triangle({0, 0}, {0, 32}, {16, 0}); }
Mesh triangle_b() { return pixel_triangle({0, 0}, {0, 16}, {32, 0}); }

const StageOps& row(const OperationTable& t, OpStage s) { return t[static_cast<int>(s)]; }

RenderOutputs with_pixel_figures() {
    RenderOutputs o;
    o.pixel_figures = true;
    return o;
}

TEST(OperationCounts, OneTriangleInOneChunk) {
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(scene_of({triangle_a()}), fb);
    ASSERT_TRUE(st.counters);
    EXPECT_EQ(st.vertices_transformed, 3u);
    EXPECT_EQ(st.work.normals_transformed, 3u);
    EXPECT_EQ(st.work.vertices_viewed, 3u);
    EXPECT_EQ(st.work.light_evaluations, 0u);
    EXPECT_EQ(st.work.primitives_set_up, 1u);
    EXPECT_EQ(st.work.planes_set_up, 6u);  // depth, 1/w, RGBA (Gouraud, untextured)
    EXPECT_EQ(st.bin_entries, 1u);
    EXPECT_EQ(st.work.chunk_rows_crossed, 1u);
    EXPECT_EQ(st.work.chunks_tested, 0u);  // inside one chunk's box: listed without a test
    EXPECT_EQ(st.work.scan_lines, 32u);
    EXPECT_EQ(st.work.box_pixels, 16u * 32u);
    EXPECT_EQ(st.pixels_rasterized, 256u);
    EXPECT_EQ(st.pixels_shaded, 256u);
    EXPECT_EQ(st.work.frame_pixels, std::uint64_t{kSize} * kSize);

    const OperationTable t = operation_table(st);
    // 3.1.2: 9A 9M per vertex and as many again per normal.
    EXPECT_EQ(row(t, OpStage::Modeling).thesis, (Ops{54, 54}));
    // 3.2.1: 2A 1M per vertex.
    EXPECT_EQ(row(t, OpStage::TrivialReject).thesis, (Ops{6, 3}));
    // 3.6.3: 9A 9M 1D per vertex.
    EXPECT_EQ(row(t, OpStage::Viewport).thesis, (Ops{27, 27, 3}));
    // 4.1.2: 3D per primitive, 4A 1M per chunk row crossed (one), 1A per chunk (one).
    EXPECT_EQ(row(t, OpStage::Binning).thesis, (Ops{5, 1, 3}));
    // 4.2.2: 3D 6A per primitive, 5A 3D per scan line (32), 1A per pixel (256).
    EXPECT_EQ(row(t, OpStage::DepthCheck).thesis, (Ops{6 + 5 * 32 + 256, 0, 3 + 3 * 32}));
    // 4.4.2: 12D 24A per primitive, 24A 12D per scan line, 4A per pixel.
    EXPECT_EQ(row(t, OpStage::Shade).thesis, (Ops{24 + 24 * 32 + 4 * 256, 0, 12 + 12 * 32}));
    // Untextured, opaque: nothing for texturing or blending on either side.
    EXPECT_EQ(row(t, OpStage::TextureMap).ours.total(), 0u);
    EXPECT_EQ(row(t, OpStage::Blend).ours.total(), 0u);
    EXPECT_EQ(row(t, OpStage::Blend).thesis.total(), 0u);
    // tessera's depth check tests every pixel of the box: one z multiplication each, one per
    // scan line for z's row term and two for each of the three edges at the row's start.
    EXPECT_EQ(row(t, OpStage::DepthCheck).ours.mul, 512u + 32u * 7u);
}

TEST(OperationCounts, OneTriangleOverEightSmallChunks) {
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(scene_of({triangle_a()}, 8), fb);
    // Its box spans chunk columns 0-1 and rows 0-3: 8 chunks tested, 4 rows crossed. Chunk
    // (cx, cy) is listed when its rectangle of pixel centres reaches 2x + y < 32, i.e. at its
    // corner (8cx + 1/2, 8cy + 1/2): 16cx + 8cy + 3/2 < 32, so cy <= 3 for cx = 0, cy <= 1 for
    // cx = 1.
    EXPECT_EQ(st.work.chunks_tested, 8u);
    EXPECT_EQ(st.work.chunk_rows_crossed, 4u);
    EXPECT_EQ(st.bin_entries, 6u);
    // Each listed chunk lies inside the box: 8 scan lines and 64 pixels each.
    EXPECT_EQ(st.work.scan_lines, 6u * 8u);
    EXPECT_EQ(st.work.box_pixels, 6u * 64u);
    EXPECT_EQ(st.pixels_rasterized, 256u);
    const OperationTable t = operation_table(st);
    EXPECT_EQ(row(t, OpStage::Binning).thesis, (Ops{4 * 4 + 6, 4, 3}));
    EXPECT_EQ(row(t, OpStage::DepthCheck).thesis, (Ops{6 * 6 + 5 * 48 + 256, 0, 3 * 6 + 3 * 48}));
}

TEST(OperationCounts, TwoOverlappingTriangles) {
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(scene_of({triangle_a(), triangle_b()}), fb);
    // B (drawn second, at the same depth) fails the "less" test where A is: the centres inside
    // both, 2i + j <= 30 and i + 2j <= 30, counted here.
    std::uint64_t both = 0;
    for (int i = 0; i < 32; ++i)
        for (int j = 0; j < 32; ++j) both += 2 * i + j <= 30 && i + 2 * j <= 30;
    EXPECT_EQ(st.pixels_rasterized, 512u);
    EXPECT_EQ(st.pixels_depth_passed, 512u - both);
    EXPECT_EQ(st.pixels_shaded, 512u - both);
    EXPECT_EQ(st.bin_entries, 2u);
    EXPECT_EQ(st.work.scan_lines, 32u + 16u);
    EXPECT_EQ(st.work.box_pixels, 2u * 512u);
    const OperationTable t = operation_table(st);
    EXPECT_EQ(row(t, OpStage::DepthCheck).thesis, (Ops{2 * 6 + 5 * 48 + 512, 0, 2 * 3 + 3 * 48}));
    EXPECT_EQ(row(t, OpStage::Shade).thesis,
              (Ops{2 * 24 + 24 * 48 + 4 * (512 - both), 0, 2 * 12 + 12 * 48}));
}

TEST(OperationCounts, OneTransparentTriangle) {
    Scene s = scene_of({triangle_a()});
    s.materials[0].alpha = 0.5f;
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(s, fb);
    // One fragment per covered pixel, each covering the pixel's one sample.
    EXPECT_EQ(st.fragments_made, 256u);
    EXPECT_EQ(st.fragments_shaded, 256u);
    EXPECT_EQ(st.work.fragments_composited, 256u);
    EXPECT_EQ(st.work.scan_lines, 32u);
    EXPECT_EQ(st.work.samples_tested, 0u);  // no anti-aliasing
    const OperationTable t = operation_table(st);
    // 4.8.2: 3M 5A per fragment.
    EXPECT_EQ(row(t, OpStage::Blend).thesis, (Ops{5 * 256, 3 * 256}));
}

TEST(OperationCounts, AntiAliasingTestsEverySampleOfTheBox) {
    Scene s = scene_of({triangle_a()});
    s.options.antialias = Antialias::ABuffer16;
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(s, fb);
    // The box grows by the samples' reach past the pixel centres: pixels whose samples the
    // edges may reach. At least the centres' box, 16 samples at each of its pixels.
    EXPECT_GE(st.work.box_pixels, 512u);
    EXPECT_EQ(st.work.samples_tested, 16u * st.work.box_pixels);
}

// Counting reads the stages' bounds only: the image is the same bits with it on or off.
TEST(OperationCounts, CountingChangesNoBit) {
    for (int textured = 0; textured < 2; ++textured)
        for (Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
            Mesh a = triangle_a();
            a.texcoords = {{0, 0}, {0, 1}, {1, 0}};
            Scene s = scene_of({a, triangle_b()}, 16);
            if (textured) s.materials[0].texture = make_procedural_texture("checker", 64);
            s.materials.push_back(s.materials[0]);
            s.materials[1].alpha = 0.4f;
            s.objects[1].material = 1;
            s.options.antialias = aa;
            Renderer r;
            FrameBuffer on, off;
            r.render(s, on, with_pixel_figures());
            s.options.counters = false;
            const Stats st = r.render(s, off);
            EXPECT_FALSE(st.counters);
            EXPECT_EQ(st.work.scan_lines, 0u);
            ASSERT_EQ(on.rgba.size(), off.rgba.size());
            EXPECT_EQ(std::memcmp(on.rgba.data(), off.rgba.data(), on.rgba.size()), 0);
            EXPECT_EQ(std::memcmp(on.depth.data(), off.depth.data(), on.depth.size() * 4), 0);
        }
}

// A cache of 4 lines of 16 bytes, 2 ways (2 sets: even lines in set 0, odd in set 1), worked by
// hand. Addresses 0, 16, 32, 0, 64, 32, 16, 8: lines 0, 1, 2, 0, 4, 2, 1, 0.
TEST(TextureCacheModel, HandWorkedSequence) {
    TextureCacheModel c(64, 16, 2);
    // line 0: miss, set 0 = {0}. line 1: miss, set 1 = {1}. line 2: miss, set 0 = {2, 0}.
    // line 0: hit, set 0 = {0, 2}. line 4: miss, evicts 2 (least recent): set 0 = {4, 0}.
    // line 2: miss, evicts 0: set 0 = {2, 4}. line 1: hit. address 8 is line 0: miss.
    const bool expected[] = {false, false, false, true, false, false, true, false};
    const std::uint64_t addresses[] = {0, 16, 32, 0, 64, 32, 16, 8};
    for (int i = 0; i < 8; ++i) EXPECT_EQ(c.access(addresses[i]), expected[i]) << i;
    EXPECT_EQ(c.hits(), 2u);
    EXPECT_EQ(c.misses(), 6u);
    // Direct-mapped (1 way), 4 sets: lines 0 and 4 share set 0 and evict each other.
    TextureCacheModel d(64, 16, 1);
    for (const std::uint64_t a : {0, 64, 0, 64, 16}) d.access(a);
    EXPECT_EQ(d.hits(), 0u);
    EXPECT_EQ(d.access(16), true);
}

// The model's texel addresses are the texels the sampler reads: as many as its own count, for
// every filter; a magnified texture's texels are shared between pixels, so a chunk reads fewer
// distinct texels and lines than texel reads.
TEST(OperationCounts, TextureTraceReadsWhatTheSamplerReads) {
    for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Bilinear,
                                 TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        Mesh m = triangle_a();
        m.texcoords = {{0, 0}, {0, 1}, {1, 0}};
        Scene s = scene_of({m});
        s.materials[0].texture = make_procedural_texture("checker", 8);  // magnified: texels shared
        s.materials[0].sampler.filter = filter;
        Renderer r;
        FrameBuffer fb;
        const Stats st = r.render(s, fb);
        std::uint64_t texels = 0, distinct = 0, lines = 0, hits = 0, misses = 0;
        for (const ChunkFigures& c : st.chunk_figures) {
            texels += c.texels;
            distinct += c.distinct_texels;
            lines += c.distinct_lines;
            hits += c.cache_hits;
            misses += c.cache_misses;
        }
        EXPECT_GT(st.texels_fetched, 0u);
        EXPECT_EQ(texels, st.texels_fetched) << to_string(filter);
        EXPECT_EQ(hits + misses, texels);
        EXPECT_LT(distinct, texels);
        // A 64-byte line holds 16 texels: at least distinct / 16 lines, at most one a texel.
        EXPECT_GE(lines * 16, distinct);
        EXPECT_LE(lines, distinct);
        // Misses at least the distinct lines (a cold cache), 16-KiB cache: at most a few more.
        EXPECT_GE(misses, lines);
    }
}

// The thesis's anti-aliasing figure (4.6.2) on triangle A with 16 samples at ((c + 1/2) / 4,
// (r + 1/2) / 4) of each pixel. A sample is inside when 2x + y <= 32 (the other two edges lie on
// pixel borders, outside every sample's reach): in eighths of a pixel, 2X + Y <= 256, never equal
// (2X + Y is odd). A pixel is partially covered when some of its samples are inside, not all.
TEST(OperationCounts, AntiAliasingPartiallyCoveredPixelsByHand) {
    std::uint64_t partial = 0;
    std::vector<unsigned> touched(std::size_t{kSize} * kSize);  // some sample inside
    for (int i = 0; i < kSize; ++i)
        for (int j = 0; j < kSize; ++j) {
            int in = 0;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    in += 2 * (8 * i + 2 * c + 1) + 8 * j + 2 * r + 1 <= 256;
            partial += in > 0 && in < 16;
            touched[std::size_t(j) * kSize + i] = in > 0;
        }
    EXPECT_EQ(partial, 32u);  // 2i + j = 30 or 31, 16 pixels each
    Scene s = scene_of({triangle_a()});
    s.options.antialias = Antialias::ABuffer16;
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(s, fb, with_pixel_figures());
    EXPECT_EQ(st.work.partial_pixels, partial);
    EXPECT_EQ(st.work.partial_subpixels, 16 * partial);
    // Depth complexity with samples: the pixels with a sample inside, as the depth check counts.
    for (std::size_t o = 0; o < touched.size(); ++o)
        ASSERT_EQ(fb.pixel_figures.covered[o], touched[o]) << o;
    EXPECT_EQ(std::accumulate(touched.begin(), touched.end(), std::uint64_t{0}),
              st.pixels_rasterized);
    // 2A 1D per partially covered pixel, at most 8A 4D per sub-pixel of it.
    EXPECT_EQ(row(operation_table(st), OpStage::AntiAlias).thesis,
              (Ops{2 * partial + 8 * 16 * partial, 0, partial + 4 * 16 * partial}));
    // Without anti-aliasing no pixel is partial.
    s.options.antialias = Antialias::None;
    EXPECT_EQ(r.render(s, fb).work.partial_pixels, 0u);
}

// Triangle A under Fast Phong with one point light: its 256 pixels are shaded by Fast Phong, one
// light each; the thesis's figure is 4.5.2's (3D, nine dot products of 3M 2A and a square root
// for the primitive; 5A for the intensity and 3M 2A for the colour at each pixel), Gouraud's
// 4.4.2 for nothing else. Under Phong no pixel is Fast Phong's.
TEST(OperationCounts, FastPhongTriangleByHand) {
    Scene s = scene_of({triangle_a()});
    Light point;
    point.position = {0, 0, 5};
    s.lights.push_back(point);
    s.options.shading = Shading::FastPhong;
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(s, fb);
    EXPECT_EQ(st.pixels_shaded, 256u);
    EXPECT_EQ(st.pixels_fast_phong, 256u);
    EXPECT_EQ(st.work.fast_phong_primitives, 1u);
    EXPECT_EQ(st.work.fast_phong_light_evaluations, 256u);
    EXPECT_EQ(st.work.pixel_light_evaluations, 0u);
    EXPECT_EQ(row(operation_table(st), OpStage::Shade).thesis,
              (Ops{18 + 256 * (5 + 2), 27 + 256 * 3, 3, 1}));
    s.options.shading = Shading::Phong;
    const Stats phong = r.render(s, fb);
    EXPECT_EQ(phong.pixels_fast_phong, 0u);
    EXPECT_EQ(phong.work.pixel_light_evaluations, 256u);
    EXPECT_EQ(row(operation_table(phong), OpStage::Shade).thesis,
              (Ops{24 + 24 * 32 + 4 * 256, 0, 12 + 12 * 32}));
}

// Per pixel, two overlapping opaque triangles: depth complexity 2 exactly where both hold a
// pixel centre (2i + j <= 30 and i + 2j <= 30), 1 where one does; A's box (16 x 32) and B's
// (32 x 16) both test the 16 x 16 pixels at the origin; one colour is shaded where either
// covers, so lazy shading saves one colour at each pixel of the overlap.
TEST(PixelFigures, TwoOverlappingTrianglesByHand) {
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(scene_of({triangle_a(), triangle_b()}, 16), fb, with_pixel_figures());
    const PixelFigures& f = fb.pixel_figures;
    ASSERT_EQ(f.width, kSize);
    ASSERT_EQ(f.covered.size(), std::size_t{kSize} * kSize);
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
            const std::size_t o = f.index(i, j);
            const unsigned a = 2 * i + j <= 30, b = i + 2 * j <= 30;
            const unsigned box = (i < 16 && j < 32) + (i < 32 && j < 16);
            ASSERT_EQ(f.covered[o], a + b) << i << "," << j;
            ASSERT_EQ(f.tested[o], box) << i << "," << j;
            ASSERT_EQ(f.shaded[o], a | b) << i << "," << j;
            ASSERT_EQ(f.fragments[o], 0u);
            ASSERT_TRUE(std::isnan(f.lambda[o]));
        }
    // The per-pixel maps add up to the frame's counts.
    EXPECT_EQ(std::accumulate(f.covered.begin(), f.covered.end(), std::uint64_t{0}),
              st.pixels_rasterized);
    EXPECT_EQ(std::accumulate(f.tested.begin(), f.tested.end(), std::uint64_t{0}),
              st.work.box_pixels);
    // Not asked for, they are not collected.
    r.render(scene_of({triangle_a(), triangle_b()}, 16), fb);
    EXPECT_EQ(fb.pixel_figures.width, 0);
    EXPECT_TRUE(fb.pixel_figures.covered.empty());
}

// The frame's per-pixel figures, rendered into `fb` (which holds them).
const PixelFigures& pixel_figures_of(const Scene& s, FrameBuffer& fb) {
    Renderer r;
    r.render(s, fb, with_pixel_figures());
    return fb.pixel_figures;
}

// Both triangles transparent: each covered pixel centre makes a fragment (transparent primitives
// are tested against the opaque surface only), so fragments per pixel = primitives covering it,
// and each fragment is shaded once.
TEST(PixelFigures, FragmentsPerPixelByHand) {
    Scene s = scene_of({triangle_a(), triangle_b()});
    s.materials[0].alpha = 0.5f;
    FrameBuffer fb;
    const PixelFigures& f = pixel_figures_of(s, fb);
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
            const std::size_t o = f.index(i, j);
            const unsigned n = (2 * i + j <= 30) + (i + 2 * j <= 30);
            ASSERT_EQ(f.fragments[o], n) << i << "," << j;
            ASSERT_EQ(f.shaded[o], n) << i << "," << j;
            ASSERT_EQ(f.covered[o], n) << i << "," << j;
        }
}

// A 32 x 32-pixel square carrying a 128 x 128 texture once: 4 texels a pixel along each axis, so
// the level of detail is log2 4 = 2 at every pixel it covers (the square faces the camera: the
// derivatives are the same everywhere), on the opaque path and on the fragment path.
TEST(PixelFigures, MipLevelIsLog2OfTexelsPerPixel) {
    for (const bool transparent : {false, true}) {
        Scene s = scene_of({pixel_square(16, 16, 48, 48)});
        s.materials[0].texture = make_procedural_texture("checker", 128);
        if (transparent) s.materials[0].alpha = 0.5f;
        FrameBuffer fb;
        const PixelFigures& f = pixel_figures_of(s, fb);
        for (int j = 0; j < kSize; ++j)
            for (int i = 0; i < kSize; ++i) {
                const float l = f.lambda[f.index(i, j)];
                if (i >= 16 && i < 48 && j >= 16 && j < 48)
                    ASSERT_NEAR(l, std::log2(128.0f / 32.0f), 1e-3f) << i << "," << j;
                else
                    ASSERT_TRUE(std::isnan(l)) << i << "," << j;
            }
        // Magnified (an 8-texel texture over 32 pixels: lambda = -2), level 0 is read.
        s.materials[0].texture = make_procedural_texture("checker", 8);
        const PixelFigures& magnified = pixel_figures_of(s, fb);
        EXPECT_EQ(magnified.lambda[magnified.index(20, 20)], 0.0f);
    }
}

// The fragment path's texels (transparent, anti-aliased) are traced too: exactly as many as the
// sampler read, for every filter.
TEST(OperationCounts, FragmentPathTextureTraceReadsWhatTheSamplerReads) {
    for (const bool transparent : {true, false})
        for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Bilinear,
                                     TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
            Mesh m = triangle_a();
            m.texcoords = {{0, 0}, {0, 1}, {1, 0}};
            Scene s = scene_of({m, triangle_b()});
            s.materials[0].texture = make_procedural_texture("checker", 64);
            s.materials[0].sampler.filter = filter;
            if (transparent)
                s.materials[0].alpha = 0.5f;
            else
                s.options.antialias = Antialias::ABuffer8;  // opaque, at mixed pixels by sample
            Renderer r;
            FrameBuffer fb;
            const Stats st = r.render(s, fb);
            std::uint64_t texels = 0, hits = 0, misses = 0;
            for (const ChunkFigures& c : st.chunk_figures) {
                texels += c.texels;
                hits += c.cache_hits;
                misses += c.cache_misses;
            }
            EXPECT_EQ(st.fragments_merged, 0u);
            EXPECT_GT(st.texels_fetched, 0u);
            EXPECT_EQ(texels, st.texels_fetched) << to_string(filter) << transparent;
            EXPECT_EQ(hits + misses, texels);
        }
}

// A cache of 4 lines of 16 bytes, 2 ways, kept from chunk to chunk, worked by hand. Chunk 0 reads
// lines 0, 1, 2 (misses: set 0 = {2, 0}, set 1 = {1}); chunk 1 reads lines 0, 1 (hits, where a
// cache cold at the chunk would miss both), then 4 (miss, evicts 2); chunk 2 reads line 2 (miss).
TEST(TextureCacheModel, SharedAcrossChunksHandWorked) {
    const std::vector<std::vector<std::uint64_t>> reads = {{0, 16, 32}, {0, 16, 64}, {32}};
    std::vector<ChunkFigures> f(3);
    share_texture_cache(64, 16, 2, reads, f);
    EXPECT_EQ(f[0].shared_cache_hits, 0u);
    EXPECT_EQ(f[0].shared_cache_misses, 3u);
    EXPECT_EQ(f[1].shared_cache_hits, 2u);
    EXPECT_EQ(f[1].shared_cache_misses, 1u);
    EXPECT_EQ(f[2].shared_cache_hits, 0u);
    EXPECT_EQ(f[2].shared_cache_misses, 1u);
}

// A 4 x 4 texture is one 64-byte tile: the four 32 x 32 chunks a 64 x 64 square covers each read
// a quarter of it, all in that one line. A cache cold at each chunk misses it once a chunk (4);
// one kept from chunk to chunk misses it once in the frame, and hits every other read.
TEST(TextureCacheModel, NeighbouringChunksShareTheirTextureLines) {
    Scene s = scene_of({pixel_square(0, 0, 64, 64)});
    s.materials[0].texture = make_procedural_texture("checker", 4);
    s.materials[0].sampler.filter = TextureFilter::Nearest;
    Renderer r;
    FrameBuffer fb;
    const Stats st = r.render(s, fb);
    std::uint64_t texels = 0, misses = 0, shared_hits = 0, shared_misses = 0;
    for (const ChunkFigures& c : st.chunk_figures) {
        EXPECT_EQ(c.distinct_lines, 1u);
        texels += c.texels;
        misses += c.cache_misses;
        shared_hits += c.shared_cache_hits;
        shared_misses += c.shared_cache_misses;
    }
    EXPECT_EQ(texels, std::uint64_t{kSize} * kSize);  // nearest: one texel a pixel
    EXPECT_EQ(misses, 4u);
    EXPECT_EQ(shared_misses, 1u);
    EXPECT_EQ(shared_hits, texels - 1);
}

}  // namespace
}  // namespace tessera
