// Layer reuse (section 1.2.1): bounding points, the affine fit and its error.
#include "compositor/layer_reuse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/viewing.h"

namespace tessera {

bool layer_bounding_points(const Scene& scene, std::uint32_t layer,
                           std::vector<glm::dvec2>& points) {
    points.clear();
    const glm::dmat4 world_to_clip(view_transform(scene.camera).world_to_clip);
    for (const Object& o : scene.objects) {
        if (o.layer != layer || o.mesh->positions.empty()) continue;
        glm::vec3 lo = o.mesh->positions[0], hi = lo;
        for (const glm::vec3& p : o.mesh->positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const glm::dmat4 m = world_to_clip * glm::dmat4(o.transform);
        for (int k = 0; k < 8; ++k) {
            const glm::dvec4 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z,
                                    1.0);
            const glm::dvec4 c = m * corner;
            // In the canonical volume w is the distance in front of the eye (perspective) or 1.
            if (!(c.w > 1e-9)) return false;
            points.emplace_back((c.x / c.w + 1.0) * 0.5 * scene.width,
                                (1.0 - c.y / c.w) * 0.5 * scene.height);
        }
    }
    return true;
}

std::vector<bool> plan_updates(std::span<const LayerCheck> layers, int budget) {
    std::vector<bool> render(layers.size(), false);
    std::vector<std::size_t> wanting;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        if (layers[i].unrendered)
            render[i] = true;
        else if (layers[i].wants)
            wanting.push_back(i);
    }
    std::stable_sort(wanting.begin(), wanting.end(), [&](std::size_t a, std::size_t b) {
        if (layers[a].priority != layers[b].priority)
            return layers[a].priority > layers[b].priority;
        return layers[a].error > layers[b].error;
    });
    const std::size_t n =
        budget > 0 ? std::min<std::size_t>(budget, wanting.size()) : wanting.size();
    for (std::size_t k = 0; k < n; ++k) render[wanting[k]] = true;
    return render;
}

Affine2 compose(const Affine2& a, const Affine2& b) {
    Affine2 r;
    r.m[0] = a.m[0] * b.m[0] + a.m[1] * b.m[3];
    r.m[1] = a.m[0] * b.m[1] + a.m[1] * b.m[4];
    r.m[2] = a.m[0] * b.m[2] + a.m[1] * b.m[5] + a.m[2];
    r.m[3] = a.m[3] * b.m[0] + a.m[4] * b.m[3];
    r.m[4] = a.m[3] * b.m[1] + a.m[4] * b.m[4];
    r.m[5] = a.m[3] * b.m[2] + a.m[4] * b.m[5] + a.m[5];
    return r;
}

WarpFit fit_affine(std::span<const glm::dvec2> from, std::span<const glm::dvec2> to) {
    WarpFit fit;
    if (std::equal(from.begin(), from.end(), to.begin(), to.end())) return fit;
    fit.error = std::numeric_limits<double>::infinity();
    if (from.size() != to.size() || from.size() < 3) return fit;
    // Normal equations of the least-squares fit, about the centroid of `from` so that they stay
    // well conditioned at pixel coordinates in the thousands: [dx dy] M = to - t.
    glm::dvec2 c(0.0), d(0.0);
    for (std::size_t i = 0; i < from.size(); ++i) c += from[i], d += to[i];
    c /= double(from.size());
    d /= double(from.size());
    double sxx = 0, sxy = 0, syy = 0;
    glm::dvec2 sx(0.0), sy(0.0);  // sum of dx * (to - d), dy * (to - d)
    for (std::size_t i = 0; i < from.size(); ++i) {
        const glm::dvec2 p = from[i] - c, q = to[i] - d;
        sxx += p.x * p.x, sxy += p.x * p.y, syy += p.y * p.y;
        sx += p.x * q, sy += p.y * q;
    }
    const double det = sxx * syy - sxy * sxy;
    const double scale = sxx + syy;
    if (!(det > 1e-12 * scale * scale)) return fit;  // the points lie on a line
    // Row k of the linear part: (a, b) with a sxx + b sxy = sx_k, a sxy + b syy = sy_k.
    for (int k = 0; k < 2; ++k) {
        const double a = (sx[k] * syy - sy[k] * sxy) / det;
        const double b = (sy[k] * sxx - sx[k] * sxy) / det;
        fit.warp.m[3 * k] = a;
        fit.warp.m[3 * k + 1] = b;
        fit.warp.m[3 * k + 2] = d[k] - a * c.x - b * c.y;
    }
    fit.error = 0.0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        const Affine2& w = fit.warp;
        const glm::dvec2 p(w.m[0] * from[i].x + w.m[1] * from[i].y + w.m[2],
                           w.m[3] * from[i].x + w.m[4] * from[i].y + w.m[5]);
        fit.error = std::max(fit.error, glm::length(p - to[i]));
    }
    return fit;
}

}  // namespace tessera
