// The per-frame values the stages read, built from the Scene once per frame.
#include "frame_params.h"

#include <algorithm>
#include <cmath>

namespace tessera {

LightSource light_source(const Light& l) {
    LightSource s;
    s.directional = l.type == LightType::Directional;
    s.colour = l.colour;
    s.specular = l.specular;
    s.ambient = l.ambient;
    s.position = l.position;
    s.direction = s.directional ? glm::normalize(l.direction) : l.direction;
    s.attenuation = l.attenuation;
    if (l.type == LightType::Spot) {
        s.spot = true;
        s.direction = glm::normalize(l.direction);
        s.spot_cos_cutoff = std::cos(glm::radians(l.spot_cutoff));
        s.spot_exponent = l.spot_exponent;
    }
    return s;
}

LightingEnvironment lighting_environment(const Scene& scene) {
    LightingEnvironment env;
    int shadows = 0;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Ambient)
            env.ambient += l.colour;
        else
            env.lights.push_back(light_source(l));
        // Maps are made in the order of the lights that cast shadows (shadow_pass.cpp).
        if (l.shadow && l.type != LightType::Ambient) env.lights.back().shadow = shadows++;
    }
    env.eye_at_infinity = scene.camera.projection == Projection::Parallel;
    env.eye = eye_position(scene.camera);
    env.profile = scene.options.profile;
    return env;
}

LightingMaterial lighting_material(const Material& m) {
    LightingMaterial l;
    l.model = m.model;
    l.ka = m.ka;
    l.kd = m.kd;
    l.ks = m.ks;
    l.n = m.n;
    l.od = m.od;
    l.os = m.os;
    l.alpha = m.alpha;
    l.roughness = m.roughness;
    l.ior = m.ior;
    l.smoothness = m.smoothness;
    l.metalness = m.metalness;
    l.transparency = m.transparency;
    l.emission = m.emission;
    return l;
}

namespace {

// The pass's write masks, depth function and stencil (or the material's stencil).
DrawState draw_state(const Scene& scene, const Material& m, int pass) {
    DrawState d;
    d.depth_func = scene.options.depth_func;
    std::optional<Stencil> stencil = m.stencil;
    if (!scene.passes.empty()) {
        const Pass& p = scene.passes[static_cast<std::size_t>(pass)];
        d.pass = static_cast<std::uint16_t>(pass);
        d.depth_func = p.depth_func.value_or(d.depth_func);
        d.depth_write = p.depth_write;
        d.colour_write = p.colour_write;
        if (p.stencil) stencil = p.stencil;
    }
    d.stencil_test = stencil.has_value();
    if (stencil) d.stencil = *stencil;
    if (m.line_stipple) {
        d.stipple_factor = m.line_stipple->factor;
        d.stipple_pattern = m.line_stipple->pattern;
    }
    return d;
}

}  // namespace

bool needs_stencil_stage(const Scene& scene) {
    if (!scene.passes.empty()) return true;
    for (const Material& m : scene.materials)
        if (m.stencil || m.line_stipple) return true;
    return false;
}

void raster_materials(const Scene& scene, const std::vector<int>& material_pass,
                      std::vector<RasterMaterial>& out) {
    out.resize(scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        RasterMaterial& r = out[i];
        const bool textured = m.texture && m.sampler.mode != TextureMode::Off;
        r.texture = textured ? m.texture.get() : nullptr;
        r.sampler = m.sampler;
        r.texture_size = textured ? glm::vec2(static_cast<float>(m.texture->width()),
                                              static_cast<float>(m.texture->height()))
                                  : glm::vec2(0.0f);
        r.lighting = lighting_material(m);
        r.line_width = m.line_width;
        r.point_size = m.point_size;
        r.point_smooth = m.point_smooth;
        r.state = draw_state(scene, m, material_pass[i]);
        r.environment = m.environment.get();
    }
}

