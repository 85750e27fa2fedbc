// Ground fog (raster/fog.h, modes height and layer): the optical depth of a segment and the
// stage's factor at chosen pixels against a quadrature of the density along the ray done here in
// double, for rays going up, down and level and for a perspective and a parallel view; a rendered
// wall's colours against f C + (1 - f) C_fog with f from the analytic integral, on every path and
// organisation; the fog thickening strictly downward on a wall seen head-on.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "frame_params.h"
#include "geometry/viewing.h"
#include "raster/fog.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

Fog height_fog(float density, float base, float scale) {
    Fog f;
    f.mode = FogMode::Height;
    f.density = density;
    f.height = base;
    f.scale_height = scale;
    f.colour = {0.8f, 0.85f, 0.9f};
    return f;
}

Fog layer_fog(float density, float top) {
    Fog f = height_fog(density, top, 1.0f);
    f.mode = FogMode::Layer;
    return f;
}

// The fog's density at height h, from its definition.
double density_at(const Fog& f, double h) {
    if (f.mode == FogMode::Layer) return h < f.height ? f.density : 0.0;
    return f.density * std::exp(-(h - f.height) / f.scale_height);
}

// The integral of the density along a -> b by composite Simpson (n even) for the smooth
// exponential, by the midpoint rule on kLayerSteps for the layer's step (error at most
// density L / kLayerSteps: one step straddles it).
constexpr int kLayerSteps = 200000;
double quadrature(const Fog& f, glm::dvec3 up, glm::dvec3 a, glm::dvec3 b, int n = 20000) {
    const double length = glm::length(b - a);
    const auto g = [&](double t) { return density_at(f, glm::dot(up, a + t * (b - a))); };
    double sum = 0.0;
    if (f.mode == FogMode::Layer) {
        for (int i = 0; i < kLayerSteps; ++i) sum += g((i + 0.5) / kLayerSteps);
        return length * sum / kLayerSteps;
    }
    for (int i = 0; i <= n; ++i)
        sum += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * g(double(i) / n);
    return length * sum / (3.0 * n);
}

// How far quadrature() may be from the exact integral, plus double's rounding.
double quadrature_bound(const Fog& f, glm::dvec3 a, glm::dvec3 b, double exact) {
    if (f.mode == FogMode::Layer) return f.density * glm::length(b - a) / kLayerSteps + 1e-12;
    return 1e-10 * exact + 1e-300;
}

TEST(GroundFog, OpticalDepthOfASegmentMatchesQuadrature) {
    const glm::dvec3 y(0, 1, 0);
    const glm::dvec3 tilted = glm::normalize(glm::dvec3(0.3, 1.0, -0.2));
    struct Case {
        Fog fog;
        glm::dvec3 up, a, b;
        const char* what;
    };
    const Fog h = height_fog(0.4f, 0.5f, 0.8f);
    const Case cases[] = {
        {h, y, {0, 0.2, 0}, {3, 2.5, -9}, "up"},
        {h, y, {0, 3.5, 4}, {-2, 0.1, -12}, "down"},
        {h, y, {0, -1.0, 0}, {0, 4.0, 0}, "vertical, from below the base"},
        {h, y, {0, 1.0, 0}, {40, 1.0, -30}, "level"},
        {h, y, {0, 1.0, 0}, {40, 1.0 + 1e-12, -30}, "rise 1e-12"},
        {h, y, {0, 1.0, 0}, {40, 1.0 - 1e-9, -30}, "fall 1e-9"},
        {h, y, {0, 1.0, 0}, {40, 1.0 + 1e-6, -30}, "rise 1e-6"},
        {h, y, {0, 1.0, 0}, {40, 1.0 + 1e-3, -30}, "rise 1e-3"},
        {height_fog(2.0f, 0.0f, 0.05f), y, {0, 1.5, 0}, {1, 0.0, -2}, "steep, thin scale"},
        {height_fog(0.3f, -1.0f, 2.0f), tilted, {1, 2, 3}, {-4, -1, -6}, "tilted up"},
        {layer_fog(0.5f, 1.0f), y, {0, 3.0, 0}, {5, -0.5, -10}, "layer, entering"},
        {layer_fog(0.5f, 1.0f), y, {0, 0.2, 0}, {5, 0.7, -10}, "layer, inside"},
        {layer_fog(0.5f, 1.0f), y, {0, 0.5, 0}, {7, 0.5, -7}, "layer, level inside"},
        {layer_fog(0.5f, 1.0f), tilted, {0, 0.0, 0}, {2, 4.0, 1}, "layer, tilted, leaving"},
    };
    for (const Case& c : cases) {
        const double got = ground_fog_depth(c.fog, c.up, c.a, c.b);
        const double want = quadrature(c.fog, c.up, c.a, c.b);
        EXPECT_NEAR(got, want, quadrature_bound(c.fog, c.a, c.b, want)) << c.what;
        // The integral does not depend on the direction the segment is walked.
        EXPECT_NEAR(ground_fog_depth(c.fog, c.up, c.b, c.a), want,
                    quadrature_bound(c.fog, c.a, c.b, want))
            << c.what << ", reversed";
    }
    // Nothing to integrate: no density, or a point seen from itself (0, not 0 times infinity).
    EXPECT_EQ(ground_fog_depth(height_fog(0.0f, 50.0f, 0.01f), y, {0, 0, 0}, {1, -5, 0}), 0.0);
    EXPECT_EQ(ground_fog_depth(height_fog(1.0f, 50.0f, 0.01f), y, {1, -5, 0}, {1, -5, 0}), 0.0);
    // Far above a thin fog, looking down: the upper end's density underflows, the lower's not.
    const Fog thin = height_fog(1.0f, 0.0f, 0.5f);
    const glm::dvec3 high(0, 600, 0), low(0, 1, -10);
    EXPECT_NEAR(ground_fog_depth(thin, y, high, low), quadrature(thin, y, high, low, 2000000),
                1e-6 * quadrature(thin, y, high, low, 2000000));
}

