// Compositor (section 1.2.1): warped, filtered layers over one another, chunk by chunk.
#include "compositor/compositor.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "raster/framebuffer.h"
#include "tessera/error.h"

namespace tessera {
namespace {

glm::dvec2 apply(const Affine2& a, double x, double y) {
    return {a.m[0] * x + a.m[1] * y + a.m[2], a.m[3] * x + a.m[4] * y + a.m[5]};
}

glm::vec4 texel(const LayerImage& l, int x, int y, std::uint64_t& reads) {
    if (x < 0 || y < 0 || x >= l.width || y >= l.height) return glm::vec4(0.0f);
    ++reads;
    const std::uint8_t* p = l.rgba + (static_cast<std::size_t>(y) * l.width + x) * 4;
    return glm::vec4(p[0], p[1], p[2], p[3]) * (1.0f / 255.0f);
}

// Window depth at the texel nearest layer point (x, y); far (1) outside the layer.
float depth_at(const LayerImage& l, double x, double y, std::uint64_t& reads) {
    const double fx = std::floor(x), fy = std::floor(y);
    if (fx < 0 || fy < 0 || fx >= l.width || fy >= l.height) return 1.0f;
    ++reads;
    return l.depth[static_cast<std::size_t>(fy) * l.width + static_cast<std::size_t>(fx)];
}

// One layer's colour at output pixel (px, py): the mean of taps.x by taps.y bilinear samples
// spread evenly over the pixel, mapped into the layer by `inv`.
glm::vec4 filtered(const LayerImage& l, const Affine2& inv, glm::ivec2 taps, int px, int py,
                   std::uint64_t& reads) {
    if (taps.x == 1 && taps.y == 1) {
        const glm::dvec2 p = apply(inv, px + 0.5, py + 0.5);
        return sample_bilinear(l, p.x, p.y, reads);
    }
    glm::vec4 sum(0.0f);
    for (int j = 0; j < taps.y; ++j)
        for (int i = 0; i < taps.x; ++i) {
            const glm::dvec2 p = apply(inv, px + (i + 0.5) / taps.x, py + (j + 0.5) / taps.y);
            sum += sample_bilinear(l, p.x, p.y, reads);
        }
    return sum / static_cast<float>(taps.x * taps.y);
}

glm::vec4 over(const glm::vec4& front, const glm::vec4& back) {
    return front + (1.0f - front.a) * back;
}

// Tiles of a layer's image (texels a side) marked when any texel in them is not transparent,
// so that a chunk skips the layers with nothing where it samples: a layer of one small object
// costs the compositor its object's chunks, not the frame's. Skipping is exact: over a
// transparent sample changes nothing.
inline constexpr int kOccupancyTile = 16;

struct PreparedLayer {
    const LayerImage* image;
    Affine2 inv;
    glm::ivec2 taps;
    int tiles_x, tiles_y;
    std::vector<std::uint8_t> occupied;  // tiles_x * tiles_y
};

void mark_occupied(PreparedLayer& p) {
    const LayerImage& l = *p.image;
    p.tiles_x = (l.width + kOccupancyTile - 1) / kOccupancyTile;
    p.tiles_y = (l.height + kOccupancyTile - 1) / kOccupancyTile;
    p.occupied.assign(static_cast<std::size_t>(p.tiles_x) * p.tiles_y, 0);
    for (int y = 0; y < l.height; ++y) {
        const std::uint8_t* row = l.rgba + static_cast<std::size_t>(y) * l.width * 4;
        std::uint8_t* tiles = p.occupied.data() + (y / kOccupancyTile) * p.tiles_x;
        for (int x = 0; x < l.width; ++x)
            if (row[4 * x + 3] | row[4 * x] | row[4 * x + 1] | row[4 * x + 2])
                tiles[x / kOccupancyTile] = 1;
    }
}

// Whether output rectangle [x0, x1) x [y0, y1) samples any texel of an occupied tile: the
// bounding box of its corners mapped into the layer, widened by the bilinear taps' one texel.
bool samples_anything(const PreparedLayer& p, int x0, int y0, int x1, int y1) {
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const glm::dvec2 corner :
         {glm::dvec2(x0, y0), glm::dvec2(x1, y0), glm::dvec2(x0, y1), glm::dvec2(x1, y1)}) {
        const glm::dvec2 q = apply(p.inv, corner.x, corner.y);
        lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
        lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
    }
    const double w = p.image->width, h = p.image->height;
    if (!(hi_x + 1.0 > 0.0 && hi_y + 1.0 > 0.0 && lo_x - 1.0 < w && lo_y - 1.0 < h)) return false;
    const int tx0 = static_cast<int>(std::max(0.0, lo_x - 1.0)) / kOccupancyTile;
    const int ty0 = static_cast<int>(std::max(0.0, lo_y - 1.0)) / kOccupancyTile;
    const int tx1 = static_cast<int>(std::min(w - 1.0, hi_x + 1.0)) / kOccupancyTile;
    const int ty1 = static_cast<int>(std::min(h - 1.0, hi_y + 1.0)) / kOccupancyTile;
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx)
            if (p.occupied[static_cast<std::size_t>(ty) * p.tiles_x + tx]) return true;
    return false;
}

