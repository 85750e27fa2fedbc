// Shadow maps (raster/shadow_map.h, shadow_pass.h): a parallelogram occluder above a ground
// plane, seen straight down through a parallel camera, under a directional, a spot and a point
// light. The shadow's outline is computed here from the geometry (the occluder projected along
// the light's rays onto the ground); every ground pixel farther from it than the map's texel
// plus the filter's reach, projected onto the ground, must be exactly lit or exactly shadowed
// (the lighting equation evaluated here, ambient alone in the shadow); the filtered fraction
// across an edge is monotone; a scene nothing shadows renders bit for bit as without shadows;
// and the image is the same for every thread count and chunk size.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "flat_quad.h"
#include "geometry/viewport.h"
#include "pipeline.h"
#include "shadow_pass.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr int kSide = 128;         // pixels a side of the image
constexpr float kHalfView = 4.0f;  // the camera sees x, z in [-4, 4]
constexpr float kIa = 0.2f, kIp = 0.8f;
const glm::vec3 kOd{0.9f, 0.7f, 0.5f};
const glm::vec3 kGround[4] = {{-6, 0, -6}, {-6, 0, 6}, {6, 0, 6}, {6, 0, -6}};

// Looking straight down at the ground from above, parallel projection: pixel (px, py) shows the
// ground at (x, z) = ground_point(px, py).
Camera top_camera() {
    Camera c;
    c.vrp = {0, 5, 0};
    c.vpn = {0, 1, 0};
    c.vup = {0, 0, -1};
    c.prp = {0, 0, 1};
    c.umin = c.vmin = -kHalfView;
    c.umax = c.vmax = kHalfView;
    c.front = 1.0f;
    c.back = -10.0f;
    c.projection = Projection::Parallel;
    return c;
}

glm::dvec2 ground_point(int px, int py) {
    const double s = 2.0 * kHalfView / kSide;
    return {-kHalfView + (px + 0.5) * s, -kHalfView + (py + 0.5) * s};
}

// The ground and, when `occluders` is not empty, each quadrilateral above it; one material
// (ka = kd = 1, no specular), an ambient light and `light`.
Scene shadow_scene(const Light& light, const std::vector<std::array<glm::vec3, 4>>& occluders) {
    Scene s;
    s.width = s.height = kSide;
    s.camera = top_camera();
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(kIa);
    s.lights = {ambient, light};
    Material m;
    m.ka = 1.0f;
    m.kd = 1.0f;
    m.ks = 0.0f;
    m.od = kOd;
    s.materials = {m};
    s.options.shading = Shading::Phong;
    s.options.cull = CullMode::None;
    Object ground;
    ground.name = "ground";
    ground.mesh = flat_quad(kGround);
    s.objects.push_back(ground);
    for (const auto& q : occluders) {
        Object o;
        o.name = "occluder";
        const glm::vec3 corners[4] = {q[0], q[1], q[2], q[3]};
        o.mesh = flat_quad(corners);
        s.objects.push_back(o);
    }
    return s;
}

// A tilted parallelogram, corners counter-clockwise seen from above.
const std::array<glm::vec3, 4> kTilted = {glm::vec3(-1.0f, 1.0f, -1.0f),
                                          glm::vec3(-0.6f, 1.0f, 1.0f), glm::vec3(1.4f, 1.6f, 1.0f),
                                          glm::vec3(1.0f, 1.6f, -1.0f)};

// Distance from p to segment ab.
double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}

// Whether p is inside the convex polygon `poly` (either winding), and its distance to the edges.
struct Outline {
    std::vector<glm::dvec2> corners;
    bool inside(glm::dvec2 p) const {
        int pos = 0, neg = 0;
        for (std::size_t i = 0; i < corners.size(); ++i) {
            const glm::dvec2 a = corners[i], b = corners[(i + 1) % corners.size()];
            const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
            (c > 0 ? pos : neg)++;
        }
        return pos == 0 || neg == 0;
    }
    double distance(glm::dvec2 p) const {
        double d = 1e30;
        for (std::size_t i = 0; i < corners.size(); ++i)
            d = std::min(d, segment_distance(p, corners[i], corners[(i + 1) % corners.size()]));
        return d;
    }
};

