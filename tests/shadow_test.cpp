// Shadow maps (raster/shadow_map.h, shadow_pass.h): a parallelogram occluder above a ground
// plane, seen straight down through a parallel camera, under a directional, a spot and a point
// light. The shadow's outline is computed here from the geometry (the occluder projected along
// the light's rays onto the ground); every ground pixel farther from it than the map's texel
// plus the filter's reach, projected onto the ground, must be exactly lit or exactly shadowed
// (the lighting equation evaluated here, ambient alone in the shadow); the filtered fraction
// across an edge is monotone; a scene nothing shadows renders bit for bit as without shadows;
// and the image is the same for every thread count and chunk size. The maps themselves, the
// depth-only frame, the pass's counts and its scene keys: shadow_map_test.cpp.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "shadow_scene.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

using namespace shadow_scenes;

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

}  // namespace
}  // namespace tessera