constexpr int kW = 40, kH = 31;  // an odd height: the middle row's centre is on the view axis
constexpr float kNear = 0.5f, kFar = 60.0f, kFovy = 50.0f;

struct View {
    glm::dvec3 eye, forward, right, up;
};

View view_of(glm::vec3 eye, glm::vec3 target) {
    View v;
    v.eye = eye;
    v.forward = glm::normalize(glm::dvec3(target) - glm::dvec3(eye));
    v.right = glm::normalize(glm::cross(v.forward, glm::dvec3(0, 1, 0)));
    v.up = glm::cross(v.right, v.forward);
    return v;
}

// The world point at pixel (px, py)'s centre at eye depth z (along the view axis).
glm::dvec3 perspective_point(const View& v, int px, int py, double z) {
    const double t = std::tan(kFovy * M_PI / 360.0);
    const double x = (2.0 * (px + 0.5) / kW - 1.0) * t * kW / kH;
    const double y = (1.0 - 2.0 * (py + 0.5) / kH) * t;
    return v.eye + z * (v.forward + x * v.right + y * v.up);
}

FogParams params_for(const Fog& fog, const Camera& camera) {
    Scene s;
    s.width = kW;
    s.height = kH;
    s.camera = camera;
    return fog_params(fog, output_view(s, view_transform(camera)), camera);
}

// The stage's optical depth against quadrature along the test's own ray, for a perspective view
// tilted down (the top rows' rays climb, the bottom rows' descend) and a level one (the middle
// row's rays are level), at several depths and pixels.
TEST(GroundFog, StageFactorAtPixelsMatchesQuadratureAlongTheEyeRay) {
    const glm::dvec3 y(0, 1, 0);
    struct Setup {
        glm::vec3 eye, target;
        Fog fog;
    };
    const Setup setups[] = {{{0.5f, 1.8f, 3.0f}, {0.0f, 0.9f, -6.0f}, height_fog(0.4f, 0, 0.8f)},
                            {{0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, -1.0f}, height_fog(0.3f, 0.2f, 1.5f)},
                            {{0.5f, 1.8f, 3.0f}, {0.0f, 0.9f, -6.0f}, layer_fog(0.3f, 1.2f)}};
    for (const Setup& st : setups) {
        const Camera cam =
            look_at(st.eye, st.target, {0, 1, 0}, kFovy, float(kW) / float(kH), kNear, kFar);
        const FogParams fp = params_for(st.fog, cam);
        const View v = view_of(st.eye, st.target);
        for (const int py : {0, 7, kH / 2, 22, kH - 1})
            for (const int px : {0, 13, kW - 1})
                for (const double z : {1.0, 4.5, 20.0, 55.0}) {
                    // The window depth of eye depth z, as the viewport gives it (in [0, 1], 0 at
                    // the near plane), rounded to the float the depth check holds.
                    const float d = float(kFar * (z - kNear) / (z * (kFar - kNear)));
                    const double zd = double(kFar) * kNear / (kFar - double(d) * (kFar - kNear));
                    const glm::dvec3 p = perspective_point(v, px, py, zd);
                    const double want = quadrature(st.fog, y, v.eye, p);
                    const double got = fog_coordinate(fp, px, py, d);
                    // The stage maps the depth back through the float normalization: as if d
                    // were off by 4 units of 2^-24, the eye depth is off by
                    // dz = z^2 (far - near) / (far near) 2^-22, the length by dz / z of itself
                    // and the height by at most |p - eye| dz / z; the optical depth, relatively,
                    // by dz / z (1 + |p - eye| / H) (docs/fog.md, the error model).
                    const double dz = zd * zd * (kFar - kNear) / (kFar * kNear) * 0x1p-22;
                    const double reach = glm::length(p - v.eye) / st.fog.scale_height;
                    const double tolerance = (1e-6 + dz / zd * (1.0 + reach)) * want;
                    EXPECT_NEAR(got, want, tolerance + quadrature_bound(st.fog, v.eye, p, want))
                        << to_string(st.fog.mode) << " pixel (" << px << ", " << py << ") z " << z
                        << ": relative error " << (got - want) / want;
                    EXPECT_NEAR(fog_factor(st.fog, float(got)), std::exp(-want), 1e-5);
                }
    }
}