// The occluder's shadow on y = 0: each corner moved along the light's ray to the ground, from a
// point light at `from` or (directional) along `dir`.
Outline shadow_outline(const std::array<glm::vec3, 4>& q, bool directional, glm::dvec3 from,
                       glm::dvec3 dir) {
    Outline o;
    for (const glm::vec3& c : q) {
        const glm::dvec3 p(c);
        const glm::dvec3 ray = directional ? dir : p - from;
        const glm::dvec3 g = p - ray * (p.y / ray.y);
        o.corners.push_back({g.x, g.z});
    }
    return o;
}

const std::uint8_t* pixel(const FrameBuffer& fb, int x, int y) {
    return &fb.rgba[(std::size_t(y) * fb.width + x) * 4];
}

// The greatest difference, in 8-bit levels, between the pixel and 255 * expected.
double difference(const FrameBuffer& fb, int x, int y, glm::dvec3 expected) {
    double worst = 0.0;
    for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(double(pixel(fb, x, y)[k]) - 255.0 * expected[k]));
    return worst;
}

struct ExactCounts {
    int lit = 0, shadowed = 0, wrong = 0;
    std::string first_wrong;
};

// Every ground pixel farther than `margin(p)` from the outline (and, for cones, `in_light(p)`):
// within 8-bit rounding of lit(p) outside the outline and of the ambient term inside.
template <typename Lit, typename Margin, typename Usable>
ExactCounts check_exact(const FrameBuffer& fb, const Outline& outline, Lit&& lit, Margin&& margin,
                        Usable&& usable) {
    ExactCounts r;
    const glm::dvec3 ambient = double(kIa) * glm::dvec3(kOd);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            if (fb.object_id[std::size_t(y) * kSide + x] != 1) continue;  // not the ground
            const glm::dvec2 g = ground_point(x, y);
            if (!usable(g) || outline.distance(g) <= margin(g)) continue;
            const bool in = outline.inside(g);
            const glm::dvec3 e = in ? ambient : lit(g);
            if (difference(fb, x, y, e) <= 0.5 + 1e-3) {
                (in ? r.shadowed : r.lit)++;
            } else if (r.wrong++ == 0) {
                r.first_wrong = "(" + std::to_string(x) + ", " + std::to_string(y) + ") " +
                                (in ? "shadowed" : "lit") + " rgb " +
                                std::to_string(pixel(fb, x, y)[0]) + " expected " +
                                std::to_string(255.0 * e.r);
            }
        }
    return r;
}

// The image and its object IDs (1 + object index: the ground is 1); `stats` when asked for.
FrameBuffer render_with_ids(const Scene& s, Stats* stats = nullptr) {
    Renderer r;
    FrameBuffer fb;
    RenderOutputs outputs;
    outputs.object_id = true;
    const Stats& st = r.render(s, fb, outputs);
    if (stats) *stats = st;
    return fb;
}

Light directional_light(int pcf, int size) {
    Light l;
    l.type = LightType::Directional;
    l.direction = {2, -1, 0};
    l.colour = l.specular = glm::vec3(kIp);
    LightShadow s;
    s.size = size;
    s.pcf = pcf;
    s.bounds = ShadowBounds{{-6, -0.5f, -6}, {6, 2, 6}};
    l.shadow = s;
    return l;
}

TEST(Shadows, DirectionalShadowIsTheOccludersProjection) {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(2, -1, 0));
    const Outline outline = shadow_outline(kTilted, true, {}, dir);
    const double cos_ground = -dir.y;  // the ground's normal against the light's rays
    const glm::dvec3 lit =
        double(kIa) * glm::dvec3(kOd) + double(kIp) * cos_ground * glm::dvec3(kOd);
    for (const int pcf : {1, 2, 3, 5}) {
        const int size = 512;
        const Scene s = shadow_scene(directional_light(pcf, size), {kTilted});
        // The map's window is a square covering the bounds' projection: no wider than their
        // diagonal. Distances in the map shrink onto the ground by at most cos_ground.
        const ShadowBounds& b = *s.lights[1].shadow->bounds;
        const double texel = 1.02 * glm::length(glm::dvec3(b.max - b.min)) / size;
        const double margin = (0.5 * pcf + 1.0) * texel / cos_ground;
        const FrameBuffer fb = render_with_ids(s);
        const ExactCounts c = check_exact(
            fb, outline, [&](glm::dvec2) { return lit; }, [&](glm::dvec2) { return margin; },
            [](glm::dvec2) { return true; });
        SCOPED_TRACE("pcf " + std::to_string(pcf));
        EXPECT_EQ(c.wrong, 0) << c.first_wrong;
        EXPECT_GT(c.lit, kSide * kSide / 4);
        EXPECT_GT(c.shadowed, 200);
    }
}

