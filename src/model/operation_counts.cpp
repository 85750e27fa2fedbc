// The instrumented model's operation table: each stage's trip counts (Stats and WorkUnits) times
// the operations one iteration of tessera's loop does, beside the thesis's "Complexity" formulas
// (chapters 3-4) evaluated on the same frame's quantities. docs/architecture-model.md derives
// every per-iteration cost below from the stage's code.
#include "tessera/operation_counts.h"

#include <fmt/format.h>
#include <limits>
#include <nlohmann/json.hpp>

#include "tessera/stats.h"

namespace tessera {

WorkUnits& WorkUnits::operator+=(const WorkUnits& o) {
    normals_transformed += o.normals_transformed;
    vertices_viewed += o.vertices_viewed;
    light_evaluations += o.light_evaluations;
    pixel_light_evaluations += o.pixel_light_evaluations;
    fast_phong_light_evaluations += o.fast_phong_light_evaluations;
    fast_phong_primitives += o.fast_phong_primitives;
    fast_phong_entries += o.fast_phong_entries;
    fast_phong_scan_lines += o.fast_phong_scan_lines;
    primitives_set_up += o.primitives_set_up;
    planes_set_up += o.planes_set_up;
    chunks_tested += o.chunks_tested;
    chunk_rows_crossed += o.chunk_rows_crossed;
    chunk_entries += o.chunk_entries;
    scan_lines += o.scan_lines;
    box_pixels += o.box_pixels;
    textured_entries += o.textured_entries;
    textured_scan_lines += o.textured_scan_lines;
    samples_tested += o.samples_tested;
    partial_pixels += o.partial_pixels;
    partial_subpixels += o.partial_subpixels;
    fragments_composited += o.fragments_composited;
    frame_pixels += o.frame_pixels;
    vertex_bytes += o.vertex_bytes;
    return *this;
}

void PixelFigures::reset(int w, int h) {
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    tested.assign(n, 0);
    covered.assign(n, 0);
    shaded.assign(n, 0);
    fragments.assign(n, 0);
    lambda.assign(n, std::numeric_limits<float>::quiet_NaN());
}

std::string_view to_string(OpStage s) {
    switch (s) {
        case OpStage::Modeling: return "modeling";
        case OpStage::TrivialReject: return "trivial_reject";
        case OpStage::Lighting: return "lighting";
        case OpStage::Viewing: return "viewing";
        case OpStage::Clip: return "clip";
        case OpStage::Viewport: return "viewport";
        case OpStage::Binning: return "active_primitive_determination";
        case OpStage::DepthCheck: return "depth_check";
        case OpStage::TextureLevel: return "texture_level";
        case OpStage::Shade: return "shade";
        case OpStage::AntiAlias: return "anti_aliasing";
        case OpStage::TextureMap: return "texture_map";
        case OpStage::Blend: return "blend";
        case OpStage::FrameBuffer: return "framebuffer";
        case OpStage::Compositor: return "compositor";
        case OpStage::Count: break;
    }
    return "?";
}

namespace {

// Ops{add, mul, div, sqrt, cmp, lookup, transcendental}
constexpr Ops op(std::uint64_t a, std::uint64_t m, std::uint64_t d = 0, std::uint64_t s = 0,
                 std::uint64_t c = 0, std::uint64_t l = 0, std::uint64_t t = 0) {
    return {a, m, d, s, c, l, t};
}

// tessera's per-iteration costs, as the stages' code writes them (docs/architecture-model.md).
// A 4x4 matrix times a point (w = 1 is not special-cased): 16 multiplications, 12 additions.
constexpr Ops kMat4Point = op(12, 16);
// Modeling, a normal: 3x3 matrix (9M 6A), length (3M 2A 1 sqrt), zero test, 3 divisions.
constexpr Ops kNormal = op(8, 12, 3, 1, 1);
// Trivial reject, a vertex: the world-to-clip product and six outcode comparisons; a triangle:
// the AND and OR of its codes tested (2 comparisons).
constexpr Ops kOutcode = kMat4Point + op(0, 0, 0, 0, 6);
constexpr Ops kRejectTriangle = op(0, 0, 0, 0, 2);
// Lighting (light_point, Phong's model, a point light), per light: L = P - light (3A), its
// length and normalization (3M 2A 1 sqrt 3D), attenuation (3M 2A 1D 1C), N.L (3M 2A), R (4M
// 3A), R.V (3M 2A), the power (1), diffuse and specular colour (12M), the light's ambient
// (3M), sums (9A), f_att * term (3M) and += (3A); a lit point: V (3A, 3M 2A 1 sqrt 3D), the
// ambient (6M 3A) and the clamps (8C).
constexpr Ops kPerLight = op(28, 34, 4, 1, 3, 0, 1);
constexpr Ops kPerLitPoint = op(8, 9, 3, 1, 8);
// Viewport: 1/w (1D), x, y, z by it and the scale (5M), the two offsets (2A).
constexpr Ops kViewport = op(2, 5, 1);
// Clipping, a triangle that needs it: each vertex's distance to six planes (3 x 6 x (3M 3A)),
// compared (18C); each new corner: the meet of an edge and a plane in double (12M 9A 1D).
constexpr Ops kClipTriangle = op(54, 54, 0, 0, 18);
constexpr Ops kClipCorner = op(9, 12, 1);
// Setup, a triangle: snapping (6M), the area (2M 5A, 1C), culling (2C), the bounding box and
// its pixel bounds (8C, 4D, 8A), three edge functions (3 x (2A 4M), 3 x 2C for the fill rule),
// the plane inputs (6A 2D); a plane equation: d1, d2 (2A), a and b (4M 2A 2D), c (2M 2A) and
// the attribute's weighting by 1/w (3M).
constexpr Ops kSetupTriangle = op(25, 20, 6, 0, 17);
constexpr Ops kSetupPlane = op(6, 9, 2);
// Binning, a primitive: its chunk box (4D, 2C for the one-chunk case); a chunk of a box of
// several: the overlap box (4C), then per edge the corner choice (2C), E at it (2M 2A), its
// reach (2M 1A) and the test (1A 1C).
constexpr Ops kBinPrimitive = op(0, 0, 4, 0, 2);
constexpr Ops kBinChunk = op(12, 12, 0, 0, 13);
// Depth check, a listed primitive: the overlap box (4C); a scan line: z's row term (1M 1A) and
// the three edge functions at the row's start (3 x (2M 2A)); a box pixel: the edge steps (3A)
// and the sign test (1C), z (1M 1A), the depth test (1C) and the depth-range test (2C).
constexpr Ops kDepthPrimitive = op(0, 0, 0, 0, 4);
constexpr Ops kDepthScanLine = op(7, 7);
constexpr Ops kDepthPixel = op(4, 1, 0, 0, 4);
// Anti-aliasing, a sample of a box pixel: its three edge values (3A) and the sign test (1C),
// z at the sample (1M 1A) and the depth test (1C).
constexpr Ops kSample = op(4, 1, 0, 0, 2);
// Texture level, a textured visible pixel: u/w, v/w, 1/w (3 x (1M 1A)), 1/w (1D), u, v (2M),
// the four derivatives (8M 4A), the footprint's lengths (4M 2A 2 sqrt), max (1C), log2 (1).
constexpr Ops kTextureLevel = op(9, 17, 1, 2, 1, 0, 1);
// Texture map, a texel read: the look-up and its bilinear weight (1M 1A); a textured pixel:
// the combination with the shaded colour (4M 4A) and the wrap of u, v (2C).
constexpr Ops kTexel = op(1, 1, 0, 0, 0, 1);
constexpr Ops kTexturePixel = op(4, 4, 0, 0, 2);
// Gouraud, a shaded pixel: 1/w (1M 1A 1D), four colour planes (4 x (1M 1A)) times w (4M), the
// clamps (8C). Per-pixel lighting adds one light_point per (pixel, light).
constexpr Ops kGouraudPixel = op(5, 9, 1, 0, 8);
// Fast Phong (fast_phong_colour), a pixel: Od interpolated as Gouraud's colour (1/w 2M 2A 1D,
// four planes 4 x 2M 2A, times w 4M; not special-cased when Od is constant), the ambient term
// (3M) and the clamps (8C); per light: the forward differences' step (4A), the N.L test (1C),
// diffuse (6M 3A), the specular table's look-up (2 reads, 2M 3A 3C) and specular (3M 3A). The
// row's restart every 8 pixels (16M 14A a light) is not counted.
constexpr Ops kFastPhongPixel = op(10, 17, 1, 0, 8);
constexpr Ops kFastPhongLight = op(13, 11, 0, 0, 4, 2);
// Blending, a fragment at its samples: 1 - a (1A), colour * a + dst * (1 - a) (6M 3A) over
// three channels, the opacity accumulation (1M 1A) and the stop test (1C).
constexpr Ops kFragment = op(5, 7, 0, 0, 1);
// Frame buffer, a pixel: four channels scaled and rounded (4M 4A), clamped (8C).
constexpr Ops kFramePixel = op(4, 4, 0, 0, 8);
// Compositor (compositor.cpp), a bilinear tap: the pixel's point mapped by the inverse warp
// (4M 6A), u and v (2A), their floors and the range test (6C), the weights (2A), the
// texel-centre and interior tests (6C), four texels read (4 look-ups) and made float (16M),
// two rows and a column lerped over four channels (24M 15A). A layer's sample laid over the
// accumulator: 1 - a (1A) and four channels (4M 4A). A depth layer's depth: the centre mapped
// (4M 6A), floors and range test (6C), the read, one comparison of the sort (1C). An output
// pixel: over the background (4M 5A) and packed as the frame buffer's (4M 4A 8C). The occupancy
// pass, a layer texel: four bytes read and one test.
constexpr Ops kCompositorTap = op(25, 44, 0, 0, 12, 4);
constexpr Ops kCompositorSample = op(5, 4);
constexpr Ops kCompositorDepth = op(6, 4, 0, 0, 7, 1);
constexpr Ops kCompositorPixel = op(9, 8, 0, 0, 8);
constexpr Ops kCompositorScan = op(0, 0, 0, 0, 1, 4);

}  // namespace

OperationTable operation_table(const Stats& s) {
    const WorkUnits& w = s.work;
    OperationTable t{};
    for (int i = 0; i < kOpStages; ++i) t[i].stage = static_cast<OpStage>(i);
    auto row = [&](OpStage st) -> StageOps& { return t[static_cast<int>(st)]; };

    StageOps& mo = row(OpStage::Modeling);
    mo.ours = kMat4Point * s.vertices_transformed + kNormal * w.normals_transformed;
    mo.thesis = op(9, 9) * s.vertices_transformed + op(9, 9) * w.normals_transformed;
    mo.ours_how = "vertices x (16M 12A) + normals x (12M 8A 3D 1 sqrt 1C)";
    mo.thesis_how = "3.1.2: 9A 9M per vertex, 18A 18M with its normal";
    mo.why =
        "tessera multiplies the full 4x4 matrix (w = 1 not special-cased) and renormalizes "
        "normals (a scale changes their length); the thesis counts the 3x3 part only";

    StageOps& tr = row(OpStage::TrivialReject);
    tr.ours = kOutcode * s.vertices_transformed + kRejectTriangle * s.triangles_in;
    tr.thesis = op(2, 1) * s.vertices_transformed;
    tr.ours_how = "vertices x (16M 12A 6C) + triangles x 2C";
    tr.thesis_how = "3.2.1: 2A 1M per vertex";
    tr.why =
        "tessera computes the outcodes from the world-to-clip matrix (trivial reject comes "
        "before lighting and viewing), so each vertex is transformed once more";

    StageOps& li = row(OpStage::Lighting);
    li.ours = kPerLight * w.light_evaluations + kPerLitPoint * s.vertices_lit;
    li.thesis = op(11, 6, 4, 1, 0, 0, 1) * w.light_evaluations;
    li.ours_how =
        "(vertex, light) pairs x (34M 28A 4D 1 sqrt 3C 1 pow) + lit vertices x "
        "(9M 8A 3D 1 sqrt 8C)";
    li.thesis_how = "3.3.3: 11A 6M 1 sqrt 4D 1 cos per vertex and light";
    li.why =
        "tessera's per-light figure is Phong's model with a point light (other models cost "
        "more), and it counts the colour arithmetic per channel, which the thesis leaves out";

    StageOps& vi = row(OpStage::Viewing);
    vi.ours = kMat4Point * w.vertices_viewed;
    vi.thesis = op(9, 9) * w.vertices_viewed;
    vi.ours_how = "vertices of kept triangles x (16M 12A)";
    vi.thesis_how = "3.4.3: 9A 9M per vertex";
    vi.why = "homogeneous 4x4 (perspective needs the w row) against the thesis's 3x3";

    StageOps& cl = row(OpStage::Clip);
    cl.ours = kClipTriangle * s.triangles_clipped + kClipCorner * s.triangles_from_clipping;
    cl.thesis = op(9, 9) * w.vertices_viewed + op(18, 9, 0, 0, 1) * (3 * s.triangles_clipped);
    cl.ours_how =
        "triangles to clip x (54M 54A 18C) + fan triangles x (12M 9A 1D), one new "
        "corner each";
    cl.thesis_how = "3.5.3: 9A 9M per vertex + 1C 18A 9M per edge of a polygon to clip";
    cl.why =
        "tessera transforms vertices once, in the viewing stage, so clipping costs nothing for "
        "triangles accepted whole; only the triangles that need it are clipped";

    StageOps& vp = row(OpStage::Viewport);
    vp.ours = kViewport * w.vertices_viewed;
    vp.thesis = op(9, 9, 1) * w.vertices_viewed;
    vp.ours_how = "vertices x (5M 2A 1D)";
    vp.thesis_how = "3.6.3: 9A 9M 1D per vertex";
    vp.why = "tessera's mapping is a scale and an offset per axis, not a matrix";

    StageOps& bi = row(OpStage::Binning);
    bi.ours = kSetupTriangle * w.primitives_set_up + kSetupPlane * w.planes_set_up +
              kBinPrimitive * s.triangles_binned + kBinChunk * w.chunks_tested;
    bi.thesis = op(0, 0, 3) * s.triangles_binned + op(4, 1) * w.chunk_rows_crossed +
                op(1, 0) * s.bin_entries;
    bi.ours_how =
        "set-up triangles x (20M 25A 6D 17C) + planes x (9M 6A 2D) + primitives x "
        "(4D 2C) + chunks tested x (12M 12A 13C)";
    bi.thesis_how = "4.1.2: 3D per primitive + 4A 1M per chunk row crossed + 1A per chunk";
    bi.why =
        "tessera's setup makes every plane equation once per primitive (the thesis does this "
        "per stage and per scan line, charged there) and tests each chunk of the box against "
        "the edge functions exactly instead of walking edges";

    StageOps& dc = row(OpStage::DepthCheck);
    dc.ours = kDepthPrimitive * s.bin_entries + kDepthScanLine * w.scan_lines +
              kDepthPixel * w.box_pixels;
    dc.thesis =
        op(6, 0, 3) * s.bin_entries + op(5, 0, 3) * w.scan_lines + op(1, 0) * s.pixels_rasterized;
    dc.ours_how = "chunk-list entries x 4C + scan lines x (7M 7A) + box pixels x (1M 4A 4C)";
    dc.thesis_how = "4.2.2: 3D 6A per primitive + 5A 3D per scan line + 1A per pixel";
    dc.why =
        "tessera evaluates the edge functions at every pixel of the primitive's box (the "
        "thesis only at pixels between the edges) and needs no division: the plane equations "
        "come from setup";

    StageOps& tl = row(OpStage::TextureLevel);
    tl.ours = kTextureLevel * s.pixels_textured;
    tl.thesis = op(11, 6, 2, 1) * w.textured_entries;
    tl.ours_how = "textured visible pixels x (17M 9A 1D 2 sqrt 1C 1 log2)";
    tl.thesis_how = "4.3.2: 6M 11A 1 sqrt 2D per primitive";
    tl.why =
        "tessera chooses the level per pixel from the derivatives (OpenGL's rule); the thesis "
        "once per primitive from its area. On the fragment path (anti-aliasing, transparency) "
        "the level is chosen inside shading and tessera counts no textured pixels here";

    StageOps& sh = row(OpStage::Shade);
    const std::uint64_t fast = s.pixels_fast_phong;
    sh.ours = kGouraudPixel * (s.pixels_shaded - fast) + kPerLight * w.pixel_light_evaluations +
              kPerLitPoint * (s.pixels_lit_per_pixel - fast) + kFastPhongPixel * fast +
              kFastPhongLight * w.fast_phong_light_evaluations;
    sh.thesis = op(24, 0, 12) * (s.bin_entries - w.fast_phong_entries) +
                op(24, 0, 12) * (w.scan_lines - w.fast_phong_scan_lines) +
                op(4, 0) * (s.pixels_shaded - fast) + op(18, 27, 3, 1) * w.fast_phong_primitives +
                op(7, 3) * fast;
    sh.ours_how =
        "shaded pixels x (9M 5A 1D 8C) + Phong's per-pixel lighting as in the lighting stage + "
        "Fast Phong pixels x (17M 10A 1D 8C) + their (pixel, light) pairs x (11M 13A 4C 2 "
        "look-ups)";
    sh.thesis_how =
        "4.4.2: 12D 24A per primitive + 24A 12D per scan line + 4A per pixel; 4.5.2 for Fast "
        "Phong primitives: 3D, nine dot products (27M 18A) and 1 sqrt per primitive + 5A and "
        "3M 2A per pixel";
    sh.why =
        "tessera shades only the pixels that survived the depth check (lazy) with planes made "
        "at setup; it divides by 1/w per pixel for perspective correction, the thesis's affine "
        "interpolation does not. Fast Phong: the thesis's per-pixel figure is one light's "
        "intensity, and it leaves out the specular term and the setup's \"large number of "
        "multiplications and additions\"; tessera steps two polynomials per light and pixel and "
        "reads the specular from a table";

    StageOps& aa = row(OpStage::AntiAlias);
    aa.ours = kSample * w.samples_tested;
    aa.thesis = op(2, 0, 1) * w.partial_pixels + op(8, 0, 4) * w.partial_subpixels;
    aa.ours_how = "samples at box pixels x (1M 4A 2C)";
    aa.thesis_how =
        "4.6.2: 2A 1D per partially covered pixel + at most 8A 4D per sub-pixel of it (its "
        "bound, evaluated over the mode's samples)";
    aa.why =
        "the thesis walks each primitive's edges and works out the mask of the pixels they "
        "cross from the entry and exit points (a division per pixel, more per sub-pixel); "
        "tessera steps the edge functions to every sample of every box pixel (additions and a "
        "sign test, no division), fully covered and uncovered pixels included, and tests depth "
        "at each covered sample, which the thesis charges to the depth check";

    StageOps& tm = row(OpStage::TextureMap);
    tm.ours = kTexel * s.texels_fetched + kTexturePixel * s.pixels_textured;
    tm.thesis = op(12, 0, 6) * w.textured_entries + op(12, 0, 6) * w.textured_scan_lines +
                op(2, 0) * s.pixels_textured;
    tm.ours_how = "texels read x (1M 1A 1 look-up) + textured pixels x (4M 4A 2C)";
    tm.thesis_how = "4.7.2: 6D 12A per primitive + 12A 6D per scan line + 2A per pixel";
    tm.why =
        "the thesis counts the coordinate interpolation (tessera's is in texture level "
        "determination) and not the filtering, which tessera counts per texel read";

    StageOps& bl = row(OpStage::Blend);
    bl.ours = kFragment * w.fragments_composited;
    bl.thesis = op(5, 3) * s.fragments_shaded;
    bl.ours_how = "fragments at their samples x (7M 5A 1C)";
    bl.thesis_how = "4.8.2: 3M 5A per fragment";
    bl.why = "tessera composites each fragment at each sample it covers, the thesis per pixel";

    StageOps& fb = row(OpStage::FrameBuffer);
    fb.ours = kFramePixel * w.frame_pixels;
    fb.thesis = Ops{};
    fb.ours_how = "pixels x (4M 4A 8C)";
    fb.thesis_how = "4.9: no figure";
    fb.why = "the thesis gives no count for the frame buffer";

    StageOps& co = row(OpStage::Compositor);
    co.ours = kCompositorTap * s.compositor_taps + kCompositorSample * s.compositor_samples +
              kCompositorDepth * s.compositor_depth_lookups +
              kCompositorPixel * s.compositor_pixels +
              kCompositorScan * s.compositor_texels_scanned;
    co.thesis = Ops{};
    co.ours_how =
        "bilinear taps x (44M 25A 12C 4 look-ups) + layer samples x (4M 5A) + depth samples x "
        "(4M 6A 7C 1 look-up) + output pixels x (8M 9A 8C) + layer texels scanned x (1C 4 "
        "look-ups)";
    co.thesis_how = "1.2.1: no figure (Talisman's compositor is described, not counted)";
    co.why =
        "the thesis gives no count for the compositor; a frame without layers has none. The "
        "supersampled taps' spread over the pixel (2D 4A a tap) and the per-chunk skip test are "
        "not counted";
    return t;
}

std::string format_operations_text(const OperationTable& t) {
    std::string out =
        fmt::format("{:<32} {:>14} {:>14}\n", "operations (ours / thesis)", "ours", "thesis");
    for (const StageOps& r : t)
        out += fmt::format("{:<32} {:>14} {:>14}\n", to_string(r.stage), r.ours.total(),
                           r.thesis.total());
    return out;
}

namespace {
nlohmann::ordered_json ops_json(const Ops& o) {
    return {{"add", o.add},
            {"mul", o.mul},
            {"div", o.div},
            {"sqrt", o.sqrt},
            {"cmp", o.cmp},
            {"lookup", o.lookup},
            {"transcendental", o.transcendental},
            {"total", o.total()}};
}
}  // namespace

std::string format_work_json(const WorkUnits& w) {
    const nlohmann::ordered_json j = {
        {"normals_transformed", w.normals_transformed},
        {"vertices_viewed", w.vertices_viewed},
        {"light_evaluations", w.light_evaluations},
        {"pixel_light_evaluations", w.pixel_light_evaluations},
        {"fast_phong_light_evaluations", w.fast_phong_light_evaluations},
        {"fast_phong_primitives", w.fast_phong_primitives},
        {"fast_phong_entries", w.fast_phong_entries},
        {"fast_phong_scan_lines", w.fast_phong_scan_lines},
        {"primitives_set_up", w.primitives_set_up},
        {"planes_set_up", w.planes_set_up},
        {"chunks_tested", w.chunks_tested},
        {"chunk_rows_crossed", w.chunk_rows_crossed},
        {"chunk_entries", w.chunk_entries},
        {"scan_lines", w.scan_lines},
        {"box_pixels", w.box_pixels},
        {"textured_entries", w.textured_entries},
        {"textured_scan_lines", w.textured_scan_lines},
        {"samples_tested", w.samples_tested},
        {"partial_pixels", w.partial_pixels},
        {"partial_subpixels", w.partial_subpixels},
        {"fragments_composited", w.fragments_composited},
        {"frame_pixels", w.frame_pixels},
        {"vertex_bytes", w.vertex_bytes}};
    return j.dump(2);
}

std::string format_operations_json(const OperationTable& t) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const StageOps& r : t)
        j.push_back({{"stage", to_string(r.stage)},
                     {"ours", ops_json(r.ours)},
                     {"thesis", ops_json(r.thesis)},
                     {"ours_how", r.ours_how},
                     {"thesis_how", r.thesis_how},
                     {"why", r.why}});
    return j.dump(2);
}

}  // namespace tessera
