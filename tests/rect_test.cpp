// Screen rectangles (rect_overlay.h): a fill covers exactly the pixels whose centres lie inside
// it, on top of what is nearer, or hidden where the scene is nearer than its depth; a texture
// magnified by nearest filtering shows each texel as a block, upright, (0, 0) at the bottom-left;
// culling leaves rectangles alone; and the scene keys and their refusals.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "pixel_scene.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr int kW = 64, kH = 48;

// A grey background and a red square filling the middle of the image at window depth 1/2 (a
// parallel camera whose window is the viewport, pixel_scene.h: depth is linear in z).
Scene base_scene() {
    Scene s = window_scene::pixel_scene(kW, kH);
    s.background = {0.5f, 0.5f, 0.5f};
    // Image columns 16..47, rows 12..35 (y down): world x 16..48, y 12..36 (y up), z 0.
    window_scene::add_rect(s, "square", {16, 12, 48, 36, 0}, {1, 0, 0});
    return s;
}

glm::ivec3 pixel(const FrameBuffer& fb, int x, int y) {
    const std::size_t i = (std::size_t(y) * kW + x) * 4;
    return {fb.rgba[i], fb.rgba[i + 1], fb.rgba[i + 2]};
}

bool inside(int x, int y, int x0, int y0, int x1, int y1) {
    return x >= x0 && x < x1 && y >= y0 && y < y1;
}

TEST(Rects, FillsOnTopAndAtTheirDepth) {
    for (const CullMode cull : {CullMode::None, CullMode::Back, CullMode::Front}) {
        Scene s = base_scene();
        s.options.cull = cull;
        ScreenRect top;  // over the square's left edge, on top
        top.position = {10.3f, 20.4f};
        top.size = {12.0f, 8.0f};  // pixel centres x + 1/2 in [10.3, 22.3): 10..21; 20..27
        top.colour = {0, 0, 1};
        ScreenRect behind;  // over the square's right edge, behind it (0.75 > 0.5)
        behind.position = {40.6f, 5.6f};
        behind.size = {20.0f, 20.0f};  // pixels 41..60, 6..25
        behind.colour = {0, 1, 0};
        behind.depth = 0.75f;
        s.rects = {top, behind};
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        int wrong = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                glm::ivec3 e(128, 128, 128);
                const bool square = inside(x, y, 16, 12, 48, 36) && cull != CullMode::Front;
                if (inside(x, y, 41, 6, 61, 26)) e = {0, 255, 0};
                if (square) e = {255, 0, 0};
                if (inside(x, y, 10, 20, 22, 28)) e = {0, 0, 255};
                wrong += pixel(fb, x, y) != e;
            }
        EXPECT_EQ(wrong, 0) << "cull " << to_string(cull);
    }
}

TEST(Rects, TextureIsUprightAndMagnifiedByNearest) {
    // Texels, rows as an image's, top first: red, green; blue, white. The blit shows them upright:
    // texture coordinate (0, 0) at the rectangle's bottom-left corner is the last row's first.
    const std::vector<std::uint8_t> rgba = {255, 0, 0,   255, 0,   255, 0,   255,
                                            0,   0, 255, 255, 255, 255, 255, 255};
    Scene s = base_scene();
    s.objects.clear();
    ScreenRect t;
    t.position = {8.0f, 4.0f};
    t.size = {20.0f, 30.0f};
    t.texture = Texture::create("quads", 2, 2, rgba);
    t.sampler.filter = TextureFilter::Nearest;
    t.sampler.mode = TextureMode::Blend;  // white times the texel
    s.rects = {t};
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    int wrong = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            glm::ivec3 e(128, 128, 128);
            if (inside(x, y, 8, 4, 28, 34)) {
                const bool right = x >= 18, top = y < 19;
                e = top ? (right ? glm::ivec3(0, 255, 0) : glm::ivec3(255, 0, 0))
                        : (right ? glm::ivec3(255) : glm::ivec3(0, 0, 255));
            }
            wrong += pixel(fb, x, y) != e;
        }
    EXPECT_EQ(wrong, 0);
}

TEST(Rects, SceneKeysAreReadAndBadOnesRefused) {
    const std::string head = "{\"objects\": [], \"rects\": [";
    const Scene s = parse_scene(
        head +
            "{\"position\": [1, 2], \"size\": [3, 4], \"colour\": [0, 0.5, 1], \"depth\": 0.25}]}",
        "r.json", ".");
    ASSERT_EQ(s.rects.size(), 1u);
    EXPECT_EQ(s.rects[0].position, glm::vec2(1, 2));
    EXPECT_EQ(s.rects[0].size, glm::vec2(3, 4));
    EXPECT_EQ(s.rects[0].colour, glm::vec3(0, 0.5f, 1));
    EXPECT_EQ(s.rects[0].depth, 0.25f);
    for (const auto& [rect, key] :
         {std::pair<std::string, std::string>{"{\"size\": [3, 4]}", "rects[0]"},
          {"{\"position\": [1, 2], \"size\": [0, 4]}", "rects[0].size"},
          {"{\"position\": [1, 2], \"size\": [3, 4], \"depth\": 2}", "rects[0].depth"},
          {"{\"position\": [1, 2], \"size\": [3, 4], \"texture\": \"none\"}", "rects[0].texture"},
          {"{\"position\": [1, 2], \"size\": [3, 4], \"colour\": [2, 0, 0]}", "rects[0].colour"},
          {"{\"position\": [1, 2], \"size\": [3, 4], \"at\": 1}", "at"}}) {
        const std::string text = head + rect + "]}";  // a lambda may not capture a binding
        const std::string e = error_message([&] { parse_scene(text, "r.json", "."); });
        EXPECT_NE(e.find("r.json"), std::string::npos) << e;
        EXPECT_NE(e.find(key), std::string::npos) << rect << ": " << e;
    }
    for (const auto& [options, key] :
         {std::pair<std::string, std::string>{"{\"arithmetic\": \"fixed\"}", "rects"},
          {"{\"organisation\": \"tayra\"}", "no stencil stage"}}) {
        const std::string text =
            head + "{\"position\": [1, 2], \"size\": [3, 4]}], \"options\": " + options + "}";
        const std::string e = error_message([&] { parse_scene(text, "r.json", "."); });
        EXPECT_NE(e.find(key), std::string::npos) << options << ": " << e;
    }
}

}  // namespace
}  // namespace tessera
