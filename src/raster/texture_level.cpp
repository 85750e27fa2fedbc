// Texture level determination (section 4.3): texture coordinates and lambda per visible pixel.
#include "raster/texture_level.h"

#include <algorithm>
#include <cmath>

namespace tessera {

TexelFootprint texel_footprint(const Primitive& p, int px, int py, const Sampler& sampler,
                               glm::vec2 size) {
    const float fx = static_cast<float>(px - p.ox), fy = static_cast<float>(py - p.oy);
    const float q = p.inv_w.at(p.inv_w.row(fy), fx);
    const float u = p.uv_w[0].at(p.uv_w[0].row(fy), fx) / q;
    const float v = p.uv_w[1].at(p.uv_w[1].row(fy), fx) / q;
    TexelFootprint f{u, v, 0.0f, 0.0f, 0.0f, 1};
    if (sampler.lod == LodRule::Primitive) {
        // lambda = log2 sqrt(texel area / pixel area).
        f.lambda = 0.5f * std::log2(std::max(p.texel_area_ratio, 1e-30f));
    } else {
        // The derivatives of u = (u/w) / (1/w): d/dx (U / Q) = (dU/dx - u dQ/dx) / Q, exact for
        // the plane equations (OpenGL's scale factor rho, equation 8.7 of the 4.6 spec).
        const glm::vec2 dx((p.uv_w[0].a - u * p.inv_w.a) / q, (p.uv_w[1].a - v * p.inv_w.a) / q);
        const glm::vec2 dy((p.uv_w[0].b - u * p.inv_w.b) / q, (p.uv_w[1].b - v * p.inv_w.b) / q);
        const float rx = glm::length(dx * size), ry = glm::length(dy * size);
        float rho = std::max(rx, ry);
        if (sampler.filter == TextureFilter::Anisotropic && rho > 1.0f) {
            // EXT_texture_filter_anisotropic: N probes along the major axis, each at the level
            // of the footprint's width along it divided by N. Only when minified: a footprint
            // under a texel along both axes is magnified, one bilinear probe (OpenGL's
            // lambda <= 0), as llvmpipe does; spreading probes there would only blur.
            const float minor = std::max(std::min(rx, ry), 1e-30f);
            const int taps = static_cast<int>(std::min<float>(std::ceil(rho / minor),
                                                              static_cast<float>(sampler.max_anisotropy)));
            f.taps = std::max(1, taps);
            const glm::vec2 axis = rx >= ry ? dx : dy;
            f.axis_u = axis.x;
            f.axis_v = axis.y;
            rho /= static_cast<float>(f.taps);
        }
        f.lambda = std::log2(std::max(rho, 1e-30f));
    }
    f.lambda = std::clamp(f.lambda + sampler.lod_bias, sampler.min_lod, sampler.max_lod);
    return f;
}

std::uint64_t texture_level(const DepthChunk& dc, std::span<const Primitive> primitives,
                            std::span<const Material> materials, FootprintChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t done = 0;
    for (int y = 0; y < r.h; ++y) {
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive) continue;
            const Primitive& p = primitives[id];
            if (!p.textured) continue;
            const Material& m = materials[p.material];
            const glm::vec2 size(static_cast<float>(m.texture->width()),
                                 static_cast<float>(m.texture->height()));
            out.footprint[i] = texel_footprint(p, r.x0 + x, r.y0 + y, m.sampler, size);
            ++done;
        }
    }
    return done;
}

}  // namespace tessera
