// Talisman's TREC texture compression in the gallery (section 1.2.2): one generated picture
// (smooth colour gradients, a sharp-edged disc and thin grid lines: what a JPEG-like codec keeps
// and what it smears) on four panels, stored as rgba8, bc7, trec at quality 75 and trec at 20,
// magnified so that each 8x8 tile's ringing and blocking is seen.
#include "scene/gallery_trec.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "scene/gallery_build.h"

namespace tessera {
namespace {

std::shared_ptr<const Texture> test_card(int n) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(static_cast<std::size_t>(n) * n * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(n);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(n);
            // A sunset: warm at the bottom, deep blue at the top, a little hue along u.
            glm::vec3 c =
                glm::mix(glm::vec3(0.98f, 0.62f, 0.25f), glm::vec3(0.15f, 0.25f, 0.6f), v);
            c.r *= 0.8f + 0.2f * u;
            const float d = std::hypot(u - 0.62f, v - 0.42f);
            if (d < 0.2f) c = {0.98f, 0.9f, 0.45f};  // the sun, a hard edge
            if (d >= 0.2f && d < 0.23f) c *= 0.55f;  // its dark rim
            if (v > 0.78f && std::fmod(u * 8.0f, 1.0f) < 0.5f) c = glm::vec3(0.05f);  // a frieze
            if (x % 16 == 0 || y % 16 == 0) c = glm::vec3(1.0f);  // one-texel lines
            for (int k = 0; k < 3; ++k)
                rgba.push_back(
                    static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f));
            rgba.push_back(255);
        }
    return Texture::create("test card", n, n, rgba);
}

}  // namespace

GalleryScene trec_textures(int w, int h) {
    Scene s = gallery_frame(w, h, {0.08f, 0.08f, 0.1f}, {0.0f, 0.0f, 5.6f}, {0.0f, 0.0f, 0.0f},
                            45.0f, 0.5f, 50.0f, glm::vec3(1.0f));

    const std::shared_ptr<const Texture> card = test_card(64);
    const std::shared_ptr<const Texture> stored[4] = {
        card, Texture::compress(card, TextureFormat::BC7),
        Texture::compress(card, TextureFormat::TREC, 75),
        Texture::compress(card, TextureFormat::TREC, 20)};
    // Left to right, top to bottom: rgba8, bc7; trec 75, trec 20.
    for (int i = 0; i < 4; ++i) {
        Material m;
        m.name = std::string(to_string(stored[i]->format()));
        m.od = {1, 1, 1};
        m.ka = 1.0f;
        m.kd = 0.0f;  // unlit: the texels as stored
        m.texture = stored[i];
        m.sampler.mode = TextureMode::Replace;
        m.sampler.wrap_s = m.sampler.wrap_t = TextureWrap::Clamp;
        const auto id = static_cast<std::uint32_t>(s.materials.size());
        s.materials.push_back(m);
        const glm::vec3 at(i % 2 ? 1.05f : -1.05f, i < 2 ? 1.05f : -1.05f, 0.0f);
        s.objects.push_back({m.name, std::make_shared<const Mesh>(make_plane(1, 1)),
                             glm::translate(glm::mat4(1.0f), at), id});
    }
    return {"trec_textures",
            "TREC: one picture stored as rgba8, bc7 (top), trec quality 75 and 20 (bottom)", s};
}

}  // namespace tessera
