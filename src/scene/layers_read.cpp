// Scene input, image layers: JSON "layers" and "layer_reuse" -> Layer and LayerReuse.
#include "scene/layers_read.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/scene_keys.h"
#include "tessera/error.h"

namespace tessera {

std::vector<Layer> read_layers(const scene_json::Value& v) {
    std::vector<Layer> layers;
    for (std::size_t i = 0; i < v.array_size(); ++i) {
        const scene_json::Value e = v.at(i);
        e.expect_object(scene_keys::kLayer);
        Layer l;
        l.name = e["name"].string();
        if (l.name.empty()) e["name"].fail("must not be empty");
        for (const Layer& other : layers)
            if (other.name == l.name)
                e["name"].fail(fmt::format("layer {} is named twice", scene_json::quote(l.name)));
        l.priority = scene_json::integer_or(e, "priority", -1000000, 1000000, 0);
        l.depth = scene_json::boolean_or(e, "depth", false);
        if (const auto w = e.find("warp")) {
            float m[6];
            w->numbers(m, 6);
            for (int k = 0; k < 6; ++k) l.warp.m[k] = m[k];
            const double det = l.warp.m[0] * l.warp.m[4] - l.warp.m[1] * l.warp.m[3];
            if (!(std::abs(det) > 1e-12)) w->fail("is singular (a x e - b x d = 0): no inverse");
        }
        if (const auto u = e.find("update")) {
            if (u->string() == "auto")
                l.update = LayerUpdate::Auto;
            else if (u->string() == "always")
                l.update = LayerUpdate::Always;
            else
                u->fail(fmt::format("unknown value {} (expected auto or always)",
                                    scene_json::quote(u->string())));
        }
        if (const auto t = e.find("threshold")) {
            l.threshold = t->number();
            if (!(*l.threshold >= 0.0f))
                t->fail(fmt::format("must be 0 or more pixels, got {}", *l.threshold));
        }
        layers.push_back(std::move(l));
    }
    if (std::none_of(layers.begin(), layers.end(),
                     [](const Layer& l) { return l.name == "default"; })) {
        Layer fallback;
        fallback.name = "default";
        layers.push_back(std::move(fallback));
    }
    return layers;
}

void drop_unused_default_layer(std::vector<Layer>& layers, std::span<const Object> objects) {
    if (layers.empty() || layers.back().name != "default") return;
    const auto last = static_cast<std::uint32_t>(layers.size() - 1);
    if (std::none_of(objects.begin(), objects.end(),
                     [&](const Object& o) { return o.layer == last; }))
        layers.pop_back();
}

void check_layer_scene(const scene_json::Value& key, const Scene& scene) {
    if (!scene.passes.empty() || !scene.rects.empty())
        key.fail("cannot be combined with \"passes\" or \"rects\"");
    if (scene.options.arithmetic == Arithmetic::Fixed) key.fail("need options.arithmetic float");
    if (scene.options.organisation != Organisation::Tessera)
        key.fail("need options.organisation tessera");
}

LayerReuse read_layer_reuse(const scene_json::Value& v) {
    v.expect_object(scene_keys::kLayerReuse);
    LayerReuse r;
    r.enabled = scene_json::boolean_or(v, "enabled", true);
    r.threshold = scene_json::number_or(v, "threshold", r.threshold);
    if (!(r.threshold >= 0.0f))
        v["threshold"].fail(fmt::format("must be 0 or more pixels, got {}", r.threshold));
    r.budget = scene_json::integer_or(v, "budget", 0, 1 << 20, 0);
    r.margin = scene_json::integer_or(v, "margin", 0, 4096, 0);
    return r;
}

std::uint32_t layer_index(const std::vector<Layer>& layers, const scene_json::Value* key) {
    const std::string name = key ? key->string() : "default";
    for (std::size_t i = 0; i < layers.size(); ++i)
        if (layers[i].name == name) return static_cast<std::uint32_t>(i);
    // read_layers always adds "default", so only a named layer can be missing.
    if (!key) throw Error("layers: no layer \"default\"");
    key->fail(fmt::format("no layer named {} in \"layers\"", scene_json::quote(name)));
}

}  // namespace tessera
