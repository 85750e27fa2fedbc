// Fog (OpenGL 1.x section 3.10): the fog coordinate from the window back in eye coordinates, the
// three fog equations, ground fog's optical depth along the eye ray, and the blend towards the
// fog colour.
#include "raster/fog.h"

#include <algorithm>
#include <cmath>

#include "core/enum_names.h"
#include "core/limits.h"

namespace tessera {
namespace {

constexpr NameTable<FogMode, 5> kModeNames{{{FogMode::Linear, "linear"},
                                            {FogMode::Exp, "exp"},
                                            {FogMode::Exp2, "exp2"},
                                            {FogMode::Height, "height"},
                                            {FogMode::Layer, "layer"}}};

constexpr NameTable<FogCoordinate, 2> kCoordinateNames{
    {{FogCoordinate::Depth, "depth"}, {FogCoordinate::Distance, "distance"}}};

// Below this x = (rise of the segment) / scale_height, (1 - e^-x) / x is 1 - x/2 to within
// x^2/6 < 2e-17, under double's rounding; above it expm1 keeps the quotient to a few ulps, where
// 1 - exp(-x) would err by up to 2^-53 / x relatively (docs/fog.md, the error model).
constexpr double kLevelRise = 1e-8;

float ground_fog_coordinate(const FogParams& fp, const glm::dvec4& q) {
    const glm::dvec4 w = fp.window_to_world * q;
    const glm::dvec3 p = glm::dvec3(w) / w.w;
    const glm::dvec3 eye =
        fp.parallel ? p + fp.back * glm::dot(fp.vpn, fp.prp_world - p) : fp.prp_world;
    return static_cast<float>(ground_fog_depth(fp.fog, fp.up, eye, p));
}

}  // namespace

std::string_view to_string(FogMode m) { return name_of(kModeNames, m); }
std::string_view to_string(FogCoordinate c) { return name_of(kCoordinateNames, c); }
std::optional<FogMode> parse_fog_mode(std::string_view s) { return value_of(kModeNames, s); }
std::optional<FogCoordinate> parse_fog_coordinate(std::string_view s) {
    return value_of(kCoordinateNames, s);
}

float fog_coordinate(const FogParams& fp, int px, int py, float depth) {
    // In double: the window-to-VRC map is projective, and near the back plane a float inverse
    // would lose more than the depth's own 2^-24 (docs/fog.md, the error model).
    const glm::dvec4 q(px + 0.5, py + 0.5, double(depth), 1.0);
    if (is_ground_fog(fp.fog.mode)) return ground_fog_coordinate(fp, q);
    const glm::dmat4& m = fp.window_to_vrc;
    if (fp.fog.coordinate == FogCoordinate::Distance) {
        const glm::dvec4 v = m * q;
        return static_cast<float>(glm::length(glm::dvec3(v) / v.w - fp.eye));
    }
    // |z| needs only the point's n and w (glm is column-major: m[column][row]).
    const double n = m[0][2] * q.x + m[1][2] * q.y + m[2][2] * q.z + m[3][2];
    const double w = m[0][3] * q.x + m[1][3] * q.y + m[2][3] * q.z + m[3][3];
    return static_cast<float>(std::abs(fp.eye.z - n / w));
}

double ground_fog_depth(const Fog& fog, const glm::dvec3& up, const glm::dvec3& a,
                        const glm::dvec3& b) {
    const double length = glm::length(b - a);
    const double density = fog.density;
    // Nothing to integrate; and no 0 times an infinite density (NaN) below.
    if (!(density > 0.0 && length > 0.0)) return 0.0;
    const double ha = glm::dot(up, a), hb = glm::dot(up, b);
    const double lo = std::min(ha, hb), hi = std::max(ha, hb);
    const double h0 = fog.height;
    if (fog.mode == FogMode::Layer) {
        // The length of the part of the segment below the top; a level segment is all or none.
        if (hi <= h0) return density * length;
        if (lo >= h0) return 0.0;
        return density * length * ((h0 - lo) / (hi - lo));
    }
    // The density e^-((h - h0) / H) is linear in h's exponent, and h linear along the segment:
    // the integral is the length times the density at the lower end times the mean of e^-(h-lo)/H
    // over the segment, (1 - e^-x) / x with x = (hi - lo) / H, in (0, 1]. Taken from the lower
    // end, nothing overflows that the answer does not (the density at the upper end of a long
    // descent from far above underflows to 0 without harm).
    const double scale = fog.scale_height;
    const double x = (hi - lo) / scale;
    const double mean = x < kLevelRise ? 1.0 - 0.5 * x : -std::expm1(-x) / x;
    return density * length * std::exp(-(lo - h0) / scale) * mean;
}

float fog_factor(const Fog& fog, float c) {
    float f = 1.0f;
    switch (fog.mode) {
        case FogMode::Linear: f = (fog.end - c) / (fog.end - fog.start); break;
        case FogMode::Exp: f = std::exp(-(fog.density * c)); break;
        case FogMode::Exp2: {
            const float dc = fog.density * c;
            f = std::exp(-(dc * dc));
            break;
        }
        case FogMode::Height:
        case FogMode::Layer: f = std::exp(-c); break;
    }
    return f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;  // NaN (an infinite coordinate) to 0: fog
}

std::uint64_t fog_chunk(const DepthChunk& dc, const Primitive* primitives, const FogParams& fp,
                        ColourChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t fogged = 0;
    float c[kMaxChunkSize];
    for (int y = 0; y < r.h; ++y) {
        const int py = r.y0 + y;
        const std::uint32_t* ids = dc.id + y * r.w;
        // The coordinates first, then the factors and the blend: two loops the compiler can
        // keep tight (fog_coordinate's arithmetic, pixel for pixel, so the same bits).
        for (int x = 0; x < r.w; ++x) {
            if (ids[x] == kNoPrimitive) continue;
            const Primitive& p = primitives[ids[x]];
            c[x] = fog_coordinate(fp, r.x0 + x, py, p.eval(p.z, r.x0 + x, py));
        }
        glm::vec4* colour = out.colour + y * r.w;
        for (int x = 0; x < r.w; ++x) {
            if (ids[x] == kNoPrimitive) continue;
            colour[x] = apply_fog(fp.fog, colour[x], fog_factor(fp.fog, c[x]));
            ++fogged;
        }
    }
    return fogged;
}

void fog_run(const Primitive& p, int px0, int py, int n, const FogParams& fp, glm::vec4* colours) {
    for (int j = 0; j < n; ++j) {
        const float c = fog_coordinate(fp, px0 + j, py, p.eval(p.z, px0 + j, py));
        colours[j] = apply_fog(fp.fog, colours[j], fog_factor(fp.fog, c));
    }
}

}  // namespace tessera
