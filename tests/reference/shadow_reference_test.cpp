// Differential test of shadow maps (raster/shadow_map.h) against llvmpipe's OpenGL 1.4 depth
// textures: the casters drawn depth-only from the light with GL's own matrices for the light's
// view (gl_camera, built from the camera's parameters), copied into a GL_DEPTH_COMPONENT texture
// compared with GL_COMPARE_R_TO_TEXTURE (GL_NEAREST: tessera's pcf 1; GL_LINEAR: its 2x2), and
// the ground drawn with the light-space coordinates as texture coordinates: GL's lit fraction per
// pixel. tessera renders the same ground lit by the light alone, so each ground pixel is
// 255 cos(theta) times its fraction. Thresholds and their error model in docs/testing.md
// ("Shadow maps").
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>

#include "../flat_quad.h"
#include "differential.h"
#include "raster/shadow_map.h"
#include "reference_impl.h"
#include "shadow_views.h"

namespace tessera::reference {
namespace {

constexpr int kSide = 128;  // the image's and the map's side

// Looking straight down at a ground plane (object 0, y = 0) with a tilted parallelogram above it
// (object 1), lit by one directional light of 1 (ka = 0, kd = 1, Od = 1: a ground pixel is
// 255 cos theta times the lit fraction).
Scene ground_scene(int pcf) {
    Scene s;
    s.width = s.height = kSide;
    s.camera.vrp = {0, 5, 0};
    s.camera.vpn = {0, 1, 0};
    s.camera.vup = {0, 0, -1};
    s.camera.prp = {0, 0, 1};
    s.camera.umin = s.camera.vmin = -4.0f;
    s.camera.umax = s.camera.vmax = 4.0f;
    s.camera.front = 1.0f;
    s.camera.back = -10.0f;
    s.camera.projection = Projection::Parallel;
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(glm::vec3(2, -1, 0.3f));
    l.colour = l.specular = glm::vec3(1.0f);
    LightShadow sh;
    sh.size = kSide;
    sh.pcf = pcf;
    sh.bounds = ShadowBounds{{-6, -0.5f, -6}, {6, 2, 6}};
    l.shadow = sh;
    s.lights = {l};
    Material m;
    m.ka = 0.0f;
    m.kd = 1.0f;
    m.ks = 0.0f;
    m.od = glm::vec3(1.0f);
    s.materials = {m};
    s.options.shading = Shading::Phong;
    s.options.cull = CullMode::None;
    const glm::vec3 ground[4] = {{-6, 0, -6}, {-6, 0, 6}, {6, 0, 6}, {6, 0, -6}};
    const glm::vec3 tilted[4] = {
        {-1.0f, 1.0f, -1.0f}, {-0.6f, 1.0f, 1.0f}, {1.4f, 1.6f, 1.0f}, {1.0f, 1.6f, -1.0f}};
    s.objects.push_back({"ground", flat_quad(ground), glm::mat4(1.0f), 0});
    s.objects.push_back({"occluder", flat_quad(tilted), glm::mat4(1.0f), 0});
    return s;
}

void vertices(const Object& o, const glm::mat4& to_map, float r_offset, bool textured) {
    glBegin(GL_TRIANGLES);
    for (const Triangle& t : o.mesh->triangles)
        for (const std::uint32_t i : t.v) {
            const glm::vec4 w = o.transform * glm::vec4(o.mesh->positions[i], 1.0f);
            if (textured) {
                const glm::vec4 c = to_map * w;
                glTexCoord4f(c.x, c.y, c.z - r_offset * c.w, c.w);
            }
            glVertex3f(w.x, w.y, w.z);
        }
    glEnd();
}

// GL's lit fraction (0..255) at each pixel of the ground (row 0 at the top), the light camera's
// view of the scene's objects as the depth texture, its r less `r_offset` (tessera's bias, in
// window depth) compared with GL_LEQUAL.
std::vector<std::uint8_t> gl_fraction(const Scene& s, const Camera& camera, bool linear,
                                      float r_offset) {
    std::vector<std::uint8_t> buffer(std::size_t(kSide) * kSide * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide))
        throw Error("shadow reference: no OSMesa context");
    glViewport(0, 0, kSide, kSide);
    glDisable(GL_DITHER);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Pass 1: depth from the light.
    const GLCamera light = gl_camera(camera);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(light.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(light.eye_from_world));
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (const Object& o : s.objects) vertices(o, glm::mat4(1.0f), 0.0f, false);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, kSide, kSide, 0);
    const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    // Pass 2: the ground from the camera, its light-space position [0, 1]^3 as (s, t, r, q).
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const GLCamera eye = gl_camera(s.camera);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(eye.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(eye.eye_from_world));
    glm::mat4 half(0.5f);
    half[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    vertices(s.objects[0], half * light.projection * light.eye_from_world, r_offset, true);
    glFinish();
    const GLenum err = glGetError();
    glDeleteTextures(1, &tex);
    OSMesaDestroyContext(ctx);
    if (err != GL_NO_ERROR) throw Error(fmt::format("shadow reference: GL error 0x{:x}", err));
    std::vector<std::uint8_t> out(std::size_t(kSide) * kSide);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x)
            out[std::size_t(y) * kSide + x] = buffer[(std::size_t(kSide - 1 - y) * kSide + x) * 4];
    return out;
}

