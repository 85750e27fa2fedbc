// Texture level determination (section 4.3): texture coordinates and lambda per visible pixel;
// the per-pixel reference, and the dispatch to the vector kernel of texture_level-inl.h.
#include "raster/texture_level.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/texture_level.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/texture_level-inl.h"

#if HWY_ONCE
#include <algorithm>
#include <cmath>

namespace tessera {

HWY_EXPORT(IsotropicRun);
HWY_EXPORT(IsotropicRuns);

namespace {

// The screen-space derivatives of the texture coordinates u = U / Q, v = V / Q (U = u/w,
// V = v/w, Q = 1/w: the plane equations) at a pixel where they are u, v and q:
// d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, exact for the planes (OpenGL's scale factor rho,
// equation 8.7 of the 4.6 spec).
struct UvDerivatives {
    float du_dx, dv_dx, du_dy, dv_dy;  // texture coordinates per pixel
};

inline UvDerivatives uv_derivatives(const Primitive& p, float u, float v, float q) {
    const PlaneEquation &Q = p.inv_w, &U = p.uv_w[0], &V = p.uv_w[1];
    return {(U.a - u * Q.a) / q, (V.a - v * Q.a) / q, (U.b - u * Q.b) / q, (V.b - v * Q.b) / q};
}

// The footprint's lengths along the pixel's x and y, in level-0 texels.
inline void footprint_lengths(const UvDerivatives& d, glm::vec2 size, float& rx, float& ry) {
    const float dxu = d.du_dx * size.x, dxv = d.dv_dx * size.y;
    const float dyu = d.du_dy * size.x, dyv = d.dv_dy * size.y;
    rx = std::sqrt(dxu * dxu + dxv * dxv);
    ry = std::sqrt(dyu * dyu + dyv * dyv);
}

}  // namespace

float isotropic_lambda(float du_dx, float dv_dx, float du_dy, float dv_dy, glm::vec2 size,
                       const Sampler& sampler) {
    float rx, ry;
    footprint_lengths({du_dx, dv_dx, du_dy, dv_dy}, size, rx, ry);
    const float lambda = level_log2(std::max(std::max(rx, ry), 1e-30f));
    return std::clamp(lambda + sampler.lod_bias, sampler.min_lod, sampler.max_lod);
}

TexelFootprint texel_footprint(const Primitive& p, int px, int py, const Sampler& sampler,
                               glm::vec2 size) {
    const float fx = static_cast<float>(px - p.ox), fy = static_cast<float>(py - p.oy);
    const float q = p.inv_w.at(p.inv_w.row(fy), fx);
    const float u = p.uv_w[0].at(p.uv_w[0].row(fy), fx) / q;
    const float v = p.uv_w[1].at(p.uv_w[1].row(fy), fx) / q;
    TexelFootprint f{u, v, 0.0f, 0.0f, 0.0f, 1};
    if (sampler.lod == LodRule::Primitive) {
        // lambda = log2 sqrt(texel area / pixel area).
        f.lambda = 0.5f * level_log2(std::max(p.texel_area_ratio, 1e-30f));
    } else {
        const UvDerivatives d = uv_derivatives(p, u, v, q);
        float rx, ry;
        footprint_lengths(d, size, rx, ry);
        float rho = std::max(rx, ry);
        if (sampler.filter == TextureFilter::Anisotropic && rho > 1.0f) {
            // EXT_texture_filter_anisotropic: N probes along the major axis, each at the level
            // of the footprint's width along it divided by N. Only when minified: a footprint
            // under a texel along both axes is magnified, one bilinear probe (OpenGL's
            // lambda <= 0), as llvmpipe does; spreading probes there would only blur.
            const float minor = std::max(std::min(rx, ry), 1e-30f);
            // A footprint infinite along both axes has no ratio (inf / inf): it counts as the
            // most anisotropic, as does any ratio past the limit.
            const float ratio = std::ceil(rho / minor);
            const float most = static_cast<float>(sampler.max_anisotropy);
            const int taps = static_cast<int>(ratio <= most ? ratio : most);
            f.taps = std::max(1, taps);
            f.axis_u = rx >= ry ? d.du_dx : d.du_dy;
            f.axis_v = rx >= ry ? d.dv_dx : d.dv_dy;
            rho /= static_cast<float>(f.taps);
        }
        f.lambda = level_log2(std::max(rho, 1e-30f));
    }
    f.lambda = std::clamp(f.lambda + sampler.lod_bias, sampler.min_lod, sampler.max_lod);
    return f;
}

namespace {

// Whether the vector kernel finds a sampler's footprints: the per-pixel rule, one probe each.
bool isotropic_per_pixel(const Sampler& sampler) {
    return sampler.lod == LodRule::Pixel && sampler.filter != TextureFilter::Anisotropic;
}

// Runs handed to the vector kernel at a time.
constexpr int kListed = 64;

}  // namespace

void footprint_run(const Primitive& p, int px0, int py, int n, const Sampler& sampler,
                   glm::vec2 size, const Footprints& out) {
    if (isotropic_per_pixel(sampler)) {
        HWY_DYNAMIC_DISPATCH(IsotropicRun)(p, px0, py, n, sampler, size, out);
        return;
    }
    for (int j = 0; j < n; ++j) out.set(j, texel_footprint(p, px0 + j, py, sampler, size));
}

std::uint64_t texture_level(const DepthChunk& dc, std::span<const Primitive> primitives,
                            std::span<const RasterMaterial> materials, FootprintChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t done = 0;
    LevelRun runs[kListed];
    int listed = 0;
    for (int y = 0; y < r.h; ++y) {
        for (int x = 0; x < r.w;) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive || !primitives[id].textured) {
                ++x;
                continue;
            }
            const Primitive& p = primitives[id];
            const RasterMaterial& m = materials[p.material];
            // The run of this primitive along the row (neighbours mostly show the same one).
            int end = x + 1;
            while (end < r.w && end - x < 64 && dc.id[y * r.w + end] == id) ++end;
            const Footprints at = out.footprint.from(static_cast<std::size_t>(i));
            if (isotropic_per_pixel(m.sampler)) {
                runs[listed++] = {&p, &m.sampler, m.texture_size, r.x0 + x, r.y0 + y, end - x, at};
                if (listed == kListed) {
                    HWY_DYNAMIC_DISPATCH(IsotropicRuns)(runs, listed);
                    listed = 0;
                }
            } else {
                footprint_run(p, r.x0 + x, r.y0 + y, end - x, m.sampler, m.texture_size, at);
            }
            done += static_cast<std::uint64_t>(end - x);
            x = end;
        }
    }
    if (listed > 0) HWY_DYNAMIC_DISPATCH(IsotropicRuns)(runs, listed);
    return done;
}

}  // namespace tessera
#endif  // HWY_ONCE
