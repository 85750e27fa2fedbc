// Homogeneous Sutherland-Hodgman clipping (sections 1.10.1 and 3.5.2).
#include "geometry/clip.h"

#include <algorithm>
#include <utility>

#include "geometry/trivial_reject.h"

namespace tessera {

ClipPlanes clip_planes(ClipMode mode, int width, int height) {
    if (mode == ClipMode::Clip) return {mode, std::uint8_t(0x3f), 1.0f};
    // Scissor: keep every screen coordinate inside +-kGuardBand pixels. A point at x_ndc = e maps
    // to (1 + e) W / 2 pixels, so e = 2 G / max(W, H) - 1 keeps both axes inside.
    const float e = 2.0f * kGuardBand / static_cast<float>(std::max(width, height)) - 1.0f;
    return {mode, std::uint8_t(kLeft | kRight | kBottom | kTop | kFront), e};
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

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
    ClipVertex r;
    r.position = a.position + t * (b.position - a.position);
    r.attr.colour = a.attr.colour + t * (b.attr.colour - a.attr.colour);
    r.attr.uv = a.attr.uv + t * (b.attr.uv - a.attr.uv);
    r.attr.normal = a.attr.normal + t * (b.attr.normal - a.attr.normal);
    r.attr.position = a.attr.position + t * (b.attr.position - a.attr.position);
    return r;
}

// The point where edge (a, b) crosses the plane. Computed always from the inside vertex towards
// the outside one, so the two triangles that share an edge get the very same point and clipping
// opens no crack between them.
ClipVertex intersect(const ClipVertex& in, float d_in, const ClipVertex& out, float d_out) {
    return lerp(in, out, d_in / (d_in - d_out));
}

}  // namespace

void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                   const std::uint32_t idx[3], std::uint8_t crossing, const ClipPlanes& planes,
                   ClippedPolygon& out) {
    ClippedPolygon tmp;
    ClippedPolygon* src = &out;
    ClippedPolygon* dst = &tmp;
    src->v[0] = a;
    src->v[1] = b;
    src->v[2] = c;
    for (int i = 0; i < 3; ++i) src->source[i] = idx[i];
    src->count = 3;

    const std::uint8_t active = crossing & planes.mask;
    for (int plane = 0; plane < 6 && src->count >= 3; ++plane) {
        if (!(active & (1u << plane))) continue;
        dst->count = 0;
        for (int i = 0; i < src->count; ++i) {
            const int j = (i + 1) % src->count;
            const ClipVertex& p = src->v[i];
            const ClipVertex& q = src->v[j];
            const float dp = plane_distance(p.position, plane, planes.xy_extent);
            const float dq = plane_distance(q.position, plane, planes.xy_extent);
            // The four cases of figure 1.6: in-in keeps q, in-out adds the intersection,
            // out-out adds nothing, out-in adds the intersection and q.
            if (dp >= 0.0f) {
                if (dq < 0.0f) {
                    dst->v[dst->count] = intersect(p, dp, q, dq);
                    dst->source[dst->count++] = kNewVertex;
                }
            } else if (dq >= 0.0f) {
                dst->v[dst->count] = intersect(q, dq, p, dp);
                dst->source[dst->count++] = kNewVertex;
            }
            if (dq >= 0.0f) {
                dst->v[dst->count] = q;
                dst->source[dst->count++] = src->source[j];
            }
        }
        std::swap(src, dst);
    }
    if (src != &out) out = *src;
    if (out.count < 3) out.count = 0;
}

ClipCounters clip_object(std::span<const Triangle> triangles,
                         std::span<const TriangleClass> classes,
                         std::span<const std::uint8_t> codes, std::span<const glm::vec4> face_lit,
                         const ClipPlanes& planes, FrameVector<glm::vec4>& clip,
                         FrameVector<std::uint8_t>& used, GeometryOutput& out) {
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
            continue;
        }
        const std::uint8_t crossing = codes[tri.v[0]] | codes[tri.v[1]] | codes[tri.v[2]];
        ClipVertex cv[3];
        for (int k = 0; k < 3; ++k) cv[k] = {clip[tri.v[k]], out.attributes[tri.v[k]]};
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
        }
        counters.from_clipping += static_cast<std::uint64_t>(poly.count - 2);
    }
    return counters;
}

}  // namespace tessera