// Along a column of pixels crossing the shadow's edge of constant z (the occluder's edge at
// z = 1 projects along a light travelling in x-y to z = 1, here from x = 1.4 to 4.6, the
// occluder itself seen at x <= 1.4), the filtered fraction rises from 0 to 1 and never falls.
TEST(Shadows, FilteredFractionIsMonotoneAcrossAnEdge) {
    for (const int pcf : {2, 3, 5}) {
        // A coarse map, so that the filter's ramp spans several pixels.
        const Scene s = shadow_scene(directional_light(pcf, 64), {kTilted});
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        const int x = static_cast<int>((3.0 + kHalfView) / (2 * kHalfView) * kSide);  // x = 3
        int prev = -1, rises = 0;
        for (int y = kSide / 2; y < kSide; ++y) {  // z from 0 (in shadow) to 4 (lit)
            const int v = pixel(fb, x, y)[0];
            EXPECT_GE(v, prev) << "pcf " << pcf << " row " << y;
            rises += v > prev && prev >= 0;
            prev = v;
        }
        EXPECT_GE(rises, 2) << "pcf " << pcf << ": no ramp";
    }
}

Light spot_light(glm::vec3 at, float cutoff) {
    Light l;
    l.type = LightType::Spot;
    l.position = at;
    l.direction = {0, -1, 0};
    l.spot_cutoff = cutoff;
    l.colour = l.specular = glm::vec3(kIp);
    LightShadow s;
    s.size = 512;
    s.pcf = 2;
    l.shadow = s;
    return l;
}

// The lit colour of the ground under a point or spot light at `from` (no attenuation), and the
// margin: the map's texel (perspective: its angle times the distance) over the ground's cosine.
struct PointGround {
    glm::dvec3 from;
    double texel_at_unit;
    int pcf;
    glm::dvec3 lit(glm::dvec2 g) const {
        const glm::dvec3 l = glm::normalize(from - glm::dvec3(g.x, 0, g.y));
        return double(kIa) * glm::dvec3(kOd) + double(kIp) * l.y * glm::dvec3(kOd);
    }
    double margin(glm::dvec2 g) const {
        const glm::dvec3 d = glm::dvec3(g.x, 0, g.y) - from;
        const double cos_ground = -d.y / glm::length(d);
        const double along = glm::length(d);  // at least the distance along any face's axis
        return (0.5 * pcf + 1.0) * texel_at_unit * along / (cos_ground * cos_ground);
    }
};

TEST(Shadows, SpotShadowIsTheOccludersCentralProjection) {
    const glm::vec3 at{0.3f, 3.5f, 0.2f};
    const float cutoff = 45.0f;
    const Scene s = shadow_scene(spot_light(at, cutoff), {kTilted});
    // The map spans the cone and a degree either side.
    const double texel = 2.0 * std::tan(glm::radians(cutoff + 1.0)) / 512;
    const PointGround pg{glm::dvec3(at), texel, 2};
    const Outline outline = shadow_outline(kTilted, false, glm::dvec3(at), {});
    const FrameBuffer fb = render_with_ids(s);
    // Away from the cone's own edge, where the spot effect cuts the light off.
    const auto in_cone = [&](glm::dvec2 g) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(g.x, 0, g.y) - glm::dvec3(at));
        return std::abs(std::acos(-d.y) - glm::radians(double(cutoff))) > 0.02;
    };
    const auto lit = [&](glm::dvec2 g) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(g.x, 0, g.y) - glm::dvec3(at));
        return std::acos(-d.y) <= glm::radians(double(cutoff)) ? pg.lit(g)
                                                               : double(kIa) * glm::dvec3(kOd);
    };
    const ExactCounts c = check_exact(
        fb, outline, lit, [&](glm::dvec2 g) { return pg.margin(g); }, in_cone);
    EXPECT_EQ(c.wrong, 0) << c.first_wrong;
    EXPECT_GT(c.lit, 1000);
    EXPECT_GT(c.shadowed, 200);
}

