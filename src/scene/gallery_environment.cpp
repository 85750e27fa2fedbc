// Gallery scene for environment maps (docs/environment-maps.md): a mirror ball over a sphere map
// and a chrome torus over a cube map of the same procedural surroundings (sky, sun, a skyline,
// a checkered ground), so that the gallery still needs no files.
#include "scene/gallery_environment.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "geometry/viewing.h"
#include "raster/environment_map.h"
#include "scene/gallery_build.h"

namespace tessera {
namespace {

constexpr float kPi = 3.14159265f;

const glm::vec3 kSun = glm::normalize(glm::vec3(-0.5f, 0.45f, 0.75f));
const glm::vec3 kHorizon{0.82f, 0.86f, 0.93f};

// What is seen in world direction d (unit, y up).
glm::vec3 surroundings(const glm::vec3& d) {
    if (d.y >= 0.0f) {
        // The skyline: blocks of 24 sectors of azimuth, each of its own height and colour.
        const float azimuth = std::atan2(d.z, d.x) / (2.0f * kPi) + 0.5f;
        const int sector = std::min(23, static_cast<int>(azimuth * 24.0f));
        const std::uint32_t h = (static_cast<std::uint32_t>(sector) + 7u) * 2654435761u;
        const float height = 0.06f + 0.16f * static_cast<float>(h >> 24) / 255.0f;
        if (d.y < height) {
            const glm::vec3 colours[4] = {
                {0.55f, 0.25f, 0.2f}, {0.85f, 0.6f, 0.3f}, {0.25f, 0.5f, 0.5f}, {0.4f, 0.4f, 0.5f}};
            const glm::vec3 c = colours[(h >> 8) & 3u];
            // Lit windows in rows and columns.
            const bool window = std::fmod(azimuth * 24.0f * 6.0f, 1.0f) < 0.4f &&
                                std::fmod(d.y * 60.0f, 1.0f) < 0.45f;
            return window ? glm::vec3(0.95f, 0.9f, 0.6f) : c;
        }
        glm::vec3 sky = glm::mix(kHorizon, glm::vec3(0.12f, 0.3f, 0.72f), std::sqrt(d.y));
        const float c = glm::dot(d, kSun);
        if (c > 0.9985f) return {1.0f, 0.95f, 0.8f};
        sky += glm::vec3(1.0f, 0.75f, 0.45f) * 0.6f * std::pow(std::max(c, 0.0f), 64.0f);
        return glm::min(sky, glm::vec3(1.0f));
    }
    // The ground plane y = -1, checkered as the floor's texture lies on it (squares of 2
    // units, its colours), hazing into the horizon.
    const glm::vec3 p = d / -d.y;
    const int cx = static_cast<int>(std::floor((p.x + 8.0f) / 2.0f));
    const int cz = static_cast<int>(std::floor((8.0f - p.z) / 2.0f));
    const glm::vec3 ground =
        (cx + cz) % 2 == 0 ? glm::vec3(0.9f, 0.9f, 0.85f) : glm::vec3(0.15f, 0.2f, 0.45f);
    const float distance = std::sqrt(p.x * p.x + p.z * p.z);
    return glm::mix(ground, kHorizon, 1.0f - std::exp(-distance / 20.0f));
}

void put(std::vector<std::uint8_t>& rgba, const glm::vec3& c) {
    for (int k = 0; k < 3; ++k)
        rgba.push_back(static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f));
    rgba.push_back(255);
}

// Face f of the cube map: texel (i, k), k from the top, looks along major + sc S + tc T
// (OpenGL 2.1 table 3.21 read backwards).
std::shared_ptr<const Texture> cube_face(int f, int n) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(static_cast<std::size_t>(n) * n * 4);
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) {
            const float sc = 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n) - 1.0f;
            const float tc = 2.0f * (static_cast<float>(k) + 0.5f) / static_cast<float>(n) - 1.0f;
            put(rgba, surroundings(glm::normalize(cube_face_direction(f, sc, tc))));
        }
    return Texture::create("surroundings cube face", n, n, rgba);
}

