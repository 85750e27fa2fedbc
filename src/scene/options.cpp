// Pipeline option names as the scene format and the CLI spell them.
#include "tessera/options.h"

#include <fmt/format.h>

#include "core/enum_names.h"
#include "tessera/error.h"

namespace tessera {
namespace {

constexpr NameTable<ClipMode, 2> kClip{{{ClipMode::Clip, "clip"}, {ClipMode::Scissor, "scissor"}}};
constexpr NameTable<Shading, 4> kShading{{{Shading::Flat, "flat"},
                                          {Shading::Gouraud, "gouraud"},
                                          {Shading::Phong, "phong"},
                                          {Shading::FastPhong, "fast_phong"}}};
constexpr NameTable<LightingModel, 4> kLightingModel{
    {{LightingModel::Phong, "phong"},
     {LightingModel::Blinn, "blinn"},
     {LightingModel::CookTorrance, "cook_torrance"},
     {LightingModel::Strauss, "strauss"}}};
constexpr NameTable<DepthFunc, 8> kDepth{{
    {DepthFunc::Never, "never"},
    {DepthFunc::Less, "less"},
    {DepthFunc::Equal, "equal"},
    {DepthFunc::LessEqual, "lequal"},
    {DepthFunc::Greater, "greater"},
    {DepthFunc::NotEqual, "notequal"},
    {DepthFunc::GreaterEqual, "gequal"},
    {DepthFunc::Always, "always"},
}};
constexpr NameTable<CullMode, 3> kCull{
    {{CullMode::None, "none"}, {CullMode::Back, "back"}, {CullMode::Front, "front"}}};
constexpr NameTable<Profile, 2> kProfile{{{Profile::Thesis, "thesis"}, {Profile::GL, "gl"}}};

constexpr NameTable<Interpolation, 2> kInterpolation{
    {{Interpolation::Perspective, "perspective"}, {Interpolation::Affine, "affine"}}};

constexpr NameTable<Antialias, 3> kAntialias{{{Antialias::None, "none"},
                                              {Antialias::ABuffer8, "abuffer8"},
                                              {Antialias::ABuffer16, "abuffer16"}}};

constexpr NameTable<Arithmetic, 2> kArithmetic{
    {{Arithmetic::Float, "float"}, {Arithmetic::Fixed, "fixed"}}};

constexpr NameTable<Organisation, 4> kOrganisation{{{Organisation::Tessera, "tessera"},
                                                    {Organisation::Heresy, "heresy"},
                                                    {Organisation::Talisman, "talisman"},
                                                    {Organisation::Tayra, "tayra"}}};

}  // namespace

std::string_view to_string(Arithmetic v) { return name_of(kArithmetic, v); }
std::optional<Arithmetic> parse_arithmetic(std::string_view s) { return value_of(kArithmetic, s); }

std::string_view to_string(Organisation v) { return name_of(kOrganisation, v); }
std::optional<Organisation> parse_organisation(std::string_view s) {
    return value_of(kOrganisation, s);
}
std::string_view to_string(Antialias v) { return name_of(kAntialias, v); }
std::optional<Antialias> parse_antialias(std::string_view s) { return value_of(kAntialias, s); }
std::string_view to_string(Interpolation v) { return name_of(kInterpolation, v); }
std::optional<Interpolation> parse_interpolation(std::string_view s) {
    return value_of(kInterpolation, s);
}
std::string_view to_string(ClipMode v) { return name_of(kClip, v); }
std::string_view to_string(Shading v) { return name_of(kShading, v); }
std::string_view to_string(LightingModel v) { return name_of(kLightingModel, v); }
std::string_view to_string(DepthFunc v) { return name_of(kDepth, v); }
std::string_view to_string(CullMode v) { return name_of(kCull, v); }
std::string_view to_string(Profile v) { return name_of(kProfile, v); }
std::optional<ClipMode> parse_clip_mode(std::string_view s) { return value_of(kClip, s); }
std::optional<Shading> parse_shading(std::string_view s) { return value_of(kShading, s); }
std::optional<LightingModel> parse_lighting_model(std::string_view s) {
    return value_of(kLightingModel, s);
}
std::optional<DepthFunc> parse_depth_func(std::string_view s) { return value_of(kDepth, s); }
std::optional<CullMode> parse_cull_mode(std::string_view s) { return value_of(kCull, s); }
std::optional<Profile> parse_profile(std::string_view s) { return value_of(kProfile, s); }

void validate(const Options& o, const std::string& where) {
    const int c = o.chunk_size;
    if (c != 8 && c != 16 && c != 32 && c != 64 && c != 128)
        throw Error(fmt::format("{}: chunk_size must be 8, 16, 32, 64 or 128, not {}", where, c));
    if (o.threads < 0 || o.threads > 1024)
        throw Error(
            fmt::format("{}: threads must be 0 (all cores) to 1024, not {}", where, o.threads));
    const auto pow2 = [](int x) { return x > 0 && (x & (x - 1)) == 0; };
    if (!pow2(o.cache_size) || !pow2(o.cache_line) || !pow2(o.cache_ways) ||
        o.cache_line * o.cache_ways > o.cache_size)
        throw Error(fmt::format(
            "{}: the texture cache's size ({}), line ({}) and ways ({}) must be powers of two "
            "with line x ways at most the size",
            where, o.cache_size, o.cache_line, o.cache_ways));
    // Neither Heresy's specification nor Tayra's single-pass pipeline has coverage-mask
    // anti-aliasing (thesis 1.17.4, 1.17.6: Tayra's is multi-pass, through the host).
    if ((o.organisation == Organisation::Heresy || o.organisation == Organisation::Tayra) &&
        o.antialias != Antialias::None)
        throw Error(fmt::format("{}: organisation {} has no anti-aliasing (antialias must be none)",
                                where, to_string(o.organisation)));
}

}  // namespace tessera
