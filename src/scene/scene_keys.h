// Scene files (docs/scene-format.md): the keys each kind of JSON object accepts and the format's
// limits, in one place so that the loader, docs/scene.schema.json and the test comparing the two
// cannot drift apart.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tessera::scene_keys {

using std::string_view_literals::operator""sv;

inline constexpr std::array kTop{"viewport"sv, "camera"sv, "lights"sv, "textures"sv, "materials"sv,
                                 "objects"sv, "options"sv, "animation"sv, "fog"sv, "passes"sv,
                                 "rects"sv,
                                 // image layers (docs/layers.md)
                                 "layers"sv, "layer_reuse"sv};

// Image layers (tessera/layers.h) and their reuse across frames.
inline constexpr std::array kLayer{"name"sv, "priority"sv, "depth"sv,
                                   "warp"sv, "update"sv,   "threshold"sv};
inline constexpr std::array kLayerReuse{"enabled"sv, "threshold"sv, "budget"sv, "margin"sv};

// A screen rectangle overlaid on the image (tessera/scene.h's ScreenRect).
inline constexpr std::array kRect{"position"sv, "size"sv, "colour"sv, "texture"sv, "depth"sv};

// The stencil test of a material or pass, and one pass (tessera/stencil.h).
inline constexpr std::array kStencil{"func"sv, "ref"sv,        "read_mask"sv, "write_mask"sv,
                                     "fail"sv, "depth_fail"sv, "pass"sv};
inline constexpr std::array kPass{"objects"sv,    "transforms"sv, "colour_write"sv, "depth_write"sv,
                                  "depth_func"sv, "stencil"sv,    "clear_depth"sv};

// glLineStipple's state (tessera/scene.h's LineStipple).
inline constexpr std::array kLineStipple{"factor"sv, "pattern"sv};

// OpenGL's fog (tessera/fog.h).
inline constexpr std::array kFog{"mode"sv,   "coordinate"sv, "start"sv,        "end"sv, "density"sv,
                                 "colour"sv, "height"sv,     "scale_height"sv, "up"sv};

// Many frames (tessera/animation.h): how many, and the camera's turntable orbit.
inline constexpr std::array kAnimation{"frames"sv, "orbit"sv, "interpolation"sv, "camera"sv,
                                       "objects"sv};
inline constexpr std::array kCameraKey{"frame"sv, "eye"sv, "target"sv, "up"sv};
inline constexpr std::array kTransformKey{"frame"sv, "translate"sv, "rotate"sv, "scale"sv};
inline constexpr std::array kKeyRotation{"axis"sv, "degrees"sv};
inline constexpr std::array kFrames{"count"sv, "fps"sv};
inline constexpr std::array kOrbit{"center"sv, "axis"sv, "degrees"sv};
// Frames an animation may have: a day at 24 frames a second, and far past any dataset's need.
inline constexpr int kMaxFrames = 24 * 60 * 60 * 24;

// A reflective material's environment map (tessera/environment.h).
inline constexpr std::array kEnvironment{"sphere"sv, "cube"sv, "reflectivity"sv};

// A texture: an image file or a built-in procedural one, and how materials sample it.
inline constexpr std::array kTexture{
    "name"sv,    "file"sv,           "procedural"sv, "size"sv,        "filter"sv,   "wrap"sv,
    "wrap_s"sv,  "wrap_t"sv,         "mode"sv,       "lod"sv,         "lod_bias"sv, "min_lod"sv,
    "max_lod"sv, "max_anisotropy"sv, "format"sv,     "trec_quality"sv};
inline constexpr std::array kProceduralTextures{"checker"sv, "stone"sv, "rings"sv};
inline constexpr std::array kViewport{"width"sv, "height"sv, "background"sv};

// "camera" holds either the look-at form (the single key "look_at") or the thesis's VRC form.
inline constexpr std::array kLookAtCamera{"look_at"sv};
inline constexpr std::array kLookAt{"eye"sv, "target"sv, "up"sv, "fovy"sv, "near"sv, "far"sv};
inline constexpr std::array kVrcCamera{"vrp"sv,    "vpn"sv,   "vup"sv,  "prp"sv,
                                       "window"sv, "front"sv, "back"sv, "projection"sv};

inline constexpr std::array kAmbientLight{"type"sv, "colour"sv};
inline constexpr std::array kPointLight{"type"sv,    "position"sv,    "colour"sv, "specular"sv,
                                        "ambient"sv, "attenuation"sv, "shadow"sv};
inline constexpr std::array kSpotLight{"type"sv,     "position"sv, "direction"sv,   "colour"sv,
                                       "specular"sv, "ambient"sv,  "attenuation"sv, "cutoff"sv,
                                       "exponent"sv, "shadow"sv};
