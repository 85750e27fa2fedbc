// Pipeline options: the switches of the thesis's pipeline that a scene file or the command line may
// set. Every option here has a scene-format key (docs/scene-format.md) and a CLI flag.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace tessera {

// Section 3.5 and chapter 5: full clipping, or scissoring (no x/y clipping; pixels outside the
// viewport are simply never produced).
enum class ClipMode { Clip, Scissor };

// Section 1.15. Flat lights each triangle once, at its centroid with its face normal; Gouraud
// lights the vertices and interpolates colours; Phong interpolates normals and positions and
// lights every visible pixel; FastPhong is Bishop and Weimer's (1986) Taylor expansion of the
// lighting about the triangle's centre, evaluated by forward differences (docs/shading.md).
enum class Shading { Flat, Gouraud, Phong, FastPhong };

// Section 1.8: the reflection model a material is lit with (docs/shading.md gives the formulas).
// Phong: equation 3.2 with the reflection vector R; Blinn: the same with the half vector H;
// CookTorrance: Beckmann microfacets, geometric attenuation and the full Fresnel term (1.14);
// Strauss: the BAGS model of Strauss (1990), equations 1.15-1.25.
enum class LightingModel { Phong, Blinn, CookTorrance, Strauss };

// The eight OpenGL depth functions (Tayra offers all of them, section 1.14.4).
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

// How attributes are interpolated across a triangle: perspective-correct (attribute/w and 1/w,
// as OpenGL does) or affine in screen space (what the thesis's pipeline did, chapter 6).
enum class Interpolation { Perspective, Affine };

// Anti-aliasing (section 4.6): none (one sample at the pixel centre), or the 4x4 coverage masks
// of the modified A-buffer, sampling 8 of the 16 positions (Winner et al. 1997) or all 16.
enum class Antialias { None, ABuffer8, ABuffer16 };

// Which faces to drop. Front faces wind counter-clockwise on screen, as in OpenGL.
enum class CullMode { None, Back, Front };

// Whose equations the pipeline follows. Thesis: equations 3.1 and 3.2 as the thesis writes them
// (attenuation clamped at 1, Phong's reflection vector), the top-left fill rule. GL: OpenGL's
// fixed-function pipeline as Mesa implements it, for comparison with a GL reference
// (docs/testing.md): attenuation 1/(kc + kl d + kq d^2) unclamped, Blinn's half vector, and the
// fill rule llvmpipe uses for a window with y up (left and, in tessera's y-down image, bottom
// edges).
enum class Profile { Thesis, GL };

// The rasterization half's arithmetic after setup: the float pipeline, or the golden model's
// integer fixed point (docs/fixed-point.md), bit-exact across compilers and thread counts.
enum class Arithmetic { Float, Fixed };
// The raster organisation that consumes the set-up primitives (docs/three-machines.md): tessera's
// own (chunks, every primitive binned, lazy shading), Heresy's (bands of scan lines the width of
// the screen, primitives bucket-sorted by their first band and kept on an active list, lazy
// shading), Talisman's (32x32 chunks, every primitive binned, pixels shaded as they are
// generated) or Tayra's (immediate mode over the whole frame in submission order, shaded as
// generated). Every organisation draws the same image; they differ in work, memory and traffic.
enum class Organisation { Tessera, Heresy, Talisman, Tayra };

struct Options {
    int chunk_size = 32;  // pixels per chunk side: 8, 16, 32, 64 or 128 (section 4: 32)
    ClipMode clip = ClipMode::Clip;
    Shading shading = Shading::Gouraud;
    DepthFunc depth_func = DepthFunc::Less;
    CullMode cull = CullMode::None;
    Interpolation interpolation = Interpolation::Perspective;
    Antialias antialias = Antialias::None;
    Profile profile = Profile::Thesis;
    Arithmetic arithmetic = Arithmetic::Float;
    Organisation organisation = Organisation::Tessera;
    int threads = 0;  // worker threads for the frame; 0 = every core
    // The instrumented model (docs/architecture-model.md): count each stage's loop trips for
    // the operation table. Changes no bit of the image.
    bool counters = false;
    // The model's texture cache (set-associative, LRU, one per chunk): bytes, bytes a line,
    // ways. Powers of two; only read with counters.
    int cache_size = 16384, cache_line = 64, cache_ways = 4;
};

// Names as the scene format and the CLI spell them. parse_* return nullopt for an unknown name.
std::string_view to_string(ClipMode);
std::string_view to_string(Shading);
std::string_view to_string(LightingModel);
std::string_view to_string(DepthFunc);
std::string_view to_string(CullMode);
std::string_view to_string(Profile);
std::string_view to_string(Interpolation);
std::string_view to_string(Antialias);
std::string_view to_string(Arithmetic);
std::string_view to_string(Organisation);
std::optional<ClipMode> parse_clip_mode(std::string_view);
std::optional<Shading> parse_shading(std::string_view);
std::optional<LightingModel> parse_lighting_model(std::string_view);
std::optional<DepthFunc> parse_depth_func(std::string_view);
std::optional<CullMode> parse_cull_mode(std::string_view);
std::optional<Profile> parse_profile(std::string_view);
std::optional<Interpolation> parse_interpolation(std::string_view);
std::optional<Antialias> parse_antialias(std::string_view);
std::optional<Arithmetic> parse_arithmetic(std::string_view);
std::optional<Organisation> parse_organisation(std::string_view);

// Checks ranges (chunk size, thread count); throws tessera::Error naming `where`.
void validate(const Options&, const std::string& where);

}  // namespace tessera