// The sphere map of the surroundings for a camera of axes `b`: texel (s, t) is what a mirror
// ball shows there under a parallel camera, GL_SPHERE_MAP inverted; outside the disc, the rim's
// colour (straight behind the ball).
std::shared_ptr<const Texture> sphere_map(const ViewBasis& b, int n) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(static_cast<std::size_t>(n) * n * 4);
    for (int row = 0; row < n; ++row)
        for (int i = 0; i < n; ++i) {
            const float x = 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n) - 1.0f;
            const float y = 1.0f - 2.0f * (static_cast<float>(row) + 0.5f) / static_cast<float>(n);
            const float nz2 = 1.0f - x * x - y * y;
            glm::vec3 r(0.0f, 0.0f, -1.0f);
            if (nz2 > 0.0f) {
                const float nz = std::sqrt(nz2);
                r = {2.0f * nz * x, 2.0f * nz * y, 2.0f * nz2 - 1.0f};
            }
            put(rgba, surroundings(glm::normalize(r.x * b.u + r.y * b.v + r.z * b.n)));
        }
    return Texture::create("surroundings sphere map", n, n, rgba);
}

}  // namespace

GalleryScene environment_maps(int w, int h) {
    Scene s = gallery_frame(w, h, kHorizon, {0.0f, 0.9f, 4.6f}, {0.0f, -0.1f, 0.0f}, 45.0f, 0.5f,
                            100.0f, glm::vec3(0.3f));
    s.lights.push_back(directional_light(-kSun, {0.9f, 0.85f, 0.75f}));
    s.options.cull = CullMode::Back;

    Material floor;
    floor.name = "floor";
    floor.od = {1, 1, 1};
    floor.texture = make_procedural_texture("checker", 256);
    const auto floor_id = static_cast<std::uint32_t>(s.materials.size());
    s.materials.push_back(floor);

    auto sphere_env = std::make_shared<EnvironmentMap>();
    sphere_env->kind = EnvironmentKind::Sphere;
    sphere_env->faces[0] = sphere_map(view_basis(s.camera), 256);
    sphere_env->sampler.wrap_s = sphere_env->sampler.wrap_t = TextureWrap::Clamp;
    sphere_env->reflectivity = 0.9f;
    Material ball;
    ball.name = "mirror_ball";
    ball.od = {0.9f, 0.9f, 0.95f};
    ball.kd = 0.3f;
    ball.ks = 0.9f;
    ball.n = 80.0f;
    ball.shading = Shading::Phong;
    ball.environment = sphere_env;
    const auto ball_id = static_cast<std::uint32_t>(s.materials.size());
    s.materials.push_back(ball);

    auto cube_env = std::make_shared<EnvironmentMap>();
    cube_env->kind = EnvironmentKind::Cube;
    for (int f = 0; f < 6; ++f) cube_env->faces[static_cast<std::size_t>(f)] = cube_face(f, 128);
    cube_env->sampler.wrap_s = cube_env->sampler.wrap_t = TextureWrap::Clamp;
    cube_env->reflectivity = 0.8f;
    Material chrome = ball;
    chrome.name = "chrome";
    chrome.od = {0.85f, 0.85f, 0.9f};
    chrome.environment = cube_env;
    const auto chrome_id = static_cast<std::uint32_t>(s.materials.size());
    s.materials.push_back(chrome);

    const glm::mat4 ground = glm::rotate(
        glm::translate(glm::mat4(1.0f), {0, -1, 0}) * glm::scale(glm::mat4(1.0f), {8, 1, 8}),
        glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.objects.push_back(
        {"floor", std::make_shared<const Mesh>(make_plane(16, 16)), ground, floor_id});
    s.objects.push_back({"mirror_ball", std::make_shared<const Mesh>(make_sphere(0.85f, 64, 128)),
                         glm::translate(glm::mat4(1.0f), {-1.05f, -0.15f, 0.0f}), ball_id});
    const glm::mat4 ring = glm::rotate(glm::translate(glm::mat4(1.0f), {1.15f, -0.05f, -0.2f}),
                                       glm::radians(60.0f), glm::vec3(1, 0, 0));
    s.objects.push_back({"chrome_torus",
                         std::make_shared<const Mesh>(make_torus(0.65f, 0.28f, 96, 48)), ring,
                         chrome_id});
    return {"environment_maps",
            "environment maps: a mirror ball over a sphere map, a chrome torus over a cube map", s};
}

}  // namespace tessera
