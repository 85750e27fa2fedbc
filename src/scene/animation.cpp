// Animation (include/tessera/animation.h): the scene file's "animation" key, and a scene's camera
// and objects at a given frame.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/animation_read.h"
#include "scene/scene_keys.h"
#include "scene/unit_vector.h"
#include "tessera/error.h"

namespace tessera {

namespace keys = scene_keys;
using scene_json::Value;

namespace {

// Directions closer than this (the sine of their angle) span no plane for a camera.
constexpr double kParallel = 1e-6;

// A key's frame: within the animation and after the key before it.
int read_key_frame(const Value& key, int frames, int previous) {
    const Value f = key["frame"];
    const int frame = f.integer(0, frames - 1);
    if (frame <= previous)
        f.fail(fmt::format("must be after the previous key's frame {}", previous));
    return frame;
}

CameraKey read_camera_key(const Value& v, int frames, int previous) {
    v.expect_object(keys::kCameraKey);
    CameraKey k;
    k.frame = read_key_frame(v, frames, previous);
    k.eye = v["eye"].vec3();
    k.target = v["target"].vec3();
    if (const auto up = v.find("up")) {
        k.up = up->vec3();
        if (is_zero(k.up)) up->fail("must not be zero");
    }
    const glm::dvec3 view = glm::dvec3(k.target) - glm::dvec3(k.eye);
    if (!(glm::length(view) > 0.0)) v["target"].fail("must differ from \"eye\"");
    if (parallel(view, glm::dvec3(k.up), kParallel))
        v.has("up") ? v["up"].fail("is parallel to the view direction (target - eye)")
                    : v.fail("the view direction (target - eye) is vertical: give \"up\"");
    return k;
}

TransformKey read_transform_key(const Value& v, int frames, int previous) {
    v.expect_object(keys::kTransformKey);
    TransformKey k;
    k.frame = read_key_frame(v, frames, previous);
    if (const auto t = v.find("translate")) k.translate = t->vec3();
    if (const auto r = v.find("rotate")) {
        r->expect_object(keys::kKeyRotation);
        const Value axis = (*r)["axis"];
        const glm::vec3 a = axis.vec3();
        if (is_zero(a)) axis.fail("must not be zero");
        const double degrees = (*r)["degrees"].number();
        const glm::dvec3 unit = glm::dvec3(a) / glm::length(glm::dvec3(a));
        k.rotate = glm::quat(glm::angleAxis(glm::radians(degrees), unit));
    }
    if (const auto s = v.find("scale")) {
        k.scale = s->vec3();
        if (!(k.scale.x != 0.0f && k.scale.y != 0.0f && k.scale.z != 0.0f))
            s->fail("must not have a zero component (the object would be flat)");
    }
    return k;
}

// Keys read from an array of objects, at least one, in increasing frame order.
template <class Key, class Read>
std::vector<Key> read_keys(const Value& array, int frames, Read read) {
    const std::size_t n = array.array_size();
    if (n == 0) array.fail("needs at least one key");
    std::vector<Key> out;
    int previous = -1;
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back(read(array.at(i), frames, previous));
        previous = out.back().frame;
    }
    return out;
}

// Where `frame` falls among the keys: the segment [i, i + 1] and the fraction s along it; i is the
// end key itself (s = 0) before the first key and after the last.
template <class Key>
std::pair<std::size_t, double> locate(const std::vector<Key>& keys, int frame) {
    if (frame <= keys.front().frame) return {0, 0.0};
    if (frame >= keys.back().frame) return {keys.size() - 1, 0.0};
    std::size_t i = 0;
    while (keys[i + 1].frame <= frame) ++i;
    return {i, double(frame - keys[i].frame) / double(keys[i + 1].frame - keys[i].frame)};
}

// The value of a vector quantity of the keys at segment i, fraction s: straight, or a cubic
// Hermite curve whose tangent at each key is the chord between its neighbours per frame
// (Catmull-Rom for keys at any spacing); the end keys take the chord to their one neighbour.
template <class Key, class Get>
glm::dvec3 along(const std::vector<Key>& keys, std::size_t i, double s, KeyInterpolation how,
                 Get get) {
    const glm::dvec3 p0 = glm::dvec3(get(keys[i]));
    if (s == 0.0) return p0;
    const glm::dvec3 p1 = glm::dvec3(get(keys[i + 1]));
    if (how == KeyInterpolation::Linear) return p0 + (p1 - p0) * s;
    const auto tangent = [&](std::size_t k) {  // per frame
        const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, keys.size() - 1);
        return (glm::dvec3(get(keys[b])) - glm::dvec3(get(keys[a]))) /
               double(keys[b].frame - keys[a].frame);
    };
    const double dt = keys[i + 1].frame - keys[i].frame;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * dt * tangent(i) +
           (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * dt * tangent(i + 1);
}

// The camera moved to `k`: its window, projection and clipping planes keep their place relative
// to the eye, as the scene's own camera has them (the PRP is the eye in view coordinates).
void place_camera(Camera& cam, glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up, int frame) {
    const glm::dvec3 view = target - eye;
    if (!(glm::length(view) > 0.0) || parallel(view, up, kParallel))
        throw Error(
            fmt::format("animation: frame {}: the camera's up direction lies along its "
                        "view (target - eye)",
                        frame));
    const glm::dvec3 n = -view / glm::length(view);
    const glm::dvec3 u = glm::normalize(glm::cross(up, n));
    const glm::dvec3 v = glm::cross(n, u);
    const glm::dvec3 prp(cam.prp);
    cam.vrp = glm::vec3(eye - (prp.x * u + prp.y * v + prp.z * n));
    cam.vpn = glm::vec3(n);
    cam.vup = glm::vec3(up);
}

void turn_camera(Camera& cam, const Turntable& t, int frame, int frames) {
    // In double: the same camera for frame k however it is reached.
    const double angle = glm::radians(double(t.degrees) * frame / frames);
    const glm::dvec3 k = glm::normalize(glm::dvec3(t.axis));
    const auto turn = [&](glm::dvec3 x) { return rotated(x, k, angle); };
    const glm::dvec3 centre(t.center);
    cam.vrp = glm::vec3(centre + turn(glm::dvec3(cam.vrp) - centre));
    cam.vpn = glm::vec3(turn(glm::dvec3(cam.vpn)));
    cam.vup = glm::vec3(turn(glm::dvec3(cam.vup)));
}

// The world-space motion of a track at `frame`: translate * rotate * scale.
glm::dmat4 motion(const std::vector<TransformKey>& keys, int frame, KeyInterpolation how) {
    const auto [i, s] = locate(keys, frame);
    const glm::dvec3 t = along(keys, i, s, how, [](const TransformKey& k) { return k.translate; });
    const glm::dvec3 sc = along(keys, i, s, how, [](const TransformKey& k) { return k.scale; });
    const glm::dquat r =
        s == 0.0 ? glm::dquat(keys[i].rotate)
                 : glm::slerp(glm::dquat(keys[i].rotate), glm::dquat(keys[i + 1].rotate), s);
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), sc);
}