class ShadowFilters : public ::testing::TestWithParam<int> {};

TEST_P(ShadowFilters, MatchLlvmpipeDepthTextures) {
    const int pcf = GetParam();
    const Scene s = ground_scene(pcf);
    const Light& light = s.lights[0];
    const ShadowViews views = shadow_views(light, shadow_caster_bounds(s));
    const ShadowMap& map = views.map;
    // tessera's bias on the ground (docs/shadows.md), in the orthographic map's window depth.
    const double cos_theta = -double(light.direction.y);
    const double tan_theta = std::sqrt(1.0 - cos_theta * cos_theta) / cos_theta;
    const double offset = map.bias + map.slope_bias * 0.70710678 * pcf * map.texel * tan_theta;
    const Camera& lc = views.cameras[0];
    const std::vector<std::uint8_t> gl =
        gl_fraction(s, lc, pcf == 2, float(offset / (lc.front - lc.back)));

    Renderer r;
    FrameBuffer fb;
    RenderOutputs outputs;
    outputs.object_id = true;
    r.render(s, fb, outputs);
    int ground = 0, shadowed = 0, over = 0, worst = 0;
    double squared = 0.0;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const std::size_t i = std::size_t(y) * kSide + x;
            if (fb.object_id[i] != 1) continue;
            ++ground;
            shadowed += gl[i] < 128;
            const double expected = cos_theta * gl[i];
            const double d = std::abs(double(fb.rgba[i * 4]) - expected);
            squared += d * d;
            over += d > 2.0 + 1e-6;
            worst = std::max(worst, int(std::lround(d)));
        }
    const double psnr = 10.0 * std::log10(255.0 * 255.0 / std::max(squared / ground, 1e-12));
    fmt::print("shadow pcf {}: {} ground pixels, {} shadowed, {:.2f} dB, {} over 2/255, worst {}\n",
               pcf, ground, shadowed, psnr, over, worst);
    EXPECT_GT(shadowed, 300);
    // Measured: 79.99 dB (nearest) and 74.72 dB (bilinear), no pixel over 2/255, the largest
    // difference 1 (bilinear: llvmpipe's weights in 8-bit fixed point).
    EXPECT_GE(psnr, 60.0);
    EXPECT_EQ(over, 0);
}

INSTANTIATE_TEST_SUITE_P(Reference, ShadowFilters, ::testing::Values(1, 2),
                         [](const auto& p) { return p.param == 1 ? "nearest" : "bilinear"; });

}  // namespace
}  // namespace tessera::reference
