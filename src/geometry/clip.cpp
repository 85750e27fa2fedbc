// Homogeneous Sutherland-Hodgman clipping (sections 1.10.1 and 3.5.2).
#include "geometry/clip.h"

#include <algorithm>
#include <utility>

#include "geometry/trivial_reject.h"

namespace tessera {

ClipPlanes clip_planes(ClipMode mode, int width, int height, const glm::mat4& to_clip) {
    ClipPlanes planes;
    planes.mode = mode;
    planes.mask = std::uint8_t(0x3f);
    planes.xy_extent = 1.0f;
    if (mode == ClipMode::Scissor) {
        // Scissor: keep every screen coordinate inside +-kGuardBand pixels. A point at x_ndc = e
        // maps to (1 + e) W / 2 pixels, so e = 2 G / max(W, H) - 1 keeps both axes inside.
        planes.xy_extent = 2.0f * kGuardBand / static_cast<float>(std::max(width, height)) - 1.0f;
        planes.mask = std::uint8_t(kLeft | kRight | kBottom | kTop | kFront);
    }
    const double e = planes.xy_extent;
    // The planes in clip space, as the distance functions below write them, in bit order.
    const glm::dvec4 in_clip[6] = {{1, 0, 0, e},  {-1, 0, 0, e}, {0, 1, 0, e},
                                   {0, -1, 0, e}, {0, 0, 1, 1},  {0, 0, -1, 0}};
    planes.to_clip = glm::dmat4(to_clip);
    // A plane P (P . c >= 0 inside) in clip coordinates c = M x is the plane P M in x's space.
    for (int k = 0; k < 6; ++k) planes.plane[k] = in_clip[k] * planes.to_clip;
    return planes;
}

float plane_distance(const glm::vec4& p, int plane, float e) {
    switch (plane) {
        case 0: return p.x + e * p.w;  // left
        case 1: return e * p.w - p.x;  // right
        case 2: return p.y + e * p.w;  // bottom
        case 3: return e * p.w - p.y;  // top
        case 4: return p.z + p.w;      // back
        default: return -p.z;          // front
    }
}

namespace {

// A polygon corner during clipping: its position in the planes' space, homogeneous, in double.
struct Corner {
    glm::dvec4 x;
    VertexAttributes attr;
    std::uint32_t source;
};

// Where the line through p and q meets the plane P: (P . q) p - (P . p) q, written as
// sum_k P_k (q_k p_i - p_k q_i). Each bracket is a 2x2 determinant of the two points'
// coordinates: for a triangle's own corners (floats, w = 1) its products are exact in double and
// it is rounded once, so the line is exact to 2^-53 of each bracket however far the corners lie,
// where a + t (b - a) loses |a| 2^-24 to cancellation. Swapping p and q negates every term
// exactly, so the two triangles sharing an edge get the very same point.
glm::dvec4 meet(const glm::dvec4& P, const glm::dvec4& p, const glm::dvec4& q) {
    glm::dvec4 r(0.0);
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            if (k != i) r[i] += P[k] * (q[k] * p[i] - p[k] * q[i]);
    return r;
}

// The new corner where edge (in, out) leaves the plane: its position by meet(), scaled to w = 1
// (so that later planes see moderate numbers), its attributes interpolated from the inside corner
// by the fraction of the way the plane lies along the edge.
Corner intersect(const glm::dvec4& P, const Corner& in, double d_in, const Corner& out,
                 double d_out) {
    glm::dvec4 x = meet(P, in.x, out.x);
    x /= x.w;
    return {x, interpolate(in.attr, out.attr, static_cast<float>(d_in / (d_in - d_out))),
            kNewVertex};
}

}  // namespace

void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                   const std::uint32_t idx[3], std::uint8_t crossing, const ClipPlanes& planes,
                   ClippedPolygon& out) {
    Corner buf[2][kMaxClippedVertices];
    Corner* src = buf[0];
    Corner* dst = buf[1];
    int count = 3;
    const ClipVertex* corners[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i)
        src[i] = {glm::dvec4(corners[i]->position), corners[i]->attr, idx[i]};

    const std::uint8_t active = crossing & planes.mask;
    for (int plane = 0; plane < 6 && count >= 3; ++plane) {
        if (!(active & (1u << plane))) continue;
        const glm::dvec4& P = planes.plane[plane];
        int n = 0;
        for (int i = 0; i < count; ++i) {
            const Corner& p = src[i];
            const Corner& q = src[(i + 1) % count];
            const double dp = glm::dot(P, p.x), dq = glm::dot(P, q.x);
            // The four cases of figure 1.6: in-in keeps q, in-out adds the intersection,
            // out-out adds nothing, out-in adds the intersection and q.
            if (dp >= 0.0) {
                if (dq < 0.0) dst[n++] = intersect(P, p, dp, q, dq);
            } else if (dq >= 0.0) {
                dst[n++] = intersect(P, q, dq, p, dp);
            }
            if (dq >= 0.0) dst[n++] = q;
        }
        count = n;
        std::swap(src, dst);
    }
    out.count = count >= 3 ? count : 0;
    for (int i = 0; i < out.count; ++i) {
        out.source[i] = src[i].source;
        out.v[i].attr = src[i].attr;
        out.v[i].position = glm::vec4(planes.to_clip * src[i].x);
    }
}

ClipCounters clip_object(std::span<const Triangle> triangles,
                         std::span<const TriangleClass> classes,
                         std::span<const std::uint8_t> codes, std::span<const glm::vec4> face_lit,
                         std::span<const glm::vec3> world, const ClipPlanes& planes,
                         FrameVector<glm::vec4>& clip, FrameVector<std::uint8_t>& used,
                         GeometryOutput& out) {
    const bool flat = !face_lit.empty();
    ClipCounters counters;
    ClippedPolygon poly;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const TriangleClass cls = classes[i];
        if (cls == TriangleClass::Reject) continue;
        const Triangle& tri = triangles[i];
        if (cls == TriangleClass::Accept) {
            out.triangles.push_back({{tri.v[0], tri.v[1], tri.v[2]}});
            if (flat) out.face_colours.push_back(face_lit[i]);
            if (out.record_sources) out.sources.push_back(static_cast<std::uint32_t>(i));
            continue;
        }
        const std::uint8_t crossing = codes[tri.v[0]] | codes[tri.v[1]] | codes[tri.v[2]];
        ClipVertex cv[3];
        for (int k = 0; k < 3; ++k)
            cv[k] = {glm::vec4(world[tri.v[k]], 1.0f), out.attributes[tri.v[k]]};
        clip_triangle(cv[0], cv[1], cv[2], tri.v, crossing, planes, poly);
        if (poly.count == 0) {
            ++counters.clipped_away;
            continue;
        }
        std::uint32_t index[kMaxClippedVertices];
        for (int k = 0; k < poly.count; ++k) {
            if (poly.source[k] != kNewVertex) {
                index[k] = poly.source[k];
                continue;
            }
            index[k] = static_cast<std::uint32_t>(clip.size());
            clip.push_back(poly.v[k].position);
            out.attributes.push_back(poly.v[k].attr);
            used.push_back(1);
        }
        // The clipped polygon is convex: a fan from its first vertex covers it.
        for (int k = 1; k + 1 < poly.count; ++k) {
            out.triangles.push_back({{index[0], index[k], index[k + 1]}});
            if (flat) out.face_colours.push_back(face_lit[i]);
            if (out.record_sources) out.sources.push_back(static_cast<std::uint32_t>(i));
        }
        counters.from_clipping += static_cast<std::uint64_t>(poly.count - 2);
    }
    return counters;
}

}  // namespace tessera
