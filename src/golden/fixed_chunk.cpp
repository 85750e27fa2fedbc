// The golden model's chunk: the fixed-point stages in the thesis's order. Scalar and plain:
// clarity over speed, the float pipeline's lazy and vector paths left out.
#include "golden/fixed_chunk.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "golden/fixed_stages.h"
#include "golden/vectors.h"

namespace tessera::golden {
namespace {

constexpr std::uint32_t kNone = kNoPrimitive;

// A transparent primitive's share of a pixel: the samples it covers in front of the opaque
// surface, and its depth at each.
struct Fragment {
    std::uint32_t k;  // index among the chunk's primitives
    CoverageMask mask;
    std::int64_t z[16];
};

FixedColour to_fixed(const glm::vec4& c) {
    FixedColour f;
    for (int k = 0; k < 4; ++k)
        f.c[k] = std::llrint(std::ldexp(std::clamp(c[k], 0.0f, 1.0f), kColourBits));
    return f;
}

class Chunk {
  public:
    Chunk(const BinnedFrame& frame, const RasterParams& params, int chunk)
        : frame_(frame),
          params_(params),
          pattern_(*params.pattern),
          rect_(params.grid.rect(chunk)),
          n_(pattern_.count),
          rec_(params.vectors && params.vectors->chunks[chunk].wanted
                   ? &params.vectors->chunks[chunk]
                   : nullptr) {
        for (const SliceBins& slice : frame.slices)
            for (std::uint32_t id : slice.chunk(chunk)) ids_.push_back(id);
    }

    void run(const FrameTarget& fb) {
        setup();
        depth_opaque();
        depth_transparent();
        resolve(fb);
    }

  private:
    void setup() {
        for (std::uint32_t id : ids_) {
            const SetupInput in = setup_input(frame_.primitives[id], id, params_.shading);
            prims_.push_back(fixed_setup(in));
            if (rec_) rec_->setup(id, in, prims_.back());
        }
    }

    // Calls fn(pixel index, px, py, mask) for the pixels of primitive k with a covered sample.
    template <typename Fn>
    void covered(std::uint32_t k, Fn&& fn) {
        const FixedPrimitive& p = prims_[k];
        const int x0 = std::max(rect_.x0, p.xmin), x1 = std::min(rect_.x0 + rect_.w - 1, p.xmax);
        const int y0 = std::max(rect_.y0, p.ymin), y1 = std::min(rect_.y0 + rect_.h - 1, p.ymax);
        for (int py = y0; py <= y1; ++py) {
            for (int px = x0; px <= x1; ++px) {
                const CoverageMask m = fixed_coverage(p, pattern_, px, py);
                if (rec_) rec_->coverage(ids_[k], px, py, m);
                if (m) fn((py - rect_.y0) * rect_.w + (px - rect_.x0), px, py, m);
            }
        }
    }

    DepthResult depth(std::uint32_t k, int px, int py, int s, std::int64_t stored) {
        const DepthResult r = fixed_depth_check(prims_[k], pattern_, params_.depth_func,
                                                params_.depth_clip, px, py, s, stored);
        if (rec_) rec_->depth(ids_[k], px, py, s, stored, r);
        return r;
    }

    // Section 4.2's depth chunk, per sample: the nearest opaque primitive.
    void depth_opaque() {
        const std::size_t samples = static_cast<std::size_t>(rect_.w * rect_.h * n_);
        z_.assign(samples, kDepthOne);
        id_.assign(samples, kNone);
        for (std::uint32_t k = 0; k < prims_.size(); ++k) {
            if (prims_[k].transparent) continue;
            covered(k, [&](int pixel, int px, int py, CoverageMask m) {
                for (int s = 0; s < n_; ++s) {
                    if (!(m & (1u << s))) continue;
                    const std::size_t i = static_cast<std::size_t>(pixel * n_ + s);
                    const DepthResult r = depth(k, px, py, s, z_[i]);
                    if (r.pass) z_[i] = r.z, id_[i] = k;
                }
            });
        }
    }

    // Section 4.2's transparent chunk: fragments of the samples in front of the opaque surface.
    void depth_transparent() {
        fragments_.assign(static_cast<std::size_t>(rect_.w * rect_.h), {});
        for (std::uint32_t k = 0; k < prims_.size(); ++k) {
            if (!prims_[k].transparent) continue;
            covered(k, [&](int pixel, int px, int py, CoverageMask m) {
                Fragment f{k, 0, {}};
                for (int s = 0; s < n_; ++s) {
                    if (!(m & (1u << s))) continue;
                    const DepthResult r = depth(k, px, py, s, z_[pixel * n_ + s]);
                    if (r.pass) f.mask = static_cast<CoverageMask>(f.mask | (1u << s));
                    f.z[s] = r.z;
                }
                if (f.mask) fragments_[pixel].push_back(f);
            });
        }
    }