RasterParams raster_params(const Scene& scene) {
    const Options& opt = scene.options;
    const SamplePattern& pattern = sample_pattern(opt.antialias);
    RasterParams p;
    p.grid = ChunkGrid(opt.chunk_size, scene.width, scene.height, pattern.margin);
    p.depth_func = opt.depth_func;
    p.depth_clip = opt.clip == ClipMode::Scissor;
    p.pattern = &pattern;
    // Premultiplied: a transparent clear is no colour at all.
    p.background =
        scene.transparent_background ? glm::vec4(0.0f) : glm::vec4(scene.background, 1.0f);
    p.any_texture = std::any_of(
        scene.materials.begin(), scene.materials.end(),
        [](const Material& m) { return m.texture && m.sampler.mode != TextureMode::Off; });
    p.fragment_capacity = kFragmentPoolPerPixel * opt.chunk_size * opt.chunk_size;
    p.count_work = opt.counters;
    p.stencil = needs_stencil_stage(scene);
    p.pass_clears_depth.assign(std::max<std::size_t>(1, scene.passes.size()), 0);
    for (std::size_t i = 0; i < scene.passes.size(); ++i)
        p.pass_clears_depth[i] = scene.passes[i].clear_depth;
    p.fixed = opt.arithmetic == Arithmetic::Fixed;
    p.cache_size = opt.cache_size;
    p.cache_line = opt.cache_line;
    p.cache_ways = opt.cache_ways;
    return p;
}

OutputTarget output_view(const Scene& scene, const ViewTransform& view) {
    // Window (x, y, depth) -> the canonical volume (viewport.cpp's mapping undone: depth is the
    // negated canonical z) -> VRC by the normalization's inverse, in double so that the inverse
    // adds no error of its own to the float depth.
    glm::dmat4 window_to_canonical(1.0);
    window_to_canonical[0][0] = 2.0 / scene.width;
    window_to_canonical[3][0] = -1.0;
    window_to_canonical[1][1] = -2.0 / scene.height;
    window_to_canonical[3][1] = 1.0;
    window_to_canonical[2][2] = -1.0;
    OutputTarget t{};
    t.window_to_vrc = glm::inverse(glm::dmat4(view.normalization)) * window_to_canonical;
    t.prp_n = scene.camera.prp.z;
    t.width = scene.width;
    t.height = scene.height;
    t.prp = glm::dvec3(scene.camera.prp);
    return t;
}

FogParams fog_params(const Fog& fog, const OutputTarget& view, const Camera& camera) {
    FogParams f;
    f.fog = fog;
    f.window_to_vrc = view.window_to_vrc;
    f.eye = view.prp;
    // VRC -> world: view_orientation's rotation transposed (its rows u, v, n become columns), then
    // the VRP back; in double from the basis itself rather than a float matrix's inverse.
    const ViewBasis b = view_basis(camera);
    glm::dmat4 vrc_to_world(1.0);
    vrc_to_world[0] = glm::dvec4(glm::dvec3(b.u), 0.0);
    vrc_to_world[1] = glm::dvec4(glm::dvec3(b.v), 0.0);
    vrc_to_world[2] = glm::dvec4(glm::dvec3(b.n), 0.0);
    vrc_to_world[3] = glm::dvec4(glm::dvec3(camera.vrp), 1.0);
    f.window_to_world = vrc_to_world * view.window_to_vrc;
    f.prp_world = glm::dvec3(vrc_to_world * glm::dvec4(view.prp, 1.0));
    f.up = glm::normalize(glm::dvec3(fog.up));
    f.parallel = camera.projection == Projection::Parallel;
    f.vpn = glm::dvec3(b.n);
    // The direction of projection (window centre - PRP, section 3.5.1), scaled to vpn . back = 1.
    const glm::dvec3 centre(0.5 * (double(camera.umin) + camera.umax),
                            0.5 * (double(camera.vmin) + camera.vmax), 0.0);
    const glm::dvec3 dop = glm::dmat3(vrc_to_world) * (centre - view.prp);
    f.back = dop / glm::dot(f.vpn, dop);
    return f;
}

}  // namespace tessera
