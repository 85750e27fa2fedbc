// Scene input: a bare model file (OBJ or glTF) -> a whole scene around it, framed as model viewers
// frame one: a camera that sees the bounding sphere from a 3/4 view or a chosen side (or the
// file's own camera), the file's lights or a three-point rig.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "scene/mesh_build.h"
#include "scene/scene_keys.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string extension(const std::string& path) {
    std::string e = fs::path(path).extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

constexpr float kFovy = 45.0f;  // degrees, the framing camera's vertical field of view

struct Sphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
};

// The bounding sphere of every placed vertex, centred on their box (close to the smallest
// sphere and cheap).
Sphere bounds(const LoadedModel& m) {
    const auto placed = [&](std::size_t k, const glm::vec3& p) {
        return m.part_transform.empty() ? p : glm::vec3(m.part_transform[k] * glm::vec4(p, 1.0f));
    };
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t k = 0; k < m.parts.size(); ++k)
        for (const glm::vec3& p : m.parts[k]->positions) {
            const glm::vec3 q = placed(k, p);
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    Sphere s;
    s.centre = 0.5f * (lo + hi);
    float r = 0.0f;
    for (std::size_t k = 0; k < m.parts.size(); ++k)
        for (const glm::vec3& p : m.parts[k]->positions)
            r = std::max(r, glm::length(placed(k, p) - s.centre));
    if (!std::isfinite(s.centre.x) || !std::isfinite(s.centre.y) || !std::isfinite(s.centre.z))
        s.centre = glm::vec3(0.0f);
    s.radius = r > 1e-20f && std::isfinite(r) ? r : 1.0f;
    return s;
}

// The model's own axes: up, the side it shows to the front, and its right.
struct Axes {
    glm::vec3 up, front, right;
};
Axes axes(UpAxis up) {
    if (up == UpAxis::Z) return {{0, 0, 1}, {0, -1, 0}, {1, 0, 0}};  // CAD: front looks along +Y
    return {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};                        // glTF and OBJ
}

// Towards the eye from the model's centre, and the camera's up, for each view.
void view_direction(ModelView view, const Axes& a, glm::vec3* towards_eye, glm::vec3* up) {
    *up = a.up;
    switch (view) {
        case ModelView::Front: *towards_eye = a.front; break;
        case ModelView::Back: *towards_eye = -a.front; break;
        case ModelView::Right: *towards_eye = a.right; break;
        case ModelView::Left: *towards_eye = -a.right; break;
        case ModelView::Top:
            *towards_eye = a.up;
            *up = -a.front;  // the back of the model at the top of the picture
            break;
        case ModelView::Bottom:
            *towards_eye = -a.up;
            *up = a.front;
            break;
        case ModelView::Iso: *towards_eye = glm::normalize(a.front + a.right + a.up); break;
        case ModelView::ThreeQuarter: {
            // 35 degrees round to the right of the front, 25 above: a box shows three faces
            // unequally, which reads as depth.
            const float az = glm::radians(35.0f), el = glm::radians(25.0f);
            *towards_eye =
                glm::normalize(std::cos(el) * std::cos(az) * a.front +
                               std::cos(el) * std::sin(az) * a.right + std::sin(el) * a.up);
            break;
        }
    }
}

Camera framed_camera(const Sphere& s, ModelView view, UpAxis up_axis, float aspect) {
    glm::vec3 towards(0.0f, 0.0f, 1.0f), up(0.0f, 1.0f, 0.0f);
    view_direction(view, axes(up_axis), &towards, &up);
    // At distance r / sin(half the narrower field of view) the sphere touches the view cone;
    // 10% more leaves a margin.
    const float half_y = glm::radians(kFovy) * 0.5f;
    const float half_x = std::atan(std::tan(half_y) * aspect);
    const float d = s.radius / std::sin(std::min(half_y, half_x)) * 1.1f;
    const glm::vec3 eye = s.centre + d * towards;
    return look_at(eye, s.centre, up, kFovy, aspect,
                   std::max(d - 2.0f * s.radius, 0.01f * s.radius), d + 2.0f * s.radius);
}

