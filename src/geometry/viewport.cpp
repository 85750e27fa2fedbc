// Division by w and viewport mapping (section 3.6); a frame's vertices by the vector kernel of
// viewport-inl.h.
#include "geometry/viewport.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/viewport.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "geometry/viewport-inl.h"

#if HWY_ONCE
namespace tessera {

HWY_EXPORT(ViewportVertices);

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
    HWY_DYNAMIC_DISPATCH(ViewportVertices)
    (clip.data(), used.data(), clip.size(), width, height, out.data());
}

}  // namespace tessera
#endif  // HWY_ONCE