// The statistics of one layer's sample at one pixel.
void count_sample(LayerCounters& k, const PreparedLayer& p, const glm::vec4& v) {
    ++k.samples;
    k.taps += static_cast<std::uint64_t>(p.taps.x * p.taps.y);
    if (v != glm::vec4(0.0f)) ++k.covered;
}

// Texels a chunk of `chunk` pixels samples through `inv`: the bounding box of its footprint
// and one texel each side for the bilinear taps (docs/layers.md, memory of a compositor).
std::uint64_t footprint_texels(const Affine2& inv, int chunk) {
    const double n = chunk;
    const auto side = [&](double a, double b) {
        return static_cast<std::uint64_t>(std::ceil(n * (std::abs(a) + std::abs(b)))) + 2;
    };
    return side(inv.m[0], inv.m[1]) * side(inv.m[3], inv.m[4]);
}

}  // namespace

Affine2 inverse(const Affine2& a) {
    const double det = a.m[0] * a.m[4] - a.m[1] * a.m[3];
    if (!(std::abs(det) > 1e-12) || !std::isfinite(det))
        throw Error(
            fmt::format("layer warp [{}, {}, {}, {}, {}, {}] is singular: it has no inverse",
                        a.m[0], a.m[1], a.m[2], a.m[3], a.m[4], a.m[5]));
    Affine2 r;
    r.m[0] = a.m[4] / det;
    r.m[1] = -a.m[1] / det;
    r.m[3] = -a.m[3] / det;
    r.m[4] = a.m[0] / det;
    r.m[2] = -(r.m[0] * a.m[2] + r.m[1] * a.m[5]);
    r.m[5] = -(r.m[3] * a.m[2] + r.m[4] * a.m[5]);
    // The identity's inverse is the identity exactly, so that a layer left in place is read
    // texel for texel (-0.0 from the negations would be harmless, but say so plainly).
    if (a.identity()) r = Affine2{};
    return r;
}

glm::ivec2 footprint_taps(const Affine2& inv) {
    // Output x steps the layer by (m0, m3), output y by (m1, m4).
    const auto taps = [](double dx, double dy) {
        const double len = std::sqrt(dx * dx + dy * dy);
        return static_cast<int>(
            std::clamp(std::ceil(len - kOneTapFootprint + 1.0), 1.0, double(kMaxCompositorTaps)));
    };
    return {taps(inv.m[0], inv.m[3]), taps(inv.m[1], inv.m[4])};
}

LayerCounters& LayerCounters::operator+=(const LayerCounters& o) {
    samples += o.samples;
    covered += o.covered;
    taps += o.taps;
    texels_read += o.texels_read;
    depth_reads += o.depth_reads;
    footprint_texels = std::max(footprint_texels, o.footprint_texels);
    return *this;
}

glm::vec4 sample_bilinear(const LayerImage& l, double x, double y) {
    std::uint64_t reads = 0;
    return sample_bilinear(l, x, y, reads);
}

glm::vec4 sample_bilinear(const LayerImage& l, double x, double y, std::uint64_t& reads) {
    const double u = x - 0.5, v = y - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    // Far outside: transparent, and no int overflow from a huge coordinate.
    if (!(fu > -2.0 && fv > -2.0 && fu < l.width + 1.0 && fv < l.height + 1.0))
        return glm::vec4(0.0f);
    const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
    const float a = static_cast<float>(u - fu), b = static_cast<float>(v - fv);
    // On a texel centre (a layer in place, or moved by whole pixels) the weights are 1 and 0:
    // the texel itself, the same value the general formula gives, without three more reads.
    if (a == 0.0f && b == 0.0f) return texel(l, x0, y0, reads);
    if (x0 >= 0 && y0 >= 0 && x0 + 1 < l.width && y0 + 1 < l.height) {
        reads += 4;
        const std::uint8_t* p = l.rgba + (static_cast<std::size_t>(y0) * l.width + x0) * 4;
        const std::uint8_t* q = p + static_cast<std::size_t>(l.width) * 4;
        const auto at = [](const std::uint8_t* t) {
            return glm::vec4(t[0], t[1], t[2], t[3]) * (1.0f / 255.0f);
        };
        const glm::vec4 top = (1.0f - a) * at(p) + a * at(p + 4);
        const glm::vec4 bottom = (1.0f - a) * at(q) + a * at(q + 4);
        return (1.0f - b) * top + b * bottom;
    }
    const glm::vec4 top = (1.0f - a) * texel(l, x0, y0, reads) + a * texel(l, x0 + 1, y0, reads);
    const glm::vec4 bottom =
        (1.0f - a) * texel(l, x0, y0 + 1, reads) + a * texel(l, x0 + 1, y0 + 1, reads);
    return (1.0f - b) * top + b * bottom;
}