// A parallel view: each pixel's ray is its projector, from the PRP's plane to the surface.
TEST(GroundFog, ParallelViewIntegratesAlongTheProjector) {
    Camera c;
    c.projection = Projection::Parallel;
    c.vrp = {0.0f, 2.0f, 0.0f};
    c.vpn = glm::normalize(glm::vec3(0.0f, 0.6f, 1.0f));  // looking down at the ground
    c.vup = {0, 1, 0};
    c.umin = -4, c.umax = 4, c.vmin = -3, c.vmax = 3;
    c.prp = {0.0f, 0.0f, 5.0f};  // over the window's centre: projectors along -VPN
    c.front = 2.0f, c.back = -30.0f;
    const Fog fog = height_fog(0.5f, 0.0f, 0.6f);
    const FogParams fp = params_for(fog, c);
    const ViewBasis b = view_basis(c);
    const auto world = [&](double u, double v, double n) {
        return glm::dvec3(c.vrp) + u * glm::dvec3(b.u) + v * glm::dvec3(b.v) + n * glm::dvec3(b.n);
    };
    for (const int py : {0, 15, kH - 1})
        for (const int px : {0, 21})
            for (const float d : {0.1f, 0.5f, 0.9f}) {
                const double u = c.umin + (px + 0.5) / kW * (c.umax - c.umin);
                const double v = c.vmax - (py + 0.5) / kH * (c.vmax - c.vmin);
                const double n = c.front + double(d) * (c.back - c.front);
                const glm::dvec3 a = world(u, v, c.prp.z), p = world(u, v, n);
                const double want = quadrature(fog, {0, 1, 0}, a, p);
                EXPECT_NEAR(fog_coordinate(fp, px, py, d), want, 1e-5 * want + 1e-9)
                    << "pixel (" << px << ", " << py << ") depth " << d;
            }
}

// ---- rendered ------------------------------------------------------------------------------

constexpr double kWall = 6.0;  // the wall's distance from the eye
const glm::vec4 kColour{0.9f, 0.5f, 0.2f, 1.0f};
const glm::vec3 kBackground{0.1f, 0.1f, 0.1f};
const glm::vec3 kEye{0.0f, 1.0f, 0.0f};

// The eye 1 unit up looking level down -z at a wall at z = -kWall filling the view (heights
// about -1.8 to 3.8), one unlit colour of alpha `alpha`.
Scene wall_scene(const Fog& fog, float alpha) {
    Scene s = facing_quad_scene({kW, kH, kEye, float(kWall), 12.0f, kFovy, kNear, kFar,
                                 glm::vec4(glm::vec3(kColour), alpha), kBackground});
    s.fog = fog;
    return s;
}

// The optical depth from the eye to the wall's point at pixel (px, py), by the integral of the
// density written out: d0 L H (rho(lo) - rho(hi)) / (hi - lo) for the exponential (d0 L rho on
// the level row), d0 L times the fraction below the top for the layer.
double analytic_depth(const Fog& f, int px, int py) {
    const glm::dvec3 p =
        perspective_point(view_of(kEye, kEye + glm::vec3(0, 0, -1)), px, py, kWall);
    const double length = glm::length(p - glm::dvec3(kEye));
    const double lo = std::min(p.y, double(kEye.y)), hi = std::max(p.y, double(kEye.y));
    if (f.mode == FogMode::Layer) {
        const double below = std::clamp((f.height - lo) / (hi - lo), 0.0, 1.0);
        return f.density * length * (hi - lo > 0 ? below : lo < f.height ? 1.0 : 0.0);
    }
    const auto rho = [&](double h) { return std::exp(-(h - f.height) / f.scale_height); };
    if (hi - lo < 1e-9) return f.density * length * rho(lo);
    return f.density * length * f.scale_height * (rho(lo) - rho(hi)) / (hi - lo);
}