// A camera of the file: perspective through look_at, orthographic as the thesis's parallel
// projection. The viewport's aspect ratio wins over the file's, as viewers keep the vertical
// extent and widen or narrow the horizontal one.
Camera file_camera(const ModelCamera& c, const Sphere& s, float aspect) {
    const glm::vec3 eye(c.world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 forward = normalized(glm::vec3(c.world * glm::vec4(0, 0, -1, 0)));
    glm::vec3 up = normalized(glm::vec3(c.world * glm::vec4(0, 1, 0, 0)));
    if (!(glm::length(glm::cross(up, forward)) > 1e-6f)) up = glm::vec3(0, 0, 1);
    // An infinite far plane: the far side of the bounding sphere, with room to spare.
    const float reach = glm::length(eye - s.centre) + 2.0f * s.radius;
    const float znear = std::max(c.znear, scene_keys::kMinNear);
    const float zfar = c.zfar > 0.0f ? c.zfar : std::max(reach, 2.0f * znear);
    if (!c.orthographic)
        return look_at(eye, eye + forward, up, glm::degrees(c.yfov), aspect, znear, zfar);
    Camera out;
    out.projection = Projection::Parallel;
    out.vrp = eye;
    out.vpn = -forward;
    out.vup = up;
    out.prp = glm::vec3(0.0f, 0.0f, 1.0f);
    out.vmin = -c.ymag;
    out.vmax = c.ymag;
    out.umin = -c.ymag * aspect;
    out.umax = c.ymag * aspect;
    out.front = -c.znear;
    out.back = -zfar;
    return out;
}

// --camera N is the file's camera N, placed by the first node that uses it; --camera NAME the
// first placed camera of that name.
const ModelCamera& choose_camera(const LoadedModel& m, const std::string& wanted,
                                 const std::string& path) {
    if (m.cameras.empty())
        throw Error(fmt::format("{}: --camera {}: the scene places no camera", path, wanted));
    const bool number = !wanted.empty() && wanted.size() < 9 &&
                        std::all_of(wanted.begin(), wanted.end(), [](char c) {
                            return std::isdigit(static_cast<unsigned char>(c));
                        });
    for (const ModelCamera& c : m.cameras)
        if (number ? c.index == std::stoi(wanted) : c.name == wanted) return c;
    std::string names;
    for (std::size_t i = 0; i < m.cameras.size(); ++i)
        names += fmt::format("{}{}{}", i ? ", " : "", m.cameras[i].index,
                             m.cameras[i].name.empty() ? "" : " (" + m.cameras[i].name + ")");
    throw Error(fmt::format("{}: --camera {}: no such camera in the scene (it places {})", path,
                            wanted, names));
}

// Key, fill and rim lights as photographers set them, fixed to the camera so that every view is
// lit the same way: the key above the camera's left shoulder, the fill low on the right at less
// than half the key's strength (it lifts the shadows, it casts no highlight), the rim from behind
// and above, drawing the silhouette out of the background.
std::vector<Light> light_rig(const Camera& c) {
    const glm::vec3 back = normalized(c.vpn);
    const glm::vec3 right = normalized(glm::cross(c.vup, back));
    const glm::vec3 up = glm::cross(back, right);
    const auto directional = [&](glm::vec3 towards, float diffuse, float specular) {
        Light l;
        l.type = LightType::Directional;
        l.direction = -glm::normalize(towards.x * right + towards.y * up + towards.z * back);
        l.colour = glm::vec3(diffuse);
        l.specular = glm::vec3(specular);
        return l;
    };
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(0.12f);
    return {ambient, directional({-0.6f, 0.7f, 0.8f}, 0.75f, 0.6f),
            directional({0.9f, -0.2f, 0.5f}, 0.3f, 0.0f),
            directional({0.3f, 0.8f, -0.9f}, 0.45f, 0.3f)};
}

}  // namespace