bool moves(const std::string& track, const std::string& object) {
    return object == track ||
           (object.size() > track.size() + 1 && object.compare(0, track.size(), track) == 0 &&
            object[track.size()] == '/');
}

}  // namespace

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
    if (const auto i = v.find("interpolation")) {
        const std::string& how = i->string();
        if (how == "smooth")
            a.interpolation = KeyInterpolation::Smooth;
        else if (how != "linear")
            i->fail(fmt::format("unknown interpolation {} (expected linear or smooth)",
                                scene_json::quote(how)));
    }
    if (const auto c = v.find("camera")) {
        if (a.orbit) c->fail("cannot be combined with \"orbit\": both move the camera");
        a.camera = read_keys<CameraKey>(*c, a.frames, read_camera_key);
    }
    if (const auto o = v.find("objects")) {
        if (!o->is_object())
            o->fail(fmt::format("expected an object of tracks by object name, got {}",
                                scene_json::type_name(o->json())));
        for (const auto& item : o->json().items()) {
            const std::string& name = item.key();
            const Value track = (*o)[name];
            if (name.empty()) track.fail("an object's name must not be empty");
            a.objects.push_back(
                {name, read_keys<TransformKey>(track, a.frames, read_transform_key)});
        }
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

std::string unmatched_track(const Scene& scene, const Animation& animation) {
    for (const ObjectTrack& t : animation.objects)
        if (std::none_of(scene.objects.begin(), scene.objects.end(),
                         [&](const Object& o) { return moves(t.object, o.name); }))
            return t.object;
    return "";
}

Scene scene_at_frame(const Scene& scene, const Animation& animation, int frame) {
    if (frame < 0 || frame >= animation.frames)
        throw Error(fmt::format("frame {} is outside the animation's frames 0..{}", frame,
                                animation.frames - 1));
    if (const std::string t = unmatched_track(scene, animation); !t.empty())
        throw Error(fmt::format("animation: the track {} moves no object of the scene",
                                scene_json::quote(t)));
    Scene s = scene;
    if (animation.orbit) turn_camera(s.camera, *animation.orbit, frame, animation.frames);
    if (!animation.camera.empty()) {
        const auto& keys = animation.camera;
        const auto [i, f] = locate(keys, frame);
        const KeyInterpolation how = animation.interpolation;
        place_camera(s.camera, along(keys, i, f, how, [](const CameraKey& k) { return k.eye; }),
                     along(keys, i, f, how, [](const CameraKey& k) { return k.target; }),
                     along(keys, i, f, how, [](const CameraKey& k) { return k.up; }), frame);
    }
    for (const ObjectTrack& t : animation.objects) {
        const glm::dmat4 m = motion(t.keys, frame, animation.interpolation);
        for (Object& o : s.objects)
            if (moves(t.object, o.name)) o.transform = glm::mat4(m * glm::dmat4(o.transform));
    }
    return s;
}

Animation model_turntable(const Scene& scene, int frames, const glm::vec3& up) {
    if (frames < 1)
        throw Error(fmt::format("a turntable needs at least one frame, not {}", frames));
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const Object& o : scene.objects)
        for (const glm::vec3& p : o.mesh->positions) {
            const glm::dvec3 q(o.transform * glm::vec4(p, 1.0f));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    const glm::dvec3 centre = scene.objects.empty() ? glm::dvec3(0.0) : 0.5 * (lo + hi);
    Animation a;
    a.frames = frames;
    std::vector<TransformKey> keys;
    for (int k = 0; k < frames; ++k) {
        // Turning about the centre c: p' = R (p - c) + c, so the key's translation is c - R c.
        const double angle = 2.0 * std::numbers::pi * k / frames;
        const glm::dquat r = glm::angleAxis(angle, glm::dvec3(up));
        TransformKey key;
        key.frame = k;
        key.rotate = glm::quat(r);
        key.translate = glm::vec3(centre - r * centre);
        keys.push_back(key);
    }
    // One track a model: a track moves the objects of its name and their parts ("NAME/part3"),
    // so the parts of one file share their model's track.
    for (const Object& o : scene.objects) {
        const std::string model = o.name.substr(0, o.name.find('/'));
        if (std::none_of(a.objects.begin(), a.objects.end(),
                         [&](const ObjectTrack& t) { return t.object == model; }))
            a.objects.push_back({model, keys});
    }
    return a;
}

}  // namespace tessera