CompositorCounters composite_layers(std::span<const LayerImage> layers, const glm::vec3& background,
                                    int width, int height, int chunk, std::uint8_t* out) {
    std::vector<PreparedLayer> prepared(layers.size());
    tbb::parallel_for(std::size_t{0}, layers.size(), [&](std::size_t i) {
        PreparedLayer& p = prepared[i];
        p.image = &layers[i];
        p.inv = inverse(layers[i].warp);
        p.taps = footprint_taps(p.inv);
        mark_occupied(p);
    });
    const int cx = (width + chunk - 1) / chunk, cy = (height + chunk - 1) / chunk;
    tbb::combinable<CompositorCounters> counters(
        [&] { return CompositorCounters{.layers = std::vector<LayerCounters>(layers.size())}; });
    tbb::parallel_for(0, cx * cy, [&](int c) {
        CompositorCounters& k = counters.local();
        const int x0 = (c % cx) * chunk, y0 = (c / cx) * chunk;
        const int x1 = std::min(width, x0 + chunk), y1 = std::min(height, y0 + chunk);
        std::vector<char> active(prepared.size());
        for (std::size_t i = 0; i < prepared.size(); ++i)
            active[i] = samples_anything(prepared[i], x0, y0, x1, y1);
        // A run of depth layers, sorted per pixel far to near before laying them over.
        std::vector<std::pair<float, glm::vec4>> run;
        run.reserve(prepared.size());
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                glm::vec4 acc(0.0f);
                for (std::size_t i = 0; i < prepared.size();) {
                    const PreparedLayer& p = prepared[i];
                    if (!p.image->by_depth) {
                        if (active[i]) {
                            const glm::vec4 v =
                                filtered(*p.image, p.inv, p.taps, x, y, k.layers[i].texels_read);
                            acc = over(v, acc);
                            count_sample(k.layers[i], p, v);
                        }
                        ++i;
                        continue;
                    }
                    run.clear();
                    for (; i < prepared.size() && prepared[i].image->by_depth; ++i) {
                        const PreparedLayer& q = prepared[i];
                        if (!active[i]) continue;
                        LayerCounters& lk = k.layers[i];
                        const glm::dvec2 centre = apply(q.inv, x + 0.5, y + 0.5);
                        const float depth = depth_at(*q.image, centre.x, centre.y, lk.depth_reads);
                        const glm::vec4 v = filtered(*q.image, q.inv, q.taps, x, y, lk.texels_read);
                        run.emplace_back(depth, v);
                        count_sample(lk, q, v);
                        ++k.depth_lookups;
                        // Far first; equal depths keep their priority order (insertion: stable).
                        for (std::size_t j = run.size() - 1;
                             j > 0 && run[j - 1].first < run[j].first; --j)
                            std::swap(run[j - 1], run[j]);
                    }
                    for (const auto& entry : run) acc = over(entry.second, acc);
                }
                const glm::vec4 final = over(acc, glm::vec4(background, 1.0f));
                const std::uint32_t packed = pack_rgba8(final);
                std::uint8_t* o = out + (static_cast<std::size_t>(y) * width + x) * 4;
                for (int b = 0; b < 4; ++b) o[b] = static_cast<std::uint8_t>(packed >> (8 * b));
                ++k.pixels;
            }
    });
    CompositorCounters total;
    total.layers.resize(layers.size());
    for (std::size_t i = 0; i < layers.size(); ++i) {
        total.layers[i].footprint_texels = footprint_texels(prepared[i].inv, chunk);
        total.texels_scanned += static_cast<std::uint64_t>(layers[i].width) * layers[i].height;
    }
    counters.combine_each([&](const CompositorCounters& k) {
        total.pixels += k.pixels;
        total.depth_lookups += k.depth_lookups;
        for (std::size_t i = 0; i < layers.size(); ++i) total.layers[i] += k.layers[i];
    });
    for (const LayerCounters& l : total.layers) {
        total.taps += l.taps;
        total.samples += l.samples;
        total.covered += l.covered;
        total.texels_read += l.texels_read;
        total.depth_reads += l.depth_reads;
    }
    return total;
}

}  // namespace tessera