std::string_view to_string(ModelView v) {
    switch (v) {
        case ModelView::ThreeQuarter: return "three-quarter";
        case ModelView::Front: return "front";
        case ModelView::Back: return "back";
        case ModelView::Left: return "left";
        case ModelView::Right: return "right";
        case ModelView::Top: return "top";
        case ModelView::Bottom: return "bottom";
        case ModelView::Iso: return "iso";
    }
    return "three-quarter";
}

std::optional<ModelView> parse_model_view(std::string_view s) {
    for (const ModelView v :
         {ModelView::ThreeQuarter, ModelView::Front, ModelView::Back, ModelView::Left,
          ModelView::Right, ModelView::Top, ModelView::Bottom, ModelView::Iso})
        if (to_string(v) == s) return v;
    return std::nullopt;
}

bool is_model_file(const std::string& path) {
    const std::string e = extension(path);
    return e == ".obj" || e == ".gltf" || e == ".glb";
}

LoadedModel load_model_within(const std::string& path, memory::Budget& budget) {
    const std::string e = extension(path);
    if (e == ".gltf" || e == ".glb") return load_gltf_within(path, budget);
    return load_obj_within(path, budget);
}

LoadedModel load_model(const std::string& path, std::uint64_t max_memory) {
    memory::Budget budget(max_memory != 0 ? max_memory : default_max_memory());
    return load_model_within(path, budget);
}

Scene load_model_scene(const std::string& path, int width, int height, std::uint64_t max_memory) {
    ModelSceneOptions o;
    o.width = width;
    o.height = height;
    o.max_memory = max_memory;
    return load_model_scene(path, o);
}

Scene load_model_scene(const std::string& path, const ModelSceneOptions& opt) {
    Scene s;
    s.width = opt.width;
    s.height = opt.height;
    validate(s, path);  // the viewport, before it becomes an aspect ratio
    memory::Budget budget(opt.max_memory != 0 ? opt.max_memory : default_max_memory());
    budget.charge(std::uint64_t(opt.width) * opt.height * memory::kFrameBytesPerPixel +
                      memory::kFixedFrameBytes,
                  [&] { return path; });
    LoadedModel model = load_model_within(path, budget);
    std::uint64_t triangles = 0;
    for (const auto& part : model.parts) triangles += part->triangles.size();
    budget.charge(triangles * memory::kFrameBytesPerTriangle, [&] { return path; });
    const auto base = static_cast<std::uint32_t>(s.materials.size());
    s.materials.insert(s.materials.end(), model.materials.begin(), model.materials.end());

    const std::string stem = fs::path(path).stem().string();
    for (std::size_t k = 0; k < model.parts.size(); ++k) {
        Object o;
        o.name = model.parts.size() == 1 ? stem : fmt::format("{}/part{}", stem, k);
        o.mesh = model.parts[k];
        o.material = base + model.part_material[k];
        if (!model.part_transform.empty()) o.transform = model.part_transform[k];
        s.objects.push_back(std::move(o));
    }

    const Sphere sphere = bounds(model);
    const float aspect = static_cast<float>(opt.width) / static_cast<float>(opt.height);
    s.camera = opt.camera ? file_camera(choose_camera(model, *opt.camera, path), sphere, aspect)
                          : framed_camera(sphere, opt.view, opt.up, aspect);
    if (model.lights.empty()) {
        s.lights = light_rig(s.camera);
    } else {
        Light ambient;
        ambient.type = LightType::Ambient;
        ambient.colour = glm::vec3(0.1f);
        s.lights = {ambient};
        s.lights.insert(s.lights.end(), model.lights.begin(), model.lights.end());
    }
    // Models are not always closed or consistently wound: back faces are culled only when the
    // file says every surface is single-sided.
    s.options.cull = model.back_faces_hidden ? CullMode::Back : CullMode::None;
    validate(s, path);
    return s;
}

}  // namespace tessera
