// Clipping of line segments: parametric (Liang and Barsky's form of section 3.5's plane tests).
#include "geometry/line_clip.h"

#include <algorithm>

#include "geometry/clip.h"
#include "geometry/trivial_reject.h"

namespace tessera {

namespace {

// Bits 0-5 of an outcode are the view volume's planes; both ends outside one of them: not seen.
constexpr std::uint8_t kVolume = 0x3f;

std::uint8_t clip_bits(const ClipPlanes& planes) {
    return planes.mode == ClipMode::Scissor ? std::uint8_t(kFront | kGuard) : kVolume;
}

}  // namespace

void mark_line_vertices(std::span<const Line> lines, std::span<const std::uint8_t> codes,
                        std::span<std::uint8_t> used) {
    for (const Line& l : lines)
        if ((codes[l.v[0]] & codes[l.v[1]] & kVolume) == 0) used[l.v[0]] = used[l.v[1]] = 1;
}

LineClipCounters clip_lines(std::span<const Line> lines, std::span<const std::uint8_t> codes,
                            std::span<const glm::vec3> world, const ClipPlanes& planes,
                            FrameVector<glm::vec4>& clip, FrameVector<std::uint8_t>& used,
                            FrameVector<VertexAttributes>& attributes,
                            FrameVector<IndexLine>& out) {
    out.clear();
    LineClipCounters counters;
    const std::uint8_t bits = clip_bits(planes);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const Line& l = lines[i];
        const std::uint8_t c0 = codes[l.v[0]], c1 = codes[l.v[1]];
        const auto source = static_cast<std::uint32_t>(i);
        if ((c0 & c1 & kVolume) != 0) {
            ++counters.rejected;
            continue;
        }
        if (((c0 | c1) & bits) == 0) {
            out.push_back({{l.v[0], l.v[1]}, source});
            continue;
        }
        ++counters.clipped;
        // The part of p0 + t (p1 - p0), t in [t0, t1], inside every plane the ends cross.
        const glm::dvec4 p0{glm::dvec3(world[l.v[0]]), 1.0};
        const glm::dvec4 p1{glm::dvec3(world[l.v[1]]), 1.0};
        double t0 = 0.0, t1 = 1.0;
        const std::uint8_t active = (c0 | c1) & planes.mask;
        bool visible = true;
        for (int plane = 0; plane < 6 && visible; ++plane) {
            if (!(active & (1u << plane))) continue;
            const double d0 = glm::dot(planes.plane[plane], p0);
            const double d1 = glm::dot(planes.plane[plane], p1);
            if (d0 < 0.0 && d1 < 0.0) {
                visible = false;
            } else if (d0 < 0.0) {
                t0 = std::max(t0, d0 / (d0 - d1));
            } else if (d1 < 0.0) {
                t1 = std::min(t1, d0 / (d0 - d1));
            }
            if (t0 > t1) visible = false;
        }
        if (!visible) {
            ++counters.rejected;
            continue;
        }
        std::uint32_t ends[2] = {l.v[0], l.v[1]};
        const double ts[2] = {t0, t1};
        for (int k = 0; k < 2; ++k) {
            if (ts[k] == static_cast<double>(k)) continue;  // this end is kept
            const glm::dvec4 p = p0 + ts[k] * (p1 - p0);
            ends[k] = static_cast<std::uint32_t>(clip.size());
            clip.push_back(glm::vec4(planes.to_clip * p));
            attributes.push_back(
                interpolate(attributes[l.v[0]], attributes[l.v[1]], static_cast<float>(ts[k])));
            used.push_back(1);
        }
        out.push_back({{ends[0], ends[1]}, source});
    }
    return counters;
}

}  // namespace tessera
