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
#include <limits>

namespace tessera {

static_assert(std::endian::native == std::endian::little, "pack_rgba8 puts R in the low byte");

HWY_EXPORT(WriteChunk);
HWY_EXPORT(WriteChunkDepth);

void write_chunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb) {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    HWY_DYNAMIC_DISPATCH(WriteChunk)(colour, depth, fb);
}

void write_chunk_depth(const ChunkRect& rect, const float* depth, const FrameTarget& fb) {
    HWY_DYNAMIC_DISPATCH(WriteChunkDepth)(rect, depth, fb);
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

namespace {

// The primitive most of a pixel's samples name; kNoPrimitive when the background wins.
std::uint32_t majority(const std::uint32_t* ids, int n) {
    std::uint32_t best = kNoPrimitive;
    int best_count = 0;
    for (int s = 0; s < n; ++s) {
        int count = 0;
        for (int t = 0; t < n; ++t) count += ids[t] == ids[s];
        if (count > best_count || (count == best_count && ids[s] < best)) {
            best = ids[s];
            best_count = count;
        }
    }
    return best;
}

// The two objects most of a pixel's samples show and their shares (FrameBuffer::coverage):
// counted by object, so the triangles of one mesh add up; ties to the lower object number.
void write_coverage(const DepthChunk& dc, int local, const OutputTarget& out, std::size_t pixel) {
    constexpr int kMaxSamples = 16;
    std::uint32_t objects[kMaxSamples];
    int counts[kMaxSamples];
    int distinct = 0;
    for (int s = 0; s < dc.samples; ++s) {
        const std::uint32_t id = dc.id[local * dc.samples + s];
        if (id == kNoPrimitive) continue;
        const std::uint32_t object = out.sources[id].object;
        int k = 0;
        while (k < distinct && objects[k] != object) ++k;
        if (k == distinct) {
            objects[distinct] = object;
            counts[distinct++] = 0;
        }
        ++counts[k];
    }
    std::uint32_t* ids = out.coverage_object + pixel * 2;
    float* shares = out.coverage + pixel * 2;
    for (int slot = 0; slot < 2; ++slot) {
        int best = -1;
        for (int k = 0; k < distinct; ++k)
            if (counts[k] > 0 && (best < 0 || counts[k] > counts[best] ||
                                  (counts[k] == counts[best] && objects[k] < objects[best])))
                best = k;
        ids[slot] = best < 0 ? 0u : objects[best];
        shares[slot] =
            best < 0 ? 0.0f : static_cast<float>(counts[best]) / static_cast<float>(dc.samples);
        if (best >= 0) counts[best] = 0;
    }
}

void write_background(const OutputTarget& out, std::size_t pixel, int n) {
    if (out.eye_depth)
        std::fill_n(out.eye_depth + pixel, n, std::numeric_limits<float>::infinity());
    if (out.object) std::fill_n(out.object + pixel, n, 0u);
    if (out.primitive) std::fill_n(out.primitive + pixel, n, 0u);
    if (out.normal) std::fill_n(out.normal + pixel * 3, 3 * n, 0.0f);
}

void write_no_coverage(const OutputTarget& out, std::size_t pixel, int n) {
    if (!out.coverage) return;
    std::fill_n(out.coverage_object + pixel * 2, 2 * n, 0u);
    std::fill_n(out.coverage + pixel * 2, 2 * n, 0.0f);
}

}  // namespace

void write_chunk_outputs(const DepthChunk& dc, const OutputTarget& out) {
    const ChunkRect& r = dc.rect;
    for (int y = 0; y < r.h; ++y) {
        const int py = r.y0 + y;
        for (int x = 0; x < r.w; ++x) {
            const int px = r.x0 + x;
            const int local = y * r.w + x;
            const std::size_t pixel = static_cast<std::size_t>(py) * out.width + px;
            const std::uint32_t id =
                dc.samples == 1 ? dc.id[local] : majority(dc.id + local * dc.samples, dc.samples);
            if (out.coverage) write_coverage(dc, local, out, pixel);
            if (id == kNoPrimitive) {
                write_background(out, pixel, 1);
                continue;
            }
            const PrimitiveSource& src = out.sources[id];
            if (out.object) out.object[pixel] = src.object;
            if (out.primitive) out.primitive[pixel] = src.triangle;
            if (out.normal) std::memcpy(out.normal + pixel * 3, &src.normal, 3 * sizeof(float));
            if (out.eye_depth) {
                const Primitive& p = out.primitives[id];
                const float window = dc.samples == 1 ? dc.depth[local] : p.eval(p.z, px, py);
                const glm::dvec4 v =
                    out.window_to_vrc * glm::dvec4(px + 0.5, py + 0.5, double(window), 1.0);
                out.eye_depth[pixel] = static_cast<float>(out.prp_n - v.z / v.w);
            }
        }
    }
}

void write_empty_chunk_outputs(const ChunkRect& r, const OutputTarget& out) {
    for (int y = 0; y < r.h; ++y) {
        write_background(out, static_cast<std::size_t>(r.y0 + y) * out.width + r.x0, r.w);
        write_no_coverage(out, static_cast<std::size_t>(r.y0 + y) * out.width + r.x0, r.w);
    }
}

}  // namespace tessera
#endif  // HWY_ONCE
