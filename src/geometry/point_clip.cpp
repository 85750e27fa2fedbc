// Points: kept or dropped by their centre's outcode.
#include "geometry/point_clip.h"

#include "geometry/trivial_reject.h"

namespace tessera {

void select_points(std::span<const std::uint32_t> points, std::span<const std::uint8_t> codes,
                   const ClipPlanes& planes, std::span<std::uint8_t> used,
                   FrameVector<IndexPoint>& out) {
    out.clear();
    const std::uint8_t outside =
        planes.mode == ClipMode::Scissor ? std::uint8_t(kFront | kGuard) : std::uint8_t(0x3f);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::uint32_t v = points[i];
        if (codes[v] & outside) continue;
        used[v] = 1;
        out.push_back({v, static_cast<std::uint32_t>(i)});
    }
}

}  // namespace tessera
