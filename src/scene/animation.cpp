// Animation (include/tessera/animation.h): the scene file's "animation" key, and a scene's camera
// at a given frame.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "scene/animation_read.h"
#include "scene/scene_keys.h"
#include "tessera/error.h"

namespace tessera {

namespace keys = scene_keys;
using scene_json::Value;

Animation read_animation(const Value& v) {
    v.expect_object(keys::kAnimation);
    Animation a;
    if (const auto f = v.find("frames")) {
        f->expect_object(keys::kFrames);
        a.frames = (*f)["count"].integer(1, keys::kMaxFrames);
        a.fps = scene_json::number_or(*f, "fps", a.fps);
        if (!(a.fps > 0.0f)) (*f)["fps"].fail("must be above 0");
    }
    if (const auto o = v.find("orbit")) {
        o->expect_object(keys::kOrbit);
        Turntable t;
        if (const auto c = o->find("center")) t.center = c->vec3();
        if (const auto ax = o->find("axis")) {
            t.axis = ax->vec3();
            if (!(glm::length(glm::dvec3(t.axis)) > 0.0)) ax->fail("must not be zero");
        }
        t.degrees = scene_json::number_or(*o, "degrees", t.degrees);
        a.orbit = t;
    }
    return a;
}

Animation load_animation(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open file", path));
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const scene_json::Json json = scene_json::parse(text, path);
    const Value root(json, "", path);
    const auto v = root.is_object() ? root.find("animation") : std::nullopt;
    return v ? read_animation(*v) : Animation{};
}

Scene scene_at_frame(const Scene& scene, const Animation& animation, int frame) {
    if (frame < 0 || frame >= animation.frames)
        throw Error(fmt::format("frame {} is outside the animation's frames 0..{}", frame,
                                animation.frames - 1));
    Scene s = scene;
    if (!animation.orbit) return s;
    const Turntable& t = *animation.orbit;
    // Rodrigues' rotation in double: the same camera for frame k however it is reached.
    const double angle = glm::radians(double(t.degrees) * frame / animation.frames);
    const glm::dvec3 k = glm::normalize(glm::dvec3(t.axis));
    const double c = std::cos(angle), sn = std::sin(angle);
    const auto turn = [&](glm::dvec3 x) {
        return x * c + glm::cross(k, x) * sn + k * glm::dot(k, x) * (1.0 - c);
    };
    const glm::dvec3 centre(t.center);
    Camera& cam = s.camera;
    cam.vrp = glm::vec3(centre + turn(glm::dvec3(cam.vrp) - centre));
    cam.vpn = glm::vec3(turn(glm::dvec3(cam.vpn)));
    cam.vup = glm::vec3(turn(glm::dvec3(cam.vup)));
    return s;
}

}  // namespace tessera
