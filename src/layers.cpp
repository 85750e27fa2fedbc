// Image layers (section 1.2.1), orchestrated: the reuse test per layer, the chosen layers
// rendered by the pipeline, the compositor over them all.
#include "layers.h"

#include <fmt/format.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "compositor/compositor.h"
#include "compositor/layer_reuse.h"
#include "tessera/error.h"

namespace tessera {
namespace {

// The layers back to front: by priority, equal priorities in the order the scene lists them.
std::vector<std::uint32_t> back_to_front(const Scene& scene) {
    std::vector<std::uint32_t> order(scene.layers.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return scene.layers[a].priority < scene.layers[b].priority;
    });
    return order;
}

// The scene of one layer alone: its objects; the back layer over the scene's background, the
// others over a transparent one, so that one layer in place is the plain render bit for bit.
Scene layer_scene(const Scene& scene, std::uint32_t layer, bool back, int margin) {
    Scene s;
    s.width = scene.width + 2 * margin;
    s.height = scene.height + 2 * margin;
    s.background = scene.background;
    s.transparent_background = !back;
    s.camera = scene.camera;
    if (margin > 0) {
        // The window spans the frame's pixels; widened by as many pixels' worth each side.
        Camera& c = s.camera;
        const float du =
            (c.umax - c.umin) / static_cast<float>(scene.width) * static_cast<float>(margin);
        const float dv =
            (c.vmax - c.vmin) / static_cast<float>(scene.height) * static_cast<float>(margin);
        c.umin -= du, c.umax += du, c.vmin -= dv, c.vmax += dv;
    }
    s.lights = scene.lights;
    s.materials = scene.materials;
    s.options = scene.options;
    s.fog = scene.fog;
    for (const Object& o : scene.objects)
        if (o.layer == layer) s.objects.push_back(o);
    return s;
}

// The layers' chunk figures summed chunk by chunk (peaks by max): what the frame's chunks cost
// over all the layers rendered in it.
void add_chunk_figures(std::vector<ChunkFigures>& sum, const std::vector<ChunkFigures>& layer) {
    if (sum.empty()) {
        sum = layer;
        return;
    }
    if (sum.size() != layer.size()) return;
    for (std::size_t c = 0; c < sum.size(); ++c) {
        ChunkFigures& a = sum[c];
        const ChunkFigures& b = layer[c];
        a.entries += b.entries, a.box_pixels += b.box_pixels, a.rasterized += b.rasterized;
        a.shaded += b.shaded, a.fragments += b.fragments;
        a.peak_fragments = std::max(a.peak_fragments, b.peak_fragments);
        a.texels += b.texels, a.distinct_texels += b.distinct_texels;
        a.distinct_lines += b.distinct_lines, a.cache_hits += b.cache_hits;
        a.cache_misses += b.cache_misses, a.lines_shared_left += b.lines_shared_left;
        a.lines_shared_up += b.lines_shared_up, a.shared_cache_hits += b.shared_cache_hits;
        a.shared_cache_misses += b.shared_cache_misses, a.texture_bytes += b.texture_bytes;
        a.ms += b.ms;
    }
}

}  // namespace

void validate_layers(const Scene& scene, const RenderOutputs& outputs, const std::string& where) {
    const auto fail = [&](const std::string& what) {
        throw Error(fmt::format("{}: layers: {}", where, what));
    };
    if (outputs.any()) fail("only the colour output is composited (no depth, ids or normals)");
    if (!scene.passes.empty() || !scene.rects.empty())
        fail("cannot be combined with passes or rects");
    // A layer is its own frame of its own objects: with more than one, a layer's shadow maps
    // would hold no other layer's casters.
    for (std::size_t i = 0; i < scene.lights.size() && scene.layers.size() > 1; ++i)
        if (scene.lights[i].shadow)
            fail(
                fmt::format("cannot be combined with shadows (lights[{}].shadow: a layer's maps "
                            "would see only its own objects)",
                            i));
    if (scene.options.arithmetic == Arithmetic::Fixed) fail("need arithmetic float");
    if (scene.options.organisation != Organisation::Tessera) fail("need organisation tessera");
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].layer >= scene.layers.size())
            throw Error(fmt::format("{}: objects[{}]: layer {} out of range ({} layers)", where, i,
                                    scene.objects[i].layer, scene.layers.size()));
    for (std::size_t i = 0; i < scene.layers.size(); ++i) {
        const Layer& l = scene.layers[i];
        const std::string at = fmt::format("{}: layers[{}]", where, i);
        for (double v : l.warp.m)
            if (!std::isfinite(v)) throw Error(at + ": warp has a number that is not finite");
        try {
            inverse(l.warp);
        } catch (const Error& e) {
            throw Error(fmt::format("{}: {}", at, e.what()));
        }
        if (l.threshold && !(*l.threshold >= 0.0f))
            throw Error(fmt::format("{}: threshold must be 0 or more, got {}", at, *l.threshold));
    }
    const LayerReuse& r = scene.layer_reuse;
    if (!(r.threshold >= 0.0f) || r.budget < 0 || r.margin < 0 || r.margin > kMaxLayerMargin)
        throw Error(
            fmt::format("{}: layer_reuse: threshold and budget must be 0 or more, margin 0..{}",
                        where, kMaxLayerMargin));
    if (r.enabled && r.margin > 0 &&
        std::max(scene.width, scene.height) + 2 * r.margin > kMaxViewport)
        throw Error(fmt::format("{}: layer_reuse: margin {} makes the layers larger than {} pixels",
                                where, r.margin, kMaxViewport));
}

