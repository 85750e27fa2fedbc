// Differential tests of screen rectangles (rect_overlay.h) against the reference renderer's
// GL_QUADS in glOrtho's window coordinates: a fill on top, a fill depth-tested against a lit
// sphere at a window depth that cuts through it, and a texture magnified 4 times by nearest
// filtering, with and without culling (docs/testing.md, "Rectangles").
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "differential.h"

namespace tessera::reference {
namespace {

Scene rect_scene(CullMode cull) {
    Scene s;
    s.width = kWidth;
    s.height = kHeight;
    s.background = {0.1f, 0.1f, 0.15f};
    s.camera = look_at({0, 1.5f, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, float(kWidth) / float(kHeight),
                       0.1f, 100.0f);
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(0.2f);
    Light key;
    key.type = LightType::Point;
    key.position = {3, 4, 5};
    key.colour = glm::vec3(0.9f);
    s.lights = {ambient, key};
    Material m;
    m.od = {0.3f, 0.5f, 0.9f};
    m.ks = 0.5f;
    m.n = 30.0f;
    s.materials.push_back(m);
    s.objects.push_back(
        {"ball", std::make_shared<const Mesh>(make_sphere(1.0f, 24, 48)), glm::mat4(1.0f), 1});
    s.options.cull = cull;
    ScreenRect top;
    top.position = {100.25f, 60.5f};
    top.size = {50.0f, 16.0f};
    top.colour = {0.9f, 0.2f, 0.2f};
    ScreenRect cut;  // between the sphere's nearest and farthest visible depths
    cut.position = {70.5f, 80.25f};
    cut.size = {120.0f, 40.0f};
    cut.colour = {0.2f, 0.9f, 0.2f};
    cut.depth = 0.9785f;
    std::vector<std::uint8_t> texels;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool on = (x + y) % 2 == 0;
            texels.insert(texels.end(), {std::uint8_t(on ? 250 : 20), std::uint8_t(x * 30),
                                         std::uint8_t(y * 30), 255});
        }
    ScreenRect blit;
    blit.position = {200.0f, 140.0f};
    blit.size = {32.0f, 32.0f};
    blit.texture = Texture::create("tiles", 8, 8, texels);
    blit.sampler.filter = TextureFilter::Nearest;
    s.rects = {top, cut, blit};
    return gl_profile(s);
}

TEST(Reference, RectsMatchLlvmpipe) {
    for (const CullMode cull : {CullMode::None, CullMode::Back, CullMode::Front})
        expect_within(rect_scene(cull), fmt::format("rects/cull_{}", to_string(cull)), kLit);
}

}  // namespace
}  // namespace tessera::reference
