// Scene input, stencil state and passes: JSON -> Stencil, Pass (docs/scene-format.md).
#include "scene/stencil_read.h"

#include <fmt/format.h>

#include "scene/scene_keys.h"
#include "scene/scene_mesh.h"

namespace tessera {
namespace {

using scene_json::Value;

constexpr std::string_view kFuncs =
    "never, less, lequal, greater, gequal, equal, notequal or always";
constexpr std::string_view kOps = "keep, zero, replace, incr, incr_wrap, decr, decr_wrap or invert";

}  // namespace

Stencil read_stencil(const Value& v) {
    v.expect_object(scene_keys::kStencil);
    Stencil s;
    scene_json::enum_or(v, "func", parse_stencil_func, s.func, kFuncs);
    const auto byte = [&](std::string_view key, std::uint8_t fallback) {
        return static_cast<std::uint8_t>(scene_json::integer_or(v, key, 0, 255, fallback));
    };
    s.ref = byte("ref", s.ref);
    s.read_mask = byte("read_mask", s.read_mask);
    s.write_mask = byte("write_mask", s.write_mask);
    scene_json::enum_or(v, "fail", parse_stencil_op, s.fail, kOps);
    scene_json::enum_or(v, "depth_fail", parse_stencil_op, s.depth_fail, kOps);
    scene_json::enum_or(v, "pass", parse_stencil_op, s.pass, kOps);
    return s;
}

LineStipple read_line_stipple(const Value& v) {
    v.expect_object(scene_keys::kLineStipple);
    LineStipple s;
    s.factor = scene_json::integer_or(v, "factor", 1, 256, s.factor);
    s.pattern =
        static_cast<std::uint16_t>(scene_json::integer_or(v, "pattern", 0, 0xffff, s.pattern));
    return s;
}

Pass read_pass(const Value& v) {
    v.expect_object(scene_keys::kPass);
    Pass p;
    if (const auto list = v.find("objects"))
        for (std::size_t i = 0; i < list->array_size(); ++i)
            p.objects.push_back(list->at(i).string());
    if (const auto t = v.find("transforms")) p.transform = read_transforms(*t);
    p.colour_write = scene_json::boolean_or(v, "colour_write", p.colour_write);
    p.depth_write = scene_json::boolean_or(v, "depth_write", p.depth_write);
    if (v.has("depth_func")) {
        DepthFunc f = DepthFunc::Less;
        scene_json::enum_or(v, "depth_func", parse_depth_func, f, kFuncs);
        p.depth_func = f;
    }
    if (const auto s = v.find("stencil")) p.stencil = read_stencil(*s);
    p.clear_depth = scene_json::boolean_or(v, "clear_depth", p.clear_depth);
    return p;
}

}  // namespace tessera