Stats render_layers(const Scene& scene, FrameMemory& memory, LayerMemory& mem, FrameBuffer& fb) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> names;
    for (const Layer& l : scene.layers) names.push_back(l.name);
    const int margin = scene.layer_reuse.enabled ? scene.layer_reuse.margin : 0;
    if (names != mem.names || mem.width != scene.width || mem.height != scene.height ||
        mem.margin != margin) {
        mem.reset();
        mem.names = names;
        mem.width = scene.width;
        mem.height = scene.height;
        mem.margin = margin;
    }
    mem.kept.resize(scene.layers.size());
    const std::vector<std::uint32_t> order = back_to_front(scene);
    const LayerReuse& reuse = scene.layer_reuse;

    // The reuse test: each layer's bounding points now against those of its last rendering.
    std::vector<std::vector<glm::dvec2>> points(scene.layers.size());
    std::vector<WarpFit> fits(scene.layers.size());
    std::vector<LayerCheck> checks(scene.layers.size());
    for (std::uint32_t i = 0; i < scene.layers.size(); ++i) {
        const Layer& l = scene.layers[i];
        const bool projected = layer_bounding_points(scene, i, points[i]);
        LayerCheck& c = checks[i];
        c.priority = l.priority;
        c.unrendered = !reuse.enabled || !mem.kept[i].valid;
        if (c.unrendered) continue;
        fits[i] = projected ? fit_affine(mem.kept[i].points, points[i])
                            : WarpFit{Affine2{}, std::numeric_limits<double>::infinity()};
        c.error = l.update == LayerUpdate::Always ? std::numeric_limits<double>::infinity()
                                                  : fits[i].error;
        c.wants = c.error > l.threshold.value_or(reuse.threshold);
    }
    const std::vector<bool> render = plan_updates(checks, reuse.budget);

    Stats total;
    std::vector<LayerFigures> figures(scene.layers.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t i = order[k];
        if (!render[i]) continue;
        LayerMemory::Kept& kept = mem.kept[i];
        const Stats s = render_frame(layer_scene(scene, i, k == 0, margin), RenderOutputs{}, memory,
                                     kept.image);
        const int threads = total.threads;
        total += s;
        total.threads = std::max(threads, s.threads);
        // Without a margin every layer has the frame's chunks: the maps show their sum.
        if (margin == 0) add_chunk_figures(total.chunk_figures, s.chunk_figures);
        figures[i].rendered = true;
        figures[i].pixels_shaded = s.pixels_shaded;
        figures[i].fragments_shaded = s.fragments_shaded;
        kept.points = points[i];
        kept.valid = true;
        fits[i] = WarpFit{};  // rendered now: in place
        ++total.layers_rendered;
    }

    const auto composite_start = std::chrono::steady_clock::now();
    std::vector<LayerImage> images;
    for (const std::uint32_t i : order) {
        const Layer& l = scene.layers[i];
        const FrameBuffer& image = mem.kept[i].image;
        LayerImage li;
        li.width = image.width;
        li.height = image.height;
        li.rgba = image.rgba.data();
        li.depth = image.depth.data();
        li.by_depth = l.depth;
        // The old rendering carried to where its content is now, then the layer's own warp.
        li.warp = fits[i].warp.identity() ? l.warp : compose(l.warp, fits[i].warp);
        if (margin > 0) {
            Affine2 into_frame;  // the image's pixel (margin, margin) is the frame's (0, 0)
            into_frame.m[2] = into_frame.m[5] = -margin;
            li.warp = compose(li.warp, into_frame);
        }
        images.push_back(li);
    }
    fb.width = scene.width;
    fb.height = scene.height;
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * scene.height;
    fb.rgba.resize(pixels * 4);
    // The composited frame has colour only: a depth of its own is not made (validate_layers).
    fb.depth.assign(pixels, 1.0f);
    const int threads = scene.options.threads > 0 ? scene.options.threads
                                                  : std::max(1, tbb::info::default_concurrency());
    tbb::task_arena arena(threads);
    const CompositorCounters cc = arena.execute([&] {
        return composite_layers(images, scene.background, scene.width, scene.height,
                                scene.options.chunk_size, fb.rgba.data());
    });
    const auto end = std::chrono::steady_clock::now();
    total.layers = scene.layers.size();
    total.compositor_taps = cc.taps;
    total.layers_reused = total.layers - total.layers_rendered;
    total.compositor_pixels = cc.pixels;
    total.compositor_samples = cc.samples;
    total.compositor_layer_pixels = cc.covered;
    total.compositor_texels_read = cc.texels_read;
    total.compositor_depth_lookups = cc.depth_lookups;
    total.compositor_depth_reads = cc.depth_reads;
    total.compositor_texels_scanned = cc.texels_scanned;
    total.layer_image_bytes = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t i = order[k];
        const Layer& l = scene.layers[i];
        const LayerCounters& c = cc.layers[k];
        const FrameBuffer& image = mem.kept[i].image;
        LayerFigures& f = figures[i];
        f.name = l.name;
        f.priority = l.priority;
        f.depth = l.depth;
        f.samples = c.samples;
        f.covered = c.covered;
        f.taps = c.taps;
        f.texels_read = c.texels_read;
        f.depth_reads = c.depth_reads;
        f.image_bytes = image.rgba.size() + image.depth.size() * sizeof(float);
        f.footprint_bytes = c.footprint_texels * 4;
        total.layer_image_bytes += f.image_bytes;
    }
    total.layer_figures = std::move(figures);
    total.compositor_ms = std::chrono::duration<double, std::milli>(end - composite_start).count();
    total.frame_ms = std::chrono::duration<double, std::milli>(end - start).count();
    total.threads = threads;
    total.options = scene.options;
    return total;
}

}  // namespace tessera
