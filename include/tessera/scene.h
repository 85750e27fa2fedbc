// The retained scene (thesis chapter 2 and section 1.5): objects with shared vertex lists and
// triangle index lists, materials, lights, a camera and the pipeline options. A scene is built in
// code or loaded from a scene file (load_scene) or a bare model (load_model_scene).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/environment.h"
#include "tessera/fog.h"
#include "tessera/layers.h"
#include "tessera/options.h"
#include "tessera/shadow.h"
#include "tessera/stencil.h"
#include "tessera/texture.h"

namespace tessera {

// One triangle of a mesh: three indices into the mesh's vertex lists, counter-clockwise seen from
// the front.
struct Triangle {
    std::uint32_t v[3];
};

// One line segment of a mesh: two indices into its vertex lists (strips and loops are stored as
// their segments).
struct Line {
    std::uint32_t v[2];
};

// Chapter 2's object data: a list each of vertices, colours, normals and texture coordinates, and
// triangles indexing them; besides the triangles, line segments and points (Tayra's other
// primitive kinds, thesis section 1.13.3). The attribute lists are either empty or as long as
// `positions`.
struct Mesh {
    std::vector<glm::vec3> positions;  // object space
    std::vector<glm::vec3> normals;    // object space, unit length
    std::vector<glm::vec4> colours;    // linear RGBA in [0,1]; when present they replace Od
    std::vector<glm::vec2> texcoords;  // (u, v)
    std::vector<Triangle> triangles;
    std::vector<Line> lines;
    // One flag a segment of `lines`, or empty: 1 where the segment continues the one before it
    // (a strip or loop), so that a line stipple runs on along them as OpenGL's does along a
    // GL_LINE_STRIP; 0 (or empty) where it starts afresh, as each of GL_LINES does.
    std::vector<std::uint8_t> line_continues;
    std::vector<std::uint32_t> points;  // vertex indices
};

// OpenGL's glLineStipple: fragment i of a strip (counted along each segment's major axis from its
// first vertex, on along the strip: Mesh::line_continues) is drawn when bit (i / factor) mod 16
// of `pattern` is set (docs/lines.md).
struct LineStipple {
    int factor = 1;                  // 1..256
    std::uint16_t pattern = 0xffff;  // bit 0 first
};

// A material: its reflection model and that model's parameters (section 1.8, docs/shading.md),
// and how it is shaded. Phong and Blinn follow equation 3.2,
// I = Ia ka Od + sum fatt Ip [kd Od cos(theta) + ks Os cos^n(alpha)]; Cook-Torrance uses ka, kd,
// ks, Od, Os, roughness and ior; Strauss uses Od as its colour C, smoothness, metalness,
// transparency and ior.
struct Material {
    std::string name;
    float ka = 1.0f;                 // ambient reflection coefficient
    float kd = 1.0f;                 // diffuse reflection coefficient
    float ks = 0.0f;                 // specular reflection coefficient W(theta) = ks
    float n = 1.0f;                  // specular exponent
    glm::vec3 od{0.8f, 0.8f, 0.8f};  // diffuse (object) colour Od
    glm::vec3 os{1.0f, 1.0f, 1.0f};  // specular colour Os
    float alpha = 1.0f;              // opacity: below 1, transparent (drawn as fragments)
    std::optional<Shading> shading;  // none: the scene's Options::shading
    LightingModel model = LightingModel::Phong;
    float roughness = 0.3f;   // Cook-Torrance m: RMS slope of the microfacets, (0, 1]
    float ior = 1.5f;         // index of refraction, >= 1: Cook-Torrance's Fresnel term, Strauss n
    float smoothness = 0.5f;  // Strauss s in [0, 1]: 0 perfectly diffuse, 1 perfectly specular
    float metalness = 0.0f;   // Strauss m in [0, 1]: 1 a metal
    float transparency = 0.0f;  // Strauss t in [0, 1]: enters the reflectances only (see alpha)
    // Light the surface gives off itself (glTF's emissive), linear RGB added to the lit colour
    // before it is clamped, whatever the model; not attenuated, not textured.
    glm::vec3 emission{0.0f};
    float line_width = 1.0f;  // pixels, (0, 255]: OpenGL's glLineWidth (aliased: rounded, >= 1)
    std::optional<LineStipple> line_stipple;  // none: solid lines
    float point_size = 1.0f;                  // pixels, (0, 255]: OpenGL's glPointSize
    // OpenGL's GL_POINT_SMOOTH: round points, discs of diameter point_size (docs/lines.md).
    bool point_smooth = false;
    std::shared_ptr<const Texture> texture;  // none: untextured
    Sampler sampler;                         // how `texture` is filtered, wrapped and combined
    // The stencil test and operations its primitives meet (docs/stencil.md); none: no stencil
    // test. A pass's own stencil state replaces it.
    std::optional<Stencil> stencil;
    // A reflective material: the environment it mirrors (docs/environment-maps.md); none: none.
    std::shared_ptr<const EnvironmentMap> environment;
};

// Spot: a point light shining into a cone about `direction` (OpenGL's GL_SPOT_* lights).
enum class LightType { Ambient, Point, Directional, Spot };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 colour{1.0f};    // Ia for ambient lights, Ip (diffuse intensity) otherwise
    glm::vec3 specular{1.0f};  // Ip used for the specular term (OpenGL keeps it apart)
    glm::vec3 ambient{0.0f};   // per-light ambient, attenuated like the rest (OpenGL's GL_AMBIENT)
    glm::vec3 position{0.0f};  // world space, point lights
    glm::vec3 direction{0.0f, 0.0f, -1.0f};   // world space, direction the light travels
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // c1, c2, c3 of equation 3.1
    // Spot lights (OpenGL 2.1 section 2.14.1): no light beyond `spot_cutoff` degrees from
    // `direction` (0..90), and (cos angle)^spot_exponent inside it (0..128).
    float spot_cutoff = 180.0f;
    float spot_exponent = 0.0f;
    // Point, spot and directional lights: a depth map from the light shadows what it lights
    // (docs/shadows.md); none: no shadows.
    std::optional<LightShadow> shadow{};
};