// A point light's cube map; the occluder's shadow lies across the seam of the -y and +x faces
// (ground x - light x = light height).
TEST(Shadows, PointShadowAcrossCubeFaces) {
    const glm::vec3 at{0.3f, 2.0f, 0.2f};
    const std::array<glm::vec3, 4> high = {glm::vec3(0.8f, 1.0f, -0.8f),
                                           glm::vec3(0.8f, 1.0f, 0.8f), glm::vec3(1.9f, 1.2f, 0.8f),
                                           glm::vec3(1.9f, 1.2f, -0.8f)};
    Light l;
    l.type = LightType::Point;
    l.position = at;
    l.colour = l.specular = glm::vec3(kIp);
    LightShadow sh;
    sh.size = 512;
    sh.pcf = 2;
    l.shadow = sh;
    const Scene s = shadow_scene(l, {high});
    const PointGround pg{glm::dvec3(at), 2.0 / 512, 2};
    const Outline outline = shadow_outline(high, false, glm::dvec3(at), {});
    ASSERT_LT(outline.corners[0].x, at.x + at.y);  // the shadow crosses the seam
    ASSERT_GT(outline.corners[2].x, at.x + at.y);
    Stats st;
    const FrameBuffer fb = render_with_ids(s, &st);
    const ExactCounts c = check_exact(
        fb, outline, [&](glm::dvec2 g) { return pg.lit(g); },
        [&](glm::dvec2 g) { return pg.margin(g); }, [](glm::dvec2) { return true; });
    EXPECT_EQ(c.wrong, 0) << c.first_wrong;
    EXPECT_GT(c.lit, kSide * kSide / 4);
    EXPECT_GT(c.shadowed, 200);
    EXPECT_EQ(st.shadow_maps, 6u);
}

// Three shadowing lights over planes that shadow nothing: the same bits as without shadows.
TEST(Shadows, NothingOccludedRendersAsWithoutShadows) {
    // Off the ground and out of view, its shadows too.
    const std::array<glm::vec3, 4> beside = {
        glm::vec3(7.0f, 0.5f, -0.5f), glm::vec3(7.0f, 0.5f, 0.5f), glm::vec3(8.0f, 0.5f, 0.5f),
        glm::vec3(8.0f, 0.5f, -0.5f)};
    Light point;
    point.type = LightType::Point;
    point.position = {-3.0f, 3.0f, -3.0f};
    point.colour = glm::vec3(0.3f);
    point.shadow = LightShadow{};
    point.shadow->size = 256;
    Scene s = shadow_scene(directional_light(2, 256), {beside});
    s.lights.back().direction = {0, -1, 0};
    s.lights.push_back(spot_light({1, 3, 1}, 40));
    s.lights.push_back(point);
    s.options.shading = Shading::Phong;
    for (const int pcf : {1, 2, 3, 5}) {
        Scene t = s;
        for (Light& l : t.lights)
            if (l.shadow) l.shadow->pcf = pcf;
        Renderer r;
        FrameBuffer with, without;
        r.render(t, with);
        EXPECT_EQ(r.stats().shadow_maps, 8u);
        for (Light& l : t.lights) l.shadow.reset();
        r.render(t, without);
        EXPECT_EQ(r.stats().shadow_maps, 0u);
        ASSERT_EQ(with.rgba.size(), without.rgba.size());
        EXPECT_TRUE(with.rgba == without.rgba) << "pcf " << pcf;
    }
}

