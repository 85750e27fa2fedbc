// Environment maps against llvmpipe (docs/environment-maps.md): GL's GL_REFLECTION_MAP texgen is
// per vertex, tessera's reflection per pixel; they agree where the interpolated per-vertex
// reflections point where the per-pixel one does. A flat mirror whose vertices are all at one
// distance L from the eye is such a place: GL interpolates r_i = reflect(P_i / L) with the
// point's own barycentrics, which sums to reflect(P) / L, and a cube map's lookup does not see a
// vector's length. So a square mirror centred on the view axis, facing the eye, under a wide
// field of view that reaches five faces, must match face, texel and filtering.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "differential.h"
#include "raster/environment_map.h"

namespace tessera::reference {
namespace {

// Face f of a cube map of the direction's colour, (d + 1) / 2 for the unit direction d through
// each texel's centre (OpenGL's table 3.21 read backwards): continuous across the faces' edges,
// so that a pixel whose reflection lies on an edge reads nearly one colour whichever face the two
// renderers' rounding picks there.
std::shared_ptr<const Texture> face(int f, int n) {
    std::vector<std::uint8_t> rgba;
    for (int row = 0; row < n; ++row)
        for (int x = 0; x < n; ++x) {
            const float sc = 2.0f * (float(x) + 0.5f) / float(n) - 1.0f;
            const float tc = 2.0f * (float(row) + 0.5f) / float(n) - 1.0f;
            const glm::vec3 d = glm::normalize(cube_face_direction(f, sc, tc));
            for (int k = 0; k < 3; ++k)
                rgba.push_back(std::uint8_t(std::lround((d[k] + 1.0f) * 127.5f)));
            rgba.push_back(255);
        }
    return Texture::create("face", n, n, rgba);
}

Scene mirror_square(TextureFilter filter, int face_size) {
    Scene s;
    s.width = kWidth;
    s.height = kWidth;  // square: the mirror's corners are the view's
    s.background = {0, 0, 0};
    // Looking along a direction of no axis, so that eye space is not world space (GL's texture
    // matrix and tessera's world-space lookup both matter).
    const glm::vec3 forward = glm::normalize(glm::vec3(1.0f, 0.5f, -1.0f));
    s.camera = look_at({0, 0, 0}, forward, {0, 1, 0}, 120.0f, 1.0f, 0.5f, 20.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    s.lights = {ambient};
    auto map = std::make_shared<EnvironmentMap>();
    map->kind = EnvironmentKind::Cube;
    for (int f = 0; f < 6; ++f) map->faces[static_cast<std::size_t>(f)] = face(f, face_size);
    map->sampler.filter = filter;
    map->sampler.wrap_s = map->sampler.wrap_t = TextureWrap::Clamp;
    Material m;
    m.name = "mirror";
    m.environment = map;
    s.materials.push_back(m);
    // The plane's four corners 2 along the view axis and (+-4, +-4) across it: all at distance 6
    // from the eye, facing it.
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    glm::mat4 t(1.0f);
    t[0] = glm::vec4(4.0f * right, 0.0f);
    t[1] = glm::vec4(4.0f * up, 0.0f);
    t[2] = glm::vec4(-forward, 0.0f);
    t[3] = glm::vec4(2.0f * forward, 1.0f);
    s.objects.push_back({"mirror", std::make_shared<Mesh>(make_plane(1, 1)), t, 1});
    return gl_profile(s);
}

TEST(Reference, CubeMappedMirrorMatchesGlReflectionMap) {
    // Magnified (64-texel faces over the view's 256 pixels), bilinear: the filters' fractions.
    // Measured 57.0 dB, none over 2/255.
    expect_within(mirror_square(TextureFilter::Bilinear, 64), "environment/bilinear", kNoOutliers);
    // Nearest: the same texels but where a coordinate lies within rounding of a texel's edge,
    // where neighbours differ by up to 4/255 (measured 72.6 dB, 53 pixels over by 3).
    expect_within(mirror_square(TextureFilter::Nearest, 64), "environment/nearest", {70.0, 0.002});
}

}  // namespace
}  // namespace tessera::reference