enum class Projection { Perspective, Parallel };

// The view volume of sections 3.4-3.5 (Foley et al.): a view reference coordinate system (VRC)
// given by VRP, VPN and VUP; the projection reference point PRP and the window in VRC; front and
// back clipping planes as n coordinates in VRC (front > back).
struct Camera {
    glm::vec3 vrp{0.0f, 0.0f, 0.0f};
    glm::vec3 vpn{0.0f, 0.0f, 1.0f};
    glm::vec3 vup{0.0f, 1.0f, 0.0f};
    glm::vec3 prp{0.0f, 0.0f, 1.0f};
    float umin = -1.0f, umax = 1.0f, vmin = -1.0f, vmax = 1.0f;
    float front = 0.5f;
    float back = -100.0f;
    Projection projection = Projection::Perspective;
};

// The look-at form: the eye at `eye`, looking at `target`; the view plane one unit in front of the
// eye, so VRP = eye + unit(target - eye), PRP = (0, 0, 1), and the window sized by the vertical
// field of view and the aspect ratio (width / height).
Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fovy_degrees, float aspect,
               float near_distance, float far_distance);

// The world-space position of the centre of projection (perspective) and the unit direction
// towards the viewer (parallel); lighting needs the one or the other for its view vector.
glm::vec3 eye_position(const Camera&);

struct Object {
    std::string name;
    std::shared_ptr<const Mesh> mesh;
    glm::mat4 transform{1.0f};   // object space -> world space, the composite of section 3.1.1
    std::uint32_t material = 0;  // index into Scene::materials
    std::uint32_t layer = 0;     // index into Scene::layers when it has any (docs/layers.md)
};

// Largest viewport side in pixels: a 16384 x 16384 frame (2 GiB of colour and depth) renders
// with the same per-chunk memory as a small one. The raster half's integer budget is set by the
// guard band (src/core/limits.h), twice this side, not by the viewport.
inline constexpr int kMaxViewport = 16384;

// A rectangle overlaid on the image (Tayra's rectangles, thesis section 1.13.3): a screen-space
// fill or textured blit, drawn after every object, on top of them or depth-tested at a window
// depth of its own (docs/rects.md).
struct ScreenRect {
    glm::vec2 position{0.0f};  // its top-left corner, pixels from the image's top-left corner
    glm::vec2 size{1.0f};      // pixels, > 0
    glm::vec3 colour{1.0f};    // RGB in [0,1]; modulates the texture as the sampler's mode says
    std::shared_ptr<const Texture> texture;  // none: a fill; else (0,0) at its bottom-left
    Sampler sampler;
    std::optional<float> depth;  // window depth in [0,1], depth-tested; none: on top
};

struct Scene {
    int width = 640;  // 1..kMaxViewport
    int height = 480;
    glm::vec3 background{0.0f, 0.0f, 0.0f};
    Camera camera;
    std::vector<Light> lights;
    std::vector<Material> materials{Material{}};
    std::vector<Object> objects;
    Options options;
    std::optional<Fog> fog;  // none: no fog
    // Drawn in order, each over the objects it names, all of them in a chunk before the next
    // chunk; none: one pass of every object with the options' depth function.
    std::vector<Pass> passes;
    std::vector<ScreenRect> rects;  // in order, after every pass
    // Image layers (docs/layers.md): none, one image as always; else each object in the layer
    // Object::layer names, each layer rendered alone and composited by the compositor.
    std::vector<Layer> layers;
    LayerReuse layer_reuse;
    // The clear colour's alpha is 0 and the image premultiplied (a layer over others); false:
    // the background is opaque.
    bool transparent_background = false;
};

// Throws tessera::Error if anything is inconsistent: an index out of range, NaN or infinite
// numbers, a degenerate camera, an empty mesh. `where` names the source in messages.
void validate(const Scene&, const std::string& where = "scene");

}  // namespace tessera