TEST(Shadows, SameImageForEveryThreadCountAndChunkSize) {
    Scene s = shadow_scene(directional_light(3, 256), {kTilted});
    s.lights.push_back(spot_light({0.3f, 3.5f, 0.2f}, 50));
    Renderer r;
    FrameBuffer first, fb;
    s.options.threads = 1;
    r.render(s, first);
    for (const int threads : {2, 3})
        for (const int chunk : {8, 32, 128}) {
            s.options.threads = threads;
            s.options.chunk_size = chunk;
            r.render(s, fb);
            EXPECT_TRUE(fb.rgba == first.rgba) << threads << " threads, chunk " << chunk;
        }
}

// A level square at height 1 over the ground, corners counter-clockwise seen from above.
const std::array<glm::vec3, 4> kLevel = {glm::vec3(-1.0f, 1.0f, -1.0f),
                                         glm::vec3(-1.0f, 1.0f, 1.0f), glm::vec3(1.0f, 1.0f, 1.0f),
                                         glm::vec3(1.0f, 1.0f, -1.0f)};

// A map's texels hold the window depth of the caster nearest the light along each texel's ray.
// The light is directional, so its view is orthographic and a level plane's map window (x, y)
// and depth are affine in the world (x, z): the test takes that map from three points 10 units
// apart (the face's matrix and the viewport mapping, stages of their own), inverts it at each
// texel centre and so knows the world point the square and the ground show there and the depth
// of each. Texels whose point lies within 3 texels (the oblique rays' footprint on a plane) of an
// edge are left out; the rest must be the square's depth inside it, else the ground's inside the
// ground, else 1 (nothing drawn), to within 2e-5 (float interpolation over the map).
TEST(Shadows, MapDepthsAreTheNearestCastersSeenFromTheLight) {
    const int size = 256;
    const Scene s = shadow_scene(directional_light(2, size), {kLevel});
    ShadowPass pass;
    Stats total;
    render_shadow_maps(s, pass, total);
    ASSERT_EQ(pass.maps.maps.size(), 1u);
    const ShadowMap& m = pass.maps.maps[0];
    ASSERT_EQ(m.faces.size(), 1u);
    const ShadowFace& face = m.faces[0];
    ASSERT_EQ(face.depth.size(), std::size_t(size) * size);
    const auto screen = [&](double x, double y, double z) {
        const ScreenVertex v = to_screen(
            face.world_to_clip * glm::vec4(float(x), float(y), float(z), 1.0f), size, size);
        return glm::dvec3(v.x, v.y, v.z);
    };
    struct Plane {
        glm::dvec3 o, dx, dz;  // window of world (-5, h, -5), and per world unit along x and z
    };
    const auto plane = [&](double h) {
        const glm::dvec3 o = screen(-5, h, -5);
        return Plane{o, (screen(5, h, -5) - o) / 10.0, (screen(-5, h, 5) - o) / 10.0};
    };
    // The world (x, z) plane p shows at window (wx, wy), and its depth there.
    const auto at = [](const Plane& p, double wx, double wy, glm::dvec2& xz) {
        const double det = p.dx.x * p.dz.y - p.dz.x * p.dx.y;
        const double rx = wx - p.o.x, ry = wy - p.o.y;
        const glm::dvec2 ab{(p.dz.y * rx - p.dz.x * ry) / det, (p.dx.x * ry - p.dx.y * rx) / det};
        xz = ab - glm::dvec2(5.0);
        return p.o.z + ab.x * p.dx.z + ab.y * p.dz.z;
    };
    const Plane top = plane(1.0), ground = plane(0.0);
    const double margin = 3.0 * m.texel;
    const auto inside = [](glm::dvec2 xz, double half) {
        return std::abs(xz.x) < half && std::abs(xz.y) < half;
    };
    int wrong = 0, on_square = 0, on_ground = 0, empty = 0;
    std::string first_wrong;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            glm::dvec2 xz;
            double want = at(top, i + 0.5, j + 0.5, xz);
            if (inside(xz, 1.0 + margin)) {
                if (!inside(xz, 1.0 - margin)) continue;
                ++on_square;
            } else {
                want = at(ground, i + 0.5, j + 0.5, xz);
                if (inside(xz, 6.0 - margin)) {
                    ++on_ground;
                } else if (!inside(xz, 6.0 + margin)) {
                    want = 1.0;
                    ++empty;
                } else {
                    continue;
                }
            }
            const float got = face.depth[std::size_t(j) * size + i];
            if (!(std::abs(got - want) <= 2e-5)) {
                if (!wrong++)
                    first_wrong = "texel (" + std::to_string(i) + ", " + std::to_string(j) +
                                  "): " + std::to_string(got) + ", want " + std::to_string(want);
            }
        }
    EXPECT_EQ(wrong, 0) << first_wrong;
    EXPECT_GT(on_square, 300);
    EXPECT_GT(on_ground, size * size / 4);
    std::cout << "[shadows] map texels checked: " << on_square << " on the square, " << on_ground
              << " on the ground, " << empty << " empty\n";
}

