// Procedural colour patterns by texture coordinate: stone, rings and checker, for vertex colours
// (apply_pattern) and procedural textures alike. Deterministic on every platform: integer hash
// noise, no global state.
#include "scene/patterns.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tessera::patterns {
namespace {

// A 32-bit integer hash (the finaliser of MurmurHash3): deterministic on every platform.
std::uint32_t hash(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x85ebca6bu;
    x ^= x >> 13;
    x *= 0xc2b2ae35u;
    x ^= x >> 16;
    return x;
}

float hash01(int x, int y, std::uint32_t seed) {
    const std::uint32_t h = hash(static_cast<std::uint32_t>(x) * 0x9e3779b9u ^
                                 hash(static_cast<std::uint32_t>(y) + seed));
    return static_cast<float>(h >> 8) / static_cast<float>(1u << 24);
}

// Bilinearly interpolated lattice noise in [0, 1).
float value_noise(float x, float y, std::uint32_t seed) {
    const float fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const float tx = x - fx, ty = y - fy;
    const float a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
    const float c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
    return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

// Keeps pattern lookups finite and in a sane range for texture coordinates of any size.
float wrap(float t) { return std::isfinite(t) ? t - 1024.0f * std::floor(t / 1024.0f) : 0.0f; }

// The noise's argument: as given while its lattice index fits an int with room to spare, wrapped
// beyond (where a float has no fraction left anyway).
float noise_coord(float t) { return std::fabs(t) < 1048576.0f ? t : wrap(t); }

}  // namespace

glm::vec4 rings(glm::vec2 uv) {
    // The thesis's figure 5.4 cube: white with a red ring of radius 0.3-0.4 around the face's
    // centre, edges softened over 0.02 since the colour is only sampled at vertices.
    const float d = glm::length(uv - glm::vec2(0.5f));
    const float t = std::clamp((0.05f - std::fabs(d - 0.35f)) / 0.02f + 0.5f, 0.0f, 1.0f);
    const glm::vec3 white(1.0f), red(0.85f, 0.08f, 0.08f);
    return glm::vec4(white + (red - white) * t, 1.0f);
}

glm::vec4 stone(glm::vec2 uv) {
    // Blocks 1/4 wide and 1/6 high, every other row offset by half a block, separated by darker
    // mortar; each block its own grey, mottled by lattice noise.
    const float y = wrap(uv.y) * 6.0f;
    const float row = std::floor(y);
    const float x = wrap(uv.x) * 4.0f + (static_cast<int>(row) % 2 != 0 ? 0.5f : 0.0f);
    const float col = std::floor(x);
    const float fx = x - col, fy = y - row;
    const float mortar = 0.06f;
    if (fx < mortar || fy < mortar * 1.5f) return glm::vec4(glm::vec3(0.32f), 1.0f);
    const float block = 0.42f + 0.25f * hash01(static_cast<int>(col), static_cast<int>(row), 7u);
    const float mottle =
        0.7f * value_noise(noise_coord(uv.x) * 40.0f, noise_coord(uv.y) * 40.0f, 11u) +
        0.3f * value_noise(noise_coord(uv.x) * 97.0f, noise_coord(uv.y) * 97.0f, 13u);
    const float grey = std::clamp(block + 0.22f * (mottle - 0.5f), 0.0f, 1.0f);
    return glm::vec4(grey, grey, grey * 0.97f, 1.0f);
}

glm::vec4 checker(glm::vec2 uv) {
    // A vertex on the last line (u or v exactly 1) belongs to the last square, not the next.
    const auto cell = [](float t) {
        const float c = std::floor(wrap(t) * 8.0f);
        return static_cast<int>(t == 1.0f ? 7.0f : c);
    };
    const bool even = (cell(uv.x) + cell(uv.y)) % 2 == 0;
    return even ? glm::vec4(0.9f, 0.9f, 0.85f, 1.0f) : glm::vec4(0.15f, 0.2f, 0.45f, 1.0f);
}

PatternFn find(std::string_view name) {
    if (name == "rings") return rings;
    if (name == "stone") return stone;
    if (name == "checker") return checker;
    return nullptr;
}

}  // namespace tessera::patterns
