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

// Section 1.15. Flat lights each triangle once, at its centroid with its face normal.
enum class Shading { Flat, Gouraud };

// The eight OpenGL depth functions (Tayra offers all of them, section 1.14.4).
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

// Which faces to drop. Front faces wind counter-clockwise on screen, as in OpenGL.
enum class CullMode { None, Back, Front };

struct Options {
    int chunk_size = 32;  // pixels per chunk side: 8, 16, 32, 64 or 128 (section 4: 32)
    ClipMode clip = ClipMode::Clip;
    Shading shading = Shading::Gouraud;
    DepthFunc depth_func = DepthFunc::Less;
    CullMode cull = CullMode::None;
    int threads = 0;  // worker threads for the frame; 0 = every core
};

// Names as the scene format and the CLI spell them. parse_* return nullopt for an unknown name.
std::string_view to_string(ClipMode);
std::string_view to_string(Shading);
std::string_view to_string(DepthFunc);
std::string_view to_string(CullMode);
std::optional<ClipMode> parse_clip_mode(std::string_view);
std::optional<Shading> parse_shading(std::string_view);
std::optional<DepthFunc> parse_depth_func(std::string_view);
std::optional<CullMode> parse_cull_mode(std::string_view);

// Checks ranges (chunk size, thread count); throws tessera::Error naming `where`.
void validate(const Options&, const std::string& where);

}  // namespace tessera