inline constexpr std::array kDirectionalLight{"type"sv,     "direction"sv, "colour"sv,
                                              "specular"sv, "ambient"sv,   "shadow"sv};
// A light's shadow map (tessera/shadow.h, docs/shadows.md).
inline constexpr std::array kShadow{"size"sv, "bias"sv,   "slope_bias"sv,
                                    "pcf"sv,  "bounds"sv, "near"sv};

inline constexpr std::array kMaterial{"name"sv,
                                      "ka"sv,
                                      "kd"sv,
                                      "ks"sv,
                                      "n"sv,
                                      "od"sv,
                                      "os"sv,
                                      "alpha"sv,
                                      "texture"sv,
                                      "shading"sv,
                                      "lighting_model"sv,
                                      "roughness"sv,
                                      "f0"sv,
                                      "ior"sv,
                                      "smoothness"sv,
                                      "metalness"sv,
                                      "transparency"sv,
                                      "line_width"sv,
                                      "point_size"sv,
                                      "point_smooth"sv,
                                      "stencil"sv,
                                      "line_stipple"sv,
                                      "environment"sv};
// A material given inline in an object: the same without a name.
inline constexpr std::array kInlineMaterial{"ka"sv,           "kd"sv,
                                            "ks"sv,           "n"sv,
                                            "od"sv,           "os"sv,
                                            "alpha"sv,        "texture"sv,
                                            "shading"sv,      "lighting_model"sv,
                                            "roughness"sv,    "f0"sv,
                                            "ior"sv,          "smoothness"sv,
                                            "metalness"sv,    "transparency"sv,
                                            "line_width"sv,   "point_size"sv,
                                            "point_smooth"sv, "stencil"sv,
                                            "line_stipple"sv, "environment"sv};

inline constexpr std::array kObject{"name"sv,    "mesh"sv,   "material"sv, "transforms"sv,
                                    "pattern"sv, "colour"sv, "layer"sv};

inline constexpr std::array kFileMesh{"file"sv};
inline constexpr std::array kInlineMesh{"positions"sv, "normals"sv, "colours"sv,    "texcoords"sv,
                                        "triangles"sv, "lines"sv,   "line_loops"sv, "points"sv};
inline constexpr std::array kPlaneMesh{"generator"sv, "nx"sv, "ny"sv};
inline constexpr std::array kCubeMesh{"generator"sv, "subdivisions"sv};
inline constexpr std::array kSphereMesh{"generator"sv, "radius"sv, "stacks"sv, "slices"sv};
inline constexpr std::array kConeMesh{"generator"sv, "radius"sv, "height"sv, "slices"sv, "cap"sv};
inline constexpr std::array kCylinderMesh{"generator"sv, "radius"sv, "height"sv, "slices"sv,
                                          "caps"sv};
inline constexpr std::array kTorusMesh{"generator"sv, "major_radius"sv, "minor_radius"sv,
                                       "major_segments"sv, "minor_segments"sv};
inline constexpr std::array kGenerators{"plane"sv, "cube"sv,     "sphere"sv,
                                        "cone"sv,  "cylinder"sv, "torus"sv};

// Each transform is an object with exactly one of these keys.
inline constexpr std::array kTransform{"translate"sv, "scale"sv,    "rotate_x"sv,
                                       "rotate_y"sv,  "rotate_z"sv, "matrix"sv};

inline constexpr std::array kOptions{
    "chunk_size"sv, "clip"sv,          "shading"sv,    "depth_func"sv, "cull"sv,
    "profile"sv,    "interpolation"sv, "antialias"sv,  "threads"sv,    "counters"sv,
    "cache_size"sv, "cache_line"sv,    "cache_ways"sv, "arithmetic"sv, "organisation"sv};

inline constexpr std::array kPatterns{"rings"sv, "stone"sv, "checker"sv};

// Tessellation counts of the generators (quads per side, stacks, slices, segments). 4096^2 * 2
// triangles = 33.5 million, so a single generator at the limit still fits kMaxSceneTriangles.
inline constexpr int kMaxTessellation = 4096;
// Triangles a scene may draw in all (each object counted, shared meshes once per use): at ~1.2 GB
// for 50 million generated triangles with their vertices, a file asking for more is a mistake or
// an attack. Checked before a generator allocates.
inline constexpr std::uint64_t kMaxSceneTriangles = 50'000'000;
// The nearest a look-at camera's front plane may lie to the eye: the view plane is one unit from
// the eye and the front plane at n = 1 - near, which single precision (2^-24 apart near 1) can
// only place 1e-6 or more in front of it with under 10% error.
inline constexpr float kMinNear = 1e-6f;
// A procedural texture's side, texels.
inline constexpr int kMaxProceduralTextureSize = 4096;
// Scene files, OBJ and MTL files are read whole into memory; their size is checked first.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{1} << 30;
inline constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{1} << 30;

}  // namespace tessera::scene_keys