// A depth-only frame (the shadow pass's) is the depth chunk alone: of a textured, lit scene it
// writes the depths the colour frame writes, bit for bit, no colour, and no stage after the depth
// check runs (their times are exactly 0: their timers never start) or counts anything.
TEST(Shadows, DepthOnlyFrameDrawsTheDepthChunkAlone) {
    Light light = directional_light(2, 64);
    light.shadow.reset();
    Scene s = shadow_scene(light, {kTilted});
    std::vector<std::uint8_t> rgba(8 * 8 * 4, 200);
    s.materials[0].texture = Texture::create("t", 8, 8, rgba);
    FrameMemoryPtr memory = make_frame_memory();
    FrameBuffer colour, depth;
    const Stats c = render_frame(s, RenderOutputs{}, *memory, colour);
    const Stats d = render_frame(s, RenderOutputs{}, *memory, depth, nullptr, FrameKind::DepthOnly);
    ASSERT_GT(c.pixels_shaded, 0u);
    ASSERT_GT(c.texels_fetched, 0u);
    EXPECT_TRUE(depth.rgba.empty());
    EXPECT_TRUE(depth.depth == colour.depth);
    EXPECT_EQ(d.pixels_depth_passed, c.pixels_depth_passed);
    EXPECT_EQ(d.pixels_shaded + d.fragments_shaded + d.pixels_textured + d.texels_fetched, 0u);
    EXPECT_EQ(d.stage_ms.texture_level, 0.0);
    EXPECT_EQ(d.stage_ms.shade, 0.0);
    EXPECT_EQ(d.stage_ms.texture_map, 0.0);
    EXPECT_EQ(d.stage_ms.fog, 0.0);
    EXPECT_EQ(d.stage_ms.blend, 0.0);
    EXPECT_GT(d.stage_ms.depth_check, 0.0);
    s.options.antialias = Antialias::ABuffer8;
    EXPECT_NE(error_message([&] {
                  render_frame(s, RenderOutputs{}, *memory, depth, nullptr, FrameKind::DepthOnly);
              }).find("depth-only"),
              std::string::npos);
}

// The shadow pass's figures: the maps' bytes, the texels their depth checks tested, and with
// counters one lookup per ground pixel lit per pixel reading the filter's texels.
TEST(Shadows, CountsTheShadowPass) {
    const int size = 128;
    Scene s = shadow_scene(directional_light(2, size), {});
    // The bounds' box seen along the light covers the whole square map: the ground, tilted to
    // it, covers part of it; every map texel is depth-tested at most once (one object).
    s.options.counters = true;
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb);
    EXPECT_EQ(st.shadow_maps, 1u);
    EXPECT_EQ(st.shadow_map_bytes, std::uint64_t(size) * size * 4);
    EXPECT_GT(st.shadow_pixels_rasterized, std::uint64_t(size) * size / 4);
    EXPECT_LE(st.shadow_pixels_rasterized, std::uint64_t(size) * size);
    EXPECT_EQ(st.shadow_pixels_depth_passed, st.shadow_pixels_rasterized);
    EXPECT_EQ(st.shadow_lookups, st.pixels_lit_per_pixel);  // the ground fills the image
    EXPECT_EQ(st.shadow_texel_reads, 4 * st.shadow_lookups);
    EXPECT_NE(format_stats_text(st).find("shadow pass"), std::string::npos);
}

