// Division by w and mapping to the viewport (section 3.6, equations 3.6-3.7): homogeneous clip
// coordinates -> screen pixels with y down, window depth in [0,1] kept for the depth check, and
// 1/w kept for perspective-correct interpolation.
#pragma once

#include <span>

#include "geometry/types.h"

namespace tessera {

ScreenVertex to_screen(const glm::vec4& clip, int width, int height);

// Maps the vertices marked in `used`.
void viewport_transform(std::span<const glm::vec4> clip, std::span<const std::uint8_t> used,
                        int width, int height, std::span<ScreenVertex> out);

}  // namespace tessera