void expect_wall(const FrameBuffer& fb, const Fog& f, float alpha, const std::string& label) {
    double worst = 0.0;
    int wx = -1, wy = -1;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const double fog = std::exp(-analytic_depth(f, x, y));
            const glm::dvec3 fogged =
                fog * glm::dvec3(kColour) + (1.0 - fog) * glm::dvec3(f.colour);
            const glm::dvec3 want =
                double(alpha) * fogged + (1.0 - alpha) * glm::dvec3(kBackground);
            for (int k = 0; k < 3; ++k) {
                const double e =
                    std::abs(fb.rgba[(std::size_t(y) * kW + x) * 4 + k] - 255.0 * want[k]);
                if (e > worst) worst = e, wx = x, wy = y;
            }
        }
    EXPECT_LE(worst, 0.5 + 1e-3) << label << ": worst at (" << wx << ", " << wy << ")";
}

TEST(GroundFog, RenderedWallMatchesTheAnalyticIntegral) {
    const Fog fogs[] = {height_fog(0.35f, 0.0f, 0.9f), height_fog(0.2f, 1.5f, 0.4f),
                        layer_fog(0.25f, 0.3f)};
    for (const Fog& f : fogs) {
        for (const Organisation o : {Organisation::Tessera, Organisation::Heresy,
                                     Organisation::Talisman, Organisation::Tayra})
            for (const Antialias aa : {Antialias::None, Antialias::ABuffer8}) {
                // Heresy and Tayra have no anti-aliasing (options.cpp refuses it).
                const bool single = o == Organisation::Heresy || o == Organisation::Tayra;
                if (single && aa != Antialias::None) continue;
                Scene s = wall_scene(f, 1.0f);
                s.options.organisation = o;
                s.options.antialias = aa;
                Renderer r;
                FrameBuffer fb;
                r.render(s, fb);
                expect_wall(fb, f, 1.0f,
                            std::string(to_string(f.mode)) + " " + std::string(to_string(o)) + " " +
                                std::string(to_string(aa)));
            }
        // Fogged before blending, over a background that is not.
        Renderer r;
        FrameBuffer fb;
        r.render(wall_scene(f, 0.5f), fb);
        expect_wall(fb, f, 0.5f, std::string(to_string(f.mode)) + " transparent");
    }
}

TEST(GroundFog, CountsTheFoggedPixelsAndTheGoldenModelRefusesIt) {
    Renderer r;
    FrameBuffer fb;
    EXPECT_EQ(r.render(wall_scene(height_fog(0.3f, 0, 1), 1.0f), fb).pixels_fogged,
              std::uint64_t{kW} * kH);
    Scene fixed = wall_scene(layer_fog(0.3f, 0), 1.0f);
    fixed.options.arithmetic = Arithmetic::Fixed;
    EXPECT_NE(error_message([&] { r.render(fixed, fb); }).find("fog"), std::string::npos);
}

// Seen head-on, the wall's fog thickens strictly downward: every pixel's optical depth exceeds
// the one above it in the same column (above the eye the rays climb into thinner fog, below it
// they are longer and sink into thicker).
TEST(GroundFog, WallSeenHeadOnThickensStrictlyDownward) {
    for (const Fog& f : {height_fog(0.35f, 0.0f, 0.9f), height_fog(0.1f, -3.0f, 4.0f)}) {
        const Scene s = wall_scene(f, 1.0f);
        const FogParams fp = params_for(f, s.camera);
        const float d = float(kFar * (kWall - kNear) / (kWall * (kFar - kNear)));
        for (const int px : {0, kW / 2, kW - 1}) {
            double above = -1.0;
            for (int py = 0; py < kH; ++py) {
                const double tau = fog_coordinate(fp, px, py, d);
                EXPECT_GT(tau, above) << "column " << px << " row " << py;
                above = tau;
            }
        }
    }
    // A layer below the eye: the rows whose point is above it see none of it (f = 1 exactly),
    // the rows below all some.
    const Fog layer = layer_fog(0.5f, 0.5f);
    const FogParams fp = params_for(layer, wall_scene(layer, 1.0f).camera);
    const float d = float(kFar * (kWall - kNear) / (kWall * (kFar - kNear)));
    const View v = view_of(kEye, kEye + glm::vec3(0, 0, -1));
    for (int py = 0; py < kH; ++py) {
        const float tau = fog_coordinate(fp, kW / 2, py, d);
        if (perspective_point(v, kW / 2, py, kWall).y > layer.height)
            EXPECT_EQ(fog_factor(layer, tau), 1.0f) << "row " << py;
        else
            EXPECT_LT(fog_factor(layer, tau), 1.0f) << "row " << py;
    }
}

}  // namespace
}  // namespace tessera