TEST(Shadows, SceneKeysAreReadAndBadOnesRefused) {
    const auto scene = [](const std::string& light) {
        return "{\"objects\": [{\"mesh\": {\"generator\": \"cube\"}}], \"lights\": [" + light +
               "]}";
    };
    const Scene ok = parse_scene(
        scene("{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
              "\"shadow\": {\"size\": 256, \"pcf\": \"5x5\", \"bias\": 0.01, \"slope_bias\": 2, "
              "\"bounds\": [[-1, -1, -1], [1, 1, 1]]}}"),
        "s.json", ".");
    ASSERT_TRUE(ok.lights[0].shadow);
    EXPECT_EQ(ok.lights[0].shadow->size, 256);
    EXPECT_EQ(ok.lights[0].shadow->pcf, 5);
    EXPECT_EQ(*ok.lights[0].shadow->bias, 0.01f);
    EXPECT_EQ(ok.lights[0].shadow->slope_bias, 2.0f);
    const std::pair<std::string, std::string> bad[] = {
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"size\": 8}}",
         "lights[0].shadow.size"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"pcf\": \"4x4\"}}",
         "lights[0].shadow.pcf"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"bias\": -1}}",
         "lights[0].shadow.bias"},
        {"{\"type\": \"point\", \"position\": [0, 2, 0], \"colour\": [1, 1, 1], \"shadow\": "
         "{\"bounds\": [[0, 0, 0], [1, 1, 1]]}}",
         "lights[0].shadow.bounds"},
        {"{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
         "\"shadow\": {\"bounds\": [[0, 0, 0], [1, -1, 1]]}}",
         "lights[0].shadow.bounds"},
        {"{\"type\": \"directional\", \"direction\": [0, -1, 0], \"colour\": [1, 1, 1], "
         "\"shadow\": {\"near\": 1}}",
         "lights[0].shadow.near"},
        {"{\"type\": \"spot\", \"position\": [0, 2, 0], \"direction\": [0, -1, 0], \"colour\": "
         "[1, 1, 1], \"shadow\": {\"sise\": 64}}",
         "sise"},
    };
    for (const auto& bad_key : bad) {
        const std::string& light = bad_key.first;
        const std::string& key = bad_key.second;
        const std::string msg = error_message([&] { parse_scene(scene(light), "s.json", "."); });
        EXPECT_NE(msg.find("s.json"), std::string::npos) << msg;
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

// A scene built in code meets the same limits when it is rendered.
TEST(Shadows, ValidationRefusesBadShadowsBuiltInCode) {
    const std::pair<std::function<void(LightShadow&)>, std::string> bad[] = {
        {[](LightShadow& s) { s.size = 8; }, "shadow size"},
        {[](LightShadow& s) { s.pcf = 4; }, "shadow pcf"},
        {[](LightShadow& s) { s.bias = -1.0f; }, "shadow bias"},
        {[](LightShadow& s) { s.slope_bias = std::nanf(""); }, "shadow slope_bias"},
        {[](LightShadow& s) {
             s.bounds = ShadowBounds{{0, 0, 0}, {1, 0, 1}};
         },
         "shadow bounds"},
    };
    for (const auto& b : bad) {
        Scene s = shadow_scene(directional_light(2, 64), {});
        b.first(*s.lights[1].shadow);
        Renderer r;
        FrameBuffer fb;
        const std::string msg = error_message([&] { r.render(s, fb); });
        EXPECT_NE(msg.find("lights[1]"), std::string::npos) << msg;
        EXPECT_NE(msg.find(b.second), std::string::npos) << msg;
    }
}

TEST(Shadows, FixedArithmeticRefusesShadows) {
    Scene s = shadow_scene(directional_light(2, 64), {});
    s.options.shading = Shading::Gouraud;
    s.options.arithmetic = Arithmetic::Fixed;
    Renderer r;
    FrameBuffer fb;
    const std::string msg = error_message([&] { r.render(s, fb); });
    EXPECT_NE(msg.find("fixed does not support shadows (lights[1]"), std::string::npos) << msg;
}

}  // namespace
}  // namespace tessera
