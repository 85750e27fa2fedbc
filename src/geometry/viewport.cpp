// Division by w and viewport mapping (section 3.6).
#include "geometry/viewport.h"

namespace tessera {

ScreenVertex to_screen(const glm::vec4& clip, int width, int height) {
    const float inv_w = 1.0f / clip.w;
    const float sx = 0.5f * static_cast<float>(width);  // equation 3.7
    const float sy = 0.5f * static_cast<float>(height);
    // The canonical volume's z runs from 0 (front) to -1 (back); window depth is its negation so
    // that nearer means smaller, as in OpenGL's depth range.
    return {(clip.x * inv_w + 1.0f) * sx, (1.0f - clip.y * inv_w) * sy, -clip.z * inv_w, inv_w};
}

void viewport_transform(std::span<const glm::vec4> clip, std::span<const std::uint8_t> used,
                        int width, int height, std::span<ScreenVertex> out) {
    for (std::size_t i = 0; i < clip.size(); ++i)
        if (used[i]) out[i] = to_screen(clip[i], width, height);
}

}  // namespace tessera