    // Shading, texture level determination and texture mapping of primitive k at a pixel centre.
    FixedColour surface(std::uint32_t k, int px, int py) {
        const FixedPrimitive& p = prims_[k];
        const std::uint32_t id = ids_[k];
        const FixedColour shaded = fixed_shade(p, px, py);
        if (rec_) rec_->shade(id, px, py, shaded);
        if (!p.textured) return shaded;
        const FixedFootprint f = fixed_texture_level(p, px, py);
        if (rec_) rec_->texture_level(id, px, py, f);
        const Texture& t = *params_.shading.materials[frame_.primitives[id].material].texture;
        TexelProbe probes[kMaxProbes];
        for (int j = 0; j < f.taps; ++j) {
            const TexelAddress& a = probes[j].address = fixed_texel_address(p.texture, f, j);
            if (rec_) rec_->texel_address(id, f, j, a);
            for (int l = 0; l < a.count; ++l) {
                probes[j].texels[l][0] = t.texel(a.level[l], a.x0[l], a.y0[l]);
                probes[j].texels[l][1] = t.texel(a.level[l], a.x1[l], a.y0[l]);
                probes[j].texels[l][2] = t.texel(a.level[l], a.x0[l], a.y1[l]);
                probes[j].texels[l][3] = t.texel(a.level[l], a.x1[l], a.y1[l]);
            }
        }
        const std::span<const TexelProbe> used(probes, static_cast<std::size_t>(f.taps));
        const FixedColour out = fixed_texture_filter(p.texture, used, shaded);
        if (rec_) rec_->texture_filter(id, used, shaded, out);
        return out;
    }

    // Blending per sample, the resolve per pixel, the frame buffer write.
    void resolve(const FrameTarget& fb) {
        const FixedColour background = to_fixed(params_.background);
        std::vector<std::pair<std::uint32_t, FixedColour>> shaded;  // this pixel's surfaces
        std::vector<FixedColour> samples(static_cast<std::size_t>(n_));
        std::vector<BlendFragment> at_sample;
        for (int y = 0; y < rect_.h; ++y) {
            for (int x = 0; x < rect_.w; ++x) {
                const int pixel = y * rect_.w + x, px = rect_.x0 + x, py = rect_.y0 + y;
                shaded.clear();
                const auto colour = [&](std::uint32_t k) {
                    for (const auto& [kk, c] : shaded)
                        if (kk == k) return c;
                    shaded.emplace_back(k, surface(k, px, py));
                    return shaded.back().second;
                };
                std::int64_t nearest = kDepthOne;
                for (int s = 0; s < n_; ++s) {
                    const std::size_t i = static_cast<std::size_t>(pixel * n_ + s);
                    nearest = std::min(nearest, z_[i]);
                    const FixedColour opaque = id_[i] == kNone ? background : colour(id_[i]);
                    at_sample.clear();
                    for (const Fragment& f : fragments_[pixel])
                        if (f.mask & (1u << s)) at_sample.push_back({f.z[s], colour(f.k)});
                    samples[s] = fixed_blend(opaque, at_sample);
                    if (rec_) rec_->blend(opaque, at_sample, samples[s]);
                }
                const Rgb8 c = fixed_resolve(samples);
                if (rec_) rec_->resolve(samples, c);
                const std::size_t o = static_cast<std::size_t>(py) * fb.width + px;
                fb.rgba[o * 4 + 0] = static_cast<std::uint8_t>(c.r);
                fb.rgba[o * 4 + 1] = static_cast<std::uint8_t>(c.g);
                fb.rgba[o * 4 + 2] = static_cast<std::uint8_t>(c.b);
                fb.rgba[o * 4 + 3] = 255;
                // Exact: at most 2^24, within a float's significand.
                fb.depth[o] = static_cast<float>(nearest) / static_cast<float>(kDepthOne);
            }
        }
    }

    const BinnedFrame& frame_;
    const RasterParams& params_;
    const SamplePattern& pattern_;
    const ChunkRect rect_;
    const int n_;
    ChunkVectors* rec_;
    std::vector<std::uint32_t> ids_;  // the chunk's primitives in submission order
    std::vector<FixedPrimitive> prims_;
    std::vector<std::int64_t> z_;                   // per sample, 1.0 = 2^24
    std::vector<std::uint32_t> id_;                 // per sample, index into prims_
    std::vector<std::vector<Fragment>> fragments_;  // per pixel, in submission order
};

}  // namespace

void raster_chunk_fixed(const BinnedFrame& frame, const RasterParams& params, int chunk,
                        const FrameTarget& fb) {
    Chunk(frame, params, chunk).run(fb);
}

}  // namespace tessera::golden
