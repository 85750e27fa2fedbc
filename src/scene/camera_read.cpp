// Scene input, the camera: section 3.4's view reference coordinates given directly, or the
// look-at form (eye, target, up, fovy, near, far) made into them by look_at().
#include "scene/camera_read.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "scene/scene_keys.h"
#include "scene/unit_vector.h"

namespace tessera {
namespace {

namespace keys = scene_keys;
using scene_json::enum_or;
using scene_json::Value;

// Lengths and cross products of finite float vectors, in double: |[1e20, 0, 0]|^2 overflows
// float, and with it every test of a direction made in float.
double length(glm::vec3 v) { return glm::length(glm::dvec3(v)); }

std::optional<Projection> parse_projection(std::string_view s) {
    if (s == "perspective") return Projection::Perspective;
    if (s == "parallel") return Projection::Parallel;
    return std::nullopt;
}

Camera read_look_at(const Value& v, float aspect) {
    v.expect_object(keys::kLookAt);
    const glm::vec3 eye = v["eye"].vec3();
    const glm::vec3 target = v["target"].vec3();
    if (target == eye) v["target"].fail("must differ from eye");
    // target - eye in double: two finite floats can be further apart than float reaches.
    const glm::dvec3 dir = glm::dvec3(target) - glm::dvec3(eye);
    const glm::vec3 forward(dir / glm::length(dir));
    glm::vec3 up(0, 1, 0);
    if (const auto u = v.find("up")) {
        up = u->vec3();
        if (parallel(glm::dvec3(up), glm::dvec3(forward), 1e-6))
            u->fail("must not be zero or parallel to the viewing direction");
    } else if (parallel(glm::dvec3(up), glm::dvec3(forward), 1e-6)) {
        v.fail("the default up [0, 1, 0] is parallel to the viewing direction: give \"up\"");
    }
    const float fovy = scene_json::number_or(v, "fovy", 45.0f);
    if (!(fovy > 0.0f && fovy < 180.0f))
        v["fovy"].fail(fmt::format("must lie between 0 and 180 degrees, got {}", fovy));
    const float near_d = scene_json::positive_or(v, "near", 0.1f);
    // The view plane lies one unit from the eye (look_at()), the front plane at n = 1 - near:
    // below kMinNear single precision cannot tell the two apart.
    if (near_d < keys::kMinNear)
        v["near"].fail(
            fmt::format("must be at least {} (the front plane lies at 1 - near in "
                        "single precision); got {}",
                        keys::kMinNear, near_d));
    const float far_d = scene_json::number_or(v, "far", 100.0f);
    if (!(far_d > near_d))
        (v.has("far") ? v["far"] : v)
            .fail(fmt::format("far ({}) must be greater than near ({})", far_d, near_d));
    if (!(1.0f - far_d < 1.0f - near_d))
        v["far"].fail(
            fmt::format("far ({}) and near ({}) are the same plane in single "
                        "precision (1 - far = 1 - near)",
                        far_d, near_d));
    return look_at(eye, target, up, fovy, aspect, near_d, far_d);
}

}  // namespace

Camera read_camera(const Value& root, float aspect) {
    const auto c = root.find("camera");
    if (!c) return look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, aspect, 0.1f, 100.0f);
    if (c->is_object() && c->has("look_at")) {
        for (const auto& item : c->json().items())
            if (std::find(keys::kVrcCamera.begin(), keys::kVrcCamera.end(), item.key()) !=
                keys::kVrcCamera.end())
                c->fail(
                    fmt::format("mixes the look_at form with the VRC form's key {}: use "
                                "one or the other",
                                scene_json::quote(item.key())));
        c->expect_object(keys::kLookAtCamera);
        return read_look_at((*c)["look_at"], aspect);
    }
    c->expect_object(keys::kVrcCamera);
    Camera cam;
    if (const auto v = c->find("vrp")) cam.vrp = v->vec3();
    if (const auto v = c->find("vpn")) cam.vpn = v->vec3();
    if (const auto v = c->find("vup")) cam.vup = v->vec3();
    if (const auto v = c->find("prp")) cam.prp = v->vec3();
    if (const auto v = c->find("window")) {
        float w[4];
        v->numbers(w, 4);
        if (!(w[0] < w[1] && w[2] < w[3]))
            v->fail("expected [umin, umax, vmin, vmax] with umin < umax and vmin < vmax");
        cam.umin = w[0], cam.umax = w[1], cam.vmin = w[2], cam.vmax = w[3];
    }
    cam.front = scene_json::number_or(*c, "front", cam.front);
    cam.back = scene_json::number_or(*c, "back", cam.back);
    enum_or(*c, "projection", parse_projection, cam.projection, "perspective or parallel");
    // The checks validate() makes too, here with the key at fault.
    const auto at = [&](std::string_view key) { return c->has(key) ? (*c)[key] : *c; };
    if (!(length(cam.vpn) > 0.0)) at("vpn").fail("must not be the zero vector");
    if (parallel(glm::dvec3(cam.vup), glm::dvec3(cam.vpn), 1e-12)) {
        if (!c->has("vup"))
            at("vpn").fail("is parallel to the default vup [0, 1, 0]: give \"vup\"");
        at("vup").fail("must not be zero or parallel to vpn");
    }
    if (!(cam.front > cam.back))
        at("back").fail(fmt::format("back ({}) must lie behind front ({})", cam.back, cam.front));
    if (cam.projection == Projection::Perspective && !(cam.prp.z > cam.front))
        at("prp").fail(
            fmt::format("prp.n ({}) must lie in front of the front plane ({}) for "
                        "perspective",
                        cam.prp.z, cam.front));
    if (cam.projection == Projection::Parallel && cam.prp.z == 0.0f)
        at("prp").fail("prp.n must not be 0 (on the view plane) for parallel projection");
    return cam;
}

}  // namespace tessera
