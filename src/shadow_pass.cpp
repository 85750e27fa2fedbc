// The shadow pass: one depth-only frame per map face, rendered by render_frame itself.
#include "shadow_pass.h"

#include <chrono>

#include "shadow_views.h"

namespace tessera {

namespace {

// The scene as one map face sees it: the casters, one plain material, no lights, fog, passes
// or rectangles, drawn as a depth-only frame (pipeline.h): tessera's own chunks, one sample a
// pixel, each chunk's depth check and its depths alone.
Scene depth_only_scene(const Scene& scene, const ShadowMap& map, const Camera& camera) {
    Scene s;
    s.width = s.height = map.size;
    s.camera = camera;
    s.materials = {Material{}};
    for (const Object& o : scene.objects) {
        if (!shadow_casts(scene, o)) continue;
        Object d = o;
        d.material = 0;
        s.objects.push_back(std::move(d));
    }
    s.options = scene.options;
    s.options.antialias = Antialias::None;
    s.options.cull = CullMode::None;
    s.options.organisation = Organisation::Tessera;
    s.options.shading = Shading::Flat;
    s.options.depth_func = DepthFunc::Less;
    s.options.arithmetic = Arithmetic::Float;  // (validation refuses shadows with fixed)
    s.options.counters = false;                // the pass's own totals are the always-on figures
    return s;
}

}  // namespace

bool has_shadows(const Scene& scene) {
    for (const Light& l : scene.lights)
        if (l.shadow && l.type != LightType::Ambient) return true;
    return false;
}

void render_shadow_maps(const Scene& scene, ShadowPass& pass, Stats& total) {
    const auto start = std::chrono::steady_clock::now();
    if (!pass.memory) pass.memory = make_frame_memory();
    pass.maps.maps.clear();
    pass.maps.counters = scene.options.counters ? &pass.counters : nullptr;
    const ShadowBounds casters = shadow_caster_bounds(scene);
    for (const Light& light : scene.lights) {
        if (!light.shadow || light.type == LightType::Ambient) continue;
        ShadowViews views = shadow_views(light, casters);
        ShadowMap& map = views.map;
        for (std::size_t i = 0; i < map.faces.size(); ++i) {
            ShadowFace& face = map.faces[i];
            const Scene s = depth_only_scene(scene, map, views.cameras[i]);
            const Stats st = render_frame(s, RenderOutputs{}, *pass.memory, pass.image, nullptr,
                                          FrameKind::DepthOnly);
            face.depth.assign(pass.image.depth.begin(), pass.image.depth.end());
            ++total.shadow_maps;
            total.shadow_pixels_rasterized += st.pixels_rasterized;
            total.shadow_pixels_depth_passed += st.pixels_depth_passed;
            total.shadow_map_bytes += face.depth.size() * sizeof(float);
        }
        pass.maps.maps.push_back(std::move(map));
    }
    total.shadow_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void add_shadow_lookups(ShadowPass& pass, Stats& total) {
    for (ShadowCounters& c : pass.counters) {
        total.shadow_lookups += c.lookups;
        total.shadow_texel_reads += c.texel_reads;
        c = ShadowCounters{};
    }
}

}  // namespace tessera
