// The test vectors' encoding: each stage call's inputs and outputs as integers, in the order the
// walkers below list them; the same walkers decode them for the replay (vector_files.cpp).
#include "golden/vectors.h"

#include <bit>
#include <type_traits>

namespace tessera::golden {

const std::array<const char*, kStages> kStageNames = {
    "setup",         "coverage",       "depth_check", "shade",  "texture_level",
    "texel_address", "texture_filter", "blend",       "resolve"};

namespace {

// One field as a vector integer: floats by their IEEE bits, bools as 0 or 1.
template <typename T>
std::int64_t encode(const T& x) {
    if constexpr (std::is_same_v<T, float>)
        return static_cast<std::int64_t>(std::bit_cast<std::uint32_t>(x));
    else
        return static_cast<std::int64_t>(x);
}

template <typename T>
void decode(T& x, std::int64_t v) {
    if constexpr (std::is_same_v<T, float>)
        x = std::bit_cast<float>(static_cast<std::uint32_t>(v));
    else if constexpr (std::is_same_v<T, bool>)
        x = v != 0;
    else
        x = static_cast<T>(v);
}

}  // namespace

template <typename F>
void walk_setup(SetupInput& in, F&& f) {
    Primitive& p = in.primitive;
    for (EdgeFunction& e : p.edge) f(e.c), f(e.dx), f(e.dy);
    f(p.xmin), f(p.ymin), f(p.xmax), f(p.ymax), f(p.ox), f(p.oy);
    for (PlaneEquation* q : {&p.z, &p.inv_w, &p.colour_w[0], &p.colour_w[1], &p.colour_w[2],
                             &p.colour_w[3], &p.uv_w[0], &p.uv_w[1]})
        f(q->a), f(q->b), f(q->c);
    for (int k = 0; k < 4; ++k) f(p.flat_colour[k]);
    f(p.transparent), f(p.flat), f(p.textured), f(p.material);
    FixedTexture& t = in.texture;
    f(t.width), f(t.height), f(t.levels), f(t.filter), f(t.wrap_s), f(t.wrap_t), f(t.mode);
    f(t.lod_rule), f(t.max_anisotropy), f(p.texel_area_ratio);
    f(in.lod_bias), f(in.min_lod), f(in.max_lod);
    FastPhongTerms& fp = in.fast;
    f(in.fast_phong), f(fp.cx), f(fp.cy), f(fp.lights), f(fp.constant_od);
    for (int k = 0; k < 4; ++k) f(fp.od[k]);
    for (int k = 0; k < 3; ++k) f(fp.ambient[k]);
    for (int i = 0; i < kFastPhongMaxLights; ++i) {
        for (int k = 0; k < 3; ++k) f(fp.diffuse[i][k]);
        for (int k = 0; k < 3; ++k) f(fp.specular[i][k]);
        for (Quadratic* q : {&fp.n_dot_l[i], &fp.spec_cos[i]})
            f(q->c0), f(q->cu), f(q->cv), f(q->cuu), f(q->cuv), f(q->cvv);
    }
    f(in.specular_exponent);
}

template <typename F>
void walk_address(TexelAddress& a, F&& f) {
    f(a.count);
    for (int k = 0; k < 2; ++k) f(a.level[k]), f(a.x0[k]), f(a.x1[k]), f(a.y0[k]), f(a.y1[k]);
    for (int k = 0; k < 2; ++k) f(a.wx[k]), f(a.wy[k]);
    f(a.level_weight);
}

namespace {

// A value's fields, walked by `walk(value, f)`, to integers and back.
template <typename T, typename Walk>
std::vector<std::int64_t> encode_all(T value, Walk&& walk) {
    std::vector<std::int64_t> v;
    walk(value, [&](auto& x) { v.push_back(encode(x)); });
    return v;
}

template <typename T, typename Walk>
T decode_all(std::span<const std::int64_t> v, bool& ok, Walk&& walk) {
    T value{};
    std::size_t i = 0;
    walk(value, [&](auto& x) {
        if (i < v.size()) decode(x, v[i]);
        ++i;
    });
    ok = i == v.size();
    return value;
}

const auto kSetup = [](SetupInput& in, auto&& f) { walk_setup(in, f); };
const auto kPrimitive = [](FixedPrimitive& p, auto&& f) { p.fields(f); };
const auto kAddress = [](TexelAddress& a, auto&& f) { walk_address(a, f); };

}  // namespace

std::vector<std::int64_t> encode_setup(SetupInput in) { return encode_all(in, kSetup); }
SetupInput decode_setup(std::span<const std::int64_t> v, bool& ok) {
    return decode_all<SetupInput>(v, ok, kSetup);
}
std::vector<std::int64_t> encode_primitive(FixedPrimitive p) { return encode_all(p, kPrimitive); }
FixedPrimitive decode_primitive(std::span<const std::int64_t> v, bool& ok) {
    return decode_all<FixedPrimitive>(v, ok, kPrimitive);
}
std::vector<std::int64_t> encode_address(TexelAddress a) { return encode_all(a, kAddress); }
TexelAddress decode_address(std::span<const std::int64_t> v, bool& ok) {
    return decode_all<TexelAddress>(v, ok, kAddress);
}

namespace {

void add(ChunkVectors& c, Stage s, std::vector<std::int64_t> in, std::vector<std::int64_t> out) {
    c.lines[static_cast<int>(s)].push_back({std::move(in), std::move(out)});
}

std::vector<std::int64_t> colour(const FixedColour& c, int channels = 4) {
    return {c.c, c.c + channels};
}

}  // namespace

void ChunkVectors::setup(std::uint32_t id, const SetupInput& in, FixedPrimitive out) {
    std::vector<std::int64_t> v{id};
    const std::vector<std::int64_t> fields = encode_setup(in);
    v.insert(v.end(), fields.begin(), fields.end());
    add(*this, Stage::Setup, std::move(v), encode_primitive(out));
}

void ChunkVectors::coverage(std::uint32_t id, int px, int py, CoverageMask out) {
    add(*this, Stage::Coverage, {id, px, py}, {out});
}

void ChunkVectors::depth(std::uint32_t id, int px, int py, int sample, std::int64_t stored,
                         const DepthResult& out) {
    add(*this, Stage::DepthCheck, {id, px, py, sample, stored}, {out.z, out.pass});
}

void ChunkVectors::shade(std::uint32_t id, int px, int py, const FixedColour& out) {
    add(*this, Stage::Shade, {id, px, py}, colour(out));
}

void ChunkVectors::texture_level(std::uint32_t id, int px, int py, const FixedFootprint& out) {
    add(*this, Stage::TextureLevel, {id, px, py},
        {out.u, out.v, out.lambda, out.taps, out.axis_u, out.axis_v});
}

void ChunkVectors::texel_address(std::uint32_t id, const FixedFootprint& in, int probe,
                                 const TexelAddress& out) {
    add(*this, Stage::TexelAddress,
        {id, in.u, in.v, in.lambda, in.taps, in.axis_u, in.axis_v, probe}, encode_address(out));
}

void ChunkVectors::texture_filter(std::uint32_t id, std::span<const TexelProbe> probes,
                                  const FixedColour& shaded, const FixedColour& out) {
    std::vector<std::int64_t> in{id, static_cast<std::int64_t>(probes.size())};
    for (const TexelProbe& p : probes) {
        for (std::int64_t x : encode_address(p.address)) in.push_back(x);
        for (int l = 0; l < 2; ++l)
            for (int i = 0; i < 4; ++i) in.push_back(p.texels[l][i]);
    }
    for (std::int64_t x : colour(shaded)) in.push_back(x);
    add(*this, Stage::TextureFilter, std::move(in), colour(out));
}

void ChunkVectors::blend(const FixedColour& opaque, std::span<const BlendFragment> frags,
                         const FixedColour& out) {
    std::vector<std::int64_t> in = colour(opaque, 3);
    in.push_back(static_cast<std::int64_t>(frags.size()));
    for (const BlendFragment& f : frags) {
        in.push_back(f.z);
        for (std::int64_t x : colour(f.colour)) in.push_back(x);
    }
    add(*this, Stage::Blend, std::move(in), colour(out, 3));
}

void ChunkVectors::resolve(std::span<const FixedColour> samples, const Rgb8& out) {
    std::vector<std::int64_t> in{static_cast<std::int64_t>(samples.size())};
    for (const FixedColour& s : samples)
        for (std::int64_t x : colour(s, 3)) in.push_back(x);
    add(*this, Stage::Resolve, std::move(in), {out.r, out.g, out.b});
}

}  // namespace tessera::golden
