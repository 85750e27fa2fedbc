// Frame buffer (section 4.9): chunk colours to RGBA8 (the kernel of framebuffer-inl.h), chunk
// depths to the depth image.
#include "raster/framebuffer.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/framebuffer.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/framebuffer-inl.h"

#if HWY_ONCE
#include <algorithm>
#include <bit>
#include <cstring>

namespace tessera {

static_assert(std::endian::native == std::endian::little, "pack_rgba8 puts R in the low byte");

HWY_EXPORT(WriteChunk);

void write_chunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb) {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    HWY_DYNAMIC_DISPATCH(WriteChunk)(colour, depth, fb);
}

void write_empty_chunk(const ChunkRect& r, const glm::vec4& background, const FrameTarget& fb) {
    const std::uint32_t packed = pack_rgba8(background);
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        std::uint8_t* rgba = fb.rgba + row * 4;
        for (int x = 0; x < r.w; ++x) std::memcpy(rgba + 4 * x, &packed, 4);
        std::fill_n(fb.depth + row, r.w, 1.0f);
    }
}

}  // namespace tessera
#endif  // HWY_ONCE
