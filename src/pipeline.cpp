// The pipeline of figure 2.1, top to bottom. Geometry (chapter 3) runs per object, setup and
// binning (section 4.1) per slice of the frame's triangles, rasterization (chapter 4) per chunk;
// each unit of work reads shared inputs and writes only its own outputs, so any thread may run it
// and the image is the same for every thread count. This file only orders, threads and times
// the stages; their arithmetic is in the stages' own files.
#include "pipeline.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/frame_array.h"
#include "core/stream_store.h"
#include "core/timer.h"
#include "frame_params.h"
#include "geometry/clip.h"
#include "geometry/lighting.h"
#include "geometry/line_clip.h"
#include "geometry/modeling.h"
#include "geometry/point_clip.h"
#include "geometry/trivial_reject.h"
#include "geometry/types.h"
#include "geometry/viewing.h"
#include "geometry/viewport.h"
#include "model/texture_trace.h"
#include "model/work_counts.h"
#include "organisation/organisation.h"
#include "passes.h"
#include "raster/bin.h"
#include "raster/chunk.h"
#include "raster/environment_map.h"
#include "raster/framebuffer.h"
#include "raster/line_setup.h"
#include "raster/pixel_lighting.h"
#include "raster/point_setup.h"
#include "raster/setup.h"
#include "shadow_pass.h"
#include "tessera/error.h"

namespace tessera {

// Per-worker scratch of the geometry half, sized by the largest object seen so far.
struct GeometryScratch {
    explicit GeometryScratch(FrameHeap* heap)
        : world(heap),
          codes(FrameAllocator<std::uint8_t>(heap)),
          used(FrameAllocator<std::uint8_t>(heap)),
          classes(FrameAllocator<TriangleClass>(heap)),
          clip(FrameAllocator<glm::vec4>(heap)),
          lit(FrameAllocator<glm::vec4>(heap)),
          face_lit(FrameAllocator<glm::vec4>(heap)),
          lines(FrameAllocator<IndexLine>(heap)),
          points(FrameAllocator<IndexPoint>(heap)) {}
    WorldMesh world;
    FrameVector<std::uint8_t> codes, used;
    FrameVector<TriangleClass> classes;
    FrameVector<glm::vec4> clip;
    FrameVector<glm::vec4> lit;
    FrameVector<glm::vec4> face_lit;
    FrameVector<IndexLine> lines;  // after clipping
    FrameVector<IndexPoint> points;
};

struct FrameMemory {
    // First, so that it goes last: the storage of the containers below.
    FrameHeap heap;
    // Never shrunk (their storage is the heap's and would not be reused): the frame uses the first
    // scene.objects.size() of `objects` and the first slices of `slices`.
    std::vector<GeometryOutput> objects;      // one per scene object
    std::vector<std::size_t> first_triangle;  // prefix sums of objects' triangle counts
    FrameArray<Primitive> primitives;         // frame-wide; the depth chunk's IDs index it
    // Per-pixel lighting beside the primitives, indexed like them; sized only in frames that
    // have Phong (lit_planes) or Fast Phong (both) primitives, so Gouraud frames pay nothing.
    FrameArray<LitPlanes> lit_planes;
    FrameArray<FastPhongTerms> fast_terms;
    // What each primitive stands for in the scene, indexed like them; sized only in frames that
    // ask for outputs besides colour.
    FrameArray<PrimitiveSource> sources;
    // Beside the primitives in frames with stippled lines.
    FrameArray<LineStippleStart> stipple_starts;
    std::vector<SpecularTable> specular_tables;  // by material; filled for Fast Phong materials
    std::vector<SliceBins> slices;               // bins, one set per slice of primitives
    std::vector<RasterMaterial> materials;       // the scene's, in the stages' form
    LightingEnvironment lighting;
    tbb::enumerable_thread_specific<GeometryScratch> geometry_scratch{
        [this] { return GeometryScratch(&heap); }};
    tbb::enumerable_thread_specific<ChunkScratch> chunk_scratch{
        [this] { return ChunkScratch(&heap); }};
    tbb::enumerable_thread_specific<Stats> stats;
    std::unique_ptr<tbb::task_arena> arena;
    int arena_threads = -1;
    // The instrumented model's, only with counters: figures and texture lines by chunk.
    std::vector<ChunkFigures> figures;
    std::vector<std::vector<std::uint64_t>> chunk_lines;
    std::vector<std::vector<std::uint64_t>> chunk_reads;
    ShadowPass shadow;  // the maps of the frame's shadowing lights, and the pass's own memory
};

void FrameMemoryDeleter::operator()(FrameMemory* m) const { delete m; }
namespace {

int hardware_threads() { return std::max(1, tbb::info::default_concurrency()); }

}  // namespace

FrameMemoryPtr make_frame_memory() {
    FrameMemoryPtr m(new FrameMemory);
    // The workers start now, while the caller goes on (loading its scene, say), not in the first
    // frame: an empty task asks the scheduler for them without waiting.
    m->arena_threads = hardware_threads();
    m->arena = std::make_unique<tbb::task_arena>(m->arena_threads);
    m->arena->enqueue([] {});
    return m;
}

namespace {

// What every object's geometry needs from the frame.
struct GeometryParams {
    ViewTransform view;
    const LightingEnvironment* lighting;
    std::span<const RasterMaterial> materials;
    ClipPlanes planes;
    int width, height;
    Shading shading;
    bool count_work;      // Options::counters
    Antialias antialias;  // anti-aliased lines are rectangles
    Interpolation interpolation;
};

// The shading an object gets: its material's, else the scene's; Phong for a reflective one
// unless it asks for Fast Phong. Per-pixel shading needs normals; a mesh without them is
// Gouraud shaded (lit by the ambient term alone) and reflects nothing. Under shadowing lights
// every object with normals is lit per pixel (docs/shadows.md): a shadow's edge crosses
// triangles, and vertex colours cannot carry it.
Shading object_shading(const Material& material, const Mesh& mesh, Shading scene_default,
                       bool shadows) {
    Shading s = material.shading.value_or(scene_default);
    // A reflection needs the normal and position at each pixel: what Phong interpolates.
    if (material.environment && s != Shading::FastPhong) s = Shading::Phong;
    if (shadows && !mesh.normals.empty() && (s == Shading::Flat || s == Shading::Gouraud))
        s = Shading::Phong;
    const bool per_pixel = s == Shading::Phong || s == Shading::FastPhong;
    return per_pixel && mesh.normals.empty() ? Shading::Gouraud : s;
}

// Chapter 3 for one object: modeling, trivial accept/reject, lighting, viewing, clipping,
// division by w and viewport mapping. Under Phong and Fast Phong shading, lighting moves to the
// raster half: the vertices carry their unlit Od, world-space normal and position instead.
void geometry(const Object& object, Shading shading, const GeometryParams& gp, GeometryScratch& s,
              GeometryOutput& out, Stats& st) {
    const Mesh& mesh = *object.mesh;
    const LightingMaterial& material = gp.materials[object.material].lighting;
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.triangles.size();
    out.clear();
    out.material = object.material;
    out.shading = shading;
    st.vertices_in += nv;
    st.triangles_in += nt;
    {
        ScopedTimer t(st.stage_ms.modeling);
        modeling_transform(mesh, modeling_matrices(object.transform), s.world);
        st.vertices_transformed += nv;
    }
    {
        ScopedTimer t(st.stage_ms.trivial_reject);
        s.codes.resize(nv);
        s.used.resize(nv);
        s.classes.resize(nt);
        const TrivialRejectResult r =
            trivial_reject(s.world.positions, mesh.triangles, gp.view.world_to_clip, gp.planes,
                           s.codes, s.classes, s.used);
        st.triangles_rejected += r.rejected;
        st.triangles_accepted += r.accepted;
        st.triangles_clipped += r.clipped;
        mark_line_vertices(mesh.lines, s.codes, s.used);
        select_points(mesh.points, s.codes, gp.planes, s.used, s.points);
    }
    const bool flat = shading == Shading::Flat;
    const bool per_pixel = shading == Shading::Phong || shading == Shading::FastPhong;
    {
        ScopedTimer t(st.stage_ms.lighting);
        s.face_lit.resize(flat ? nt : 0);
        if (flat)
            light_faces(s.world.positions, mesh.triangles, s.classes, mesh.colours, material,
                        *gp.lighting, s.face_lit);
        s.lit.resize(nv);
        // Lines have no face to light: under flat shading they take their last vertex's colour,
        // as OpenGL's provoking vertex.
        if (mesh.triangles.empty() && mesh.normals.empty())
            unlit_vertices(mesh.colours, s.used, material, s.lit);
        else if ((!flat || !mesh.lines.empty()) && !per_pixel)
            st.vertices_lit += light_vertices(s.world.positions, s.world.normals, mesh.colours,
                                              s.used, material, *gp.lighting, s.lit);
        out.attributes.resize(nv);
        vertex_attributes(mesh, s.world, s.lit, s.used, material, per_pixel, out.attributes);
    }
    {
        ScopedTimer t(st.stage_ms.viewing);
        s.clip.resize(nv);
        viewing_transform(s.world.positions, s.used, gp.view.world_to_clip, s.clip);
    }
    {
        ScopedTimer t(st.stage_ms.clip);
        const ClipCounters c = clip_object(mesh.triangles, s.classes, s.codes, s.face_lit,
                                           s.world.positions, gp.planes, s.clip, s.used, out);
        st.triangles_clipped_away += c.clipped_away;
        st.triangles_from_clipping += c.from_clipping;
        clip_lines(mesh.lines, s.codes, s.world.positions, gp.planes, s.clip, s.used,
                   out.attributes, s.lines);
    }
    {
        ScopedTimer t(st.stage_ms.viewport);
        out.vertices.resize(s.clip.size());
        viewport_transform(s.clip, s.used, gp.width, gp.height, out.vertices);
    }
    if (gp.count_work)
        count_geometry_work(mesh, s.used, s.classes, flat, !flat && !per_pixel,
                            gp.lighting->lights.size(), st.work);
    if (!s.lines.empty() || !s.points.empty()) {
        ScopedTimer t(st.stage_ms.setup);
        LineSetupParams lp;
        lp.height = gp.height;
        lp.width = gp.materials[object.material].line_width;
        lp.rectangle = gp.antialias != Antialias::None;
        lp.interpolation = gp.interpolation;
        out.quads_from = out.triangles.size();
        ScreenQuad quad;
        const auto line_source = static_cast<std::uint32_t>(nt);
        const bool stippled = gp.materials[object.material].state.stipple_factor > 0;
        StippleCount count(mesh.line_continues);
        for (const IndexLine& l : s.lines) {
            const std::uint32_t a = l.v[0], b = l.v[1];
            const std::uint32_t counter =
                stippled
                    ? count.before(l.source, line_stipple_length(out.vertices[a], out.vertices[b]))
                    : 0;
            if (!line_setup(out.vertices[a], out.attributes[a], out.vertices[b], out.attributes[b],
                            lp, quad))
                continue;
            append_quad(quad, out.attributes[b].colour, line_source + l.source, out);
            if (stippled) {
                LineStippleStart start =
                    line_stipple_start(out.vertices[a], out.vertices[b], lp.rectangle);
                start.counter = counter;
                out.stipple_starts.insert(out.stipple_starts.end(), {start, start});
            }
        }
        const float size = gp.materials[object.material].point_size;
        const bool smooth = gp.materials[object.material].point_smooth;
        const auto point_source = line_source + static_cast<std::uint32_t>(mesh.lines.size());
        ScreenQuad fan[kMaxSmoothPointQuads];
        for (const IndexPoint& p : s.points) {
            if (smooth) {
                const int n = smooth_point_setup(out.vertices[p.v], out.attributes[p.v], size, fan);
                for (int k = 0; k < n; ++k)
                    append_quad(fan[k], out.attributes[p.v].colour, point_source + p.source, out);
                continue;
            }
            point_setup(out.vertices[p.v], out.attributes[p.v], size, lp.rectangle, quad);
            append_quad(quad, out.attributes[p.v].colour, point_source + p.source, out);
        }
    }
}

// Setup and binning of the frame's triangles [begin, end) (global indices) into one slice.
// `objects` are the scene's when the frame has outputs (each primitive's source is recorded),
// else empty. With `stream` (more than one worker) the primitives are stored past the caches:
// the other workers' raster read the same lines in the frame before (core/stream_store.h).
void setup_and_bin(FrameMemory& m, const SetupParams& params, const ChunkGrid& grid,
                   std::span<const Object> objects, std::size_t begin, std::size_t end,
                   bool count_work, bool stippled, bool stream, SliceBins& bins, Stats& st) {
    bins.clear();
    auto obj = std::upper_bound(m.first_triangle.begin(), m.first_triangle.end(), begin) - 1;
    std::size_t o = static_cast<std::size_t>(obj - m.first_triangle.begin());
    double setup_ms = 0, bin_ms = 0;
    {
        ScopedTimer t(setup_ms);
        // The slice's primitives are packed from its first triangle's index on: culled and
        // degenerate triangles leave no gap, so the slice's primitives share cache lines and
        // pages, and IDs stay unique and in submission order.
        auto id = static_cast<std::uint32_t>(begin);
        for (std::size_t g = begin; g < end; ++g) {
            while (g >= m.first_triangle[o + 1]) ++o;
            Primitive p;
            switch (setup_primitive(m.objects[o], g - m.first_triangle[o], id, params, p,
                                    m.lit_planes.span(), m.fast_terms.span())) {
                case SetupResult::Culled: ++st.triangles_culled; continue;
                case SetupResult::Degenerate: ++st.triangles_degenerate; continue;
                case SetupResult::Offscreen: ++st.triangles_offscreen; continue;
                case SetupResult::Ok: break;
            }
            const int entries = bins.add(p, id, grid);
            if (entries == 0) {
                ++st.triangles_offscreen;
                continue;
            }
            ++st.triangles_binned;
            if (count_work) count_binning_work(p, grid, st.work);
            if (!objects.empty()) {
                const std::uint32_t tri = m.objects[o].sources[g - m.first_triangle[o]];
                m.sources[id] = {static_cast<std::uint32_t>(o + 1), tri + 1,
                                 world_face_normal(*objects[o].mesh, tri, objects[o].transform)};
            }
            if (stippled) {
                const GeometryOutput& go = m.objects[o];
                const std::size_t k = g - m.first_triangle[o];
                m.stipple_starts[id] = go.quads_from != GeometryOutput::kNoQuads &&
                                               k >= go.quads_from &&
                                               k - go.quads_from < go.stipple_starts.size()
                                           ? go.stipple_starts[k - go.quads_from]
                                           : kNoStipple;
            }
            if (stream)
                stream_store(&m.primitives[id], p);
            else
                m.primitives[id] = p;
            ++id;
            st.bin_entries += static_cast<std::uint64_t>(entries);
        }
        stream_fence();
    }
    {
        ScopedTimer t(bin_ms);
        bins.finish(grid);
    }
    if (count_work) st.work.primitives_set_up += end - begin;
    // Setup and the bin adds are interleaved; the adds are cheap next to setup, so the loop is
    // booked to setup and the sort to binning.
    st.stage_ms.setup += setup_ms;
    st.stage_ms.bin += bin_ms;
}

// Sizes the per-primitive lighting arrays for the frame's shading and builds the Fast Phong
// materials' specular tables (kept while their exponent stays).
void prepare_pixel_lighting(FrameMemory& m, const Scene& scene, std::size_t primitives) {
    const std::span<const GeometryOutput> objects(m.objects.data(), scene.objects.size());
    bool phong = false, fast = false;
    for (const GeometryOutput& go : objects) {
        phong |= go.shading == Shading::Phong || go.shading == Shading::FastPhong;
        fast |= go.shading == Shading::FastPhong;
    }
    if (phong) m.lit_planes.ensure(primitives);
    if (fast) m.fast_terms.ensure(primitives);
    m.specular_tables.resize(scene.materials.size());
    for (const GeometryOutput& go : objects) {
        SpecularTable& table = m.specular_tables[go.material];
        if (go.shading == Shading::FastPhong && table.n != scene.materials[go.material].n)
            table = make_specular_table(scene.materials[go.material].n);
    }
}

}  // namespace

Stats render_frame(const Scene& retained, const RenderOutputs& outputs, FrameMemory& m,
                   FrameBuffer& fb, golden::VectorRecorder* vectors, FrameKind kind) {
    const bool depth_only = kind == FrameKind::DepthOnly;
    if (depth_only &&
        (retained.options.antialias != Antialias::None || !retained.passes.empty() ||
         !retained.rects.empty() || retained.options.organisation != Organisation::Tessera ||
         retained.options.arithmetic != Arithmetic::Float || outputs.any()))
        throw Error(
            "render_frame: a depth-only frame is one opaque pass of tessera's float "
            "chunks, one sample a pixel, with no outputs");
    Stats total;
    const auto start = std::chrono::steady_clock::now();  // the passes' expansion is the frame's
    // With passes, the scene as drawn: an object per (pass, object), a material per (pass,
    // material); without, the scene itself, every material in the one pass.
    std::optional<Scene> drawn;
    std::vector<int> material_pass(retained.materials.size(), 0);
    if (!retained.passes.empty() || !retained.rects.empty())
        drawn = expand_passes(retained, material_pass);
    const Scene& scene = drawn ? *drawn : retained;
    const Options& opt = scene.options;
    const int threads = opt.threads > 0 ? opt.threads : hardware_threads();
    if (m.arena_threads != threads) {
        m.arena = std::make_unique<tbb::task_arena>(threads);
        m.arena_threads = threads;
    }
    for (Stats& s : m.stats) s = Stats{};

    fb.width = scene.width;
    fb.height = scene.height;
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * scene.height;
    fb.rgba.resize(depth_only ? 0 : pixels * 4);
    fb.depth.resize(pixels);
    const FrameTarget target{depth_only ? nullptr : fb.rgba.data(), fb.depth.data(), fb.width,
                             fb.height};
    fb.eye_depth.resize(outputs.depth ? pixels : 0);
    fb.object_id.resize(outputs.object_id ? pixels : 0);
    fb.primitive_id.resize(outputs.primitive_id ? pixels : 0);
    fb.normal.resize(outputs.normal ? pixels * 3 : 0);
    fb.coverage_object.resize(outputs.coverage ? pixels * 2 : 0);
    fb.coverage.resize(outputs.coverage ? pixels * 2 : 0);

    // Multi-pass effects: the shadowing lights' depth maps first, by this same pipeline.
    const bool shadows = has_shadows(retained);
    if (shadows) render_shadow_maps(retained, m.shadow, total);

    // The frame's parameters, once.
    m.lighting = lighting_environment(scene);
    if (shadows) m.lighting.shadows = &m.shadow.maps;
    raster_materials(scene, material_pass, m.materials);
    const ViewTransform view = view_transform(scene.camera);
    const GeometryParams gp{
        view,          &m.lighting,
        m.materials,   clip_planes(opt.clip, scene.width, scene.height, view.world_to_clip),
        scene.width,   scene.height,
        opt.shading,   opt.counters,
        opt.antialias, opt.interpolation};
    RasterParams rp = raster_params(scene);
    rp.vectors = vectors;
    rp.depth_only = depth_only;
    if (opt.counters) {
        m.figures.assign(static_cast<std::size_t>(rp.grid.count()), ChunkFigures{});
        m.chunk_lines.assign(static_cast<std::size_t>(rp.grid.count()), {});
        m.chunk_reads.assign(static_cast<std::size_t>(rp.grid.count()), {});
        rp.figures = m.figures.data();
        rp.chunk_lines = m.chunk_lines.data();
        rp.chunk_reads = m.chunk_reads.data();
    }
    // Per pixel only where tessera's chunks run: the other organisations do not fill them.
    if (opt.counters && outputs.pixel_figures && opt.organisation == Organisation::Tessera) {
        fb.pixel_figures.reset(scene.width, scene.height);
        rp.pixels = &fb.pixel_figures;
    } else if (fb.pixel_figures.width) {
        fb.pixel_figures = PixelFigures{};
    }
    const auto data_or_null = [](auto& image) { return image.empty() ? nullptr : image.data(); };
    OutputTarget output_target = output_view(scene, view);
    output_target.eye_depth = data_or_null(fb.eye_depth);
    output_target.object = data_or_null(fb.object_id);
    output_target.primitive = data_or_null(fb.primitive_id);
    output_target.normal = data_or_null(fb.normal);
    output_target.coverage_object = data_or_null(fb.coverage_object);
    output_target.coverage = data_or_null(fb.coverage);
    if (scene.fog) rp.fog = fog_params(*scene.fog, output_target, scene.camera);
    const bool reflective =
        std::any_of(m.materials.begin(), m.materials.end(),
                    [](const RasterMaterial& r) { return r.environment != nullptr; });
    const ViewBasis axes = view_basis(scene.camera);
    const EnvironmentView environment{axes.u, axes.v, axes.n};
    const std::span<const Object> source_objects =
        outputs.any() ? std::span<const Object>(scene.objects) : std::span<const Object>();

    std::size_t slices = 0;  // of the frame's triangles, each set up and binned by one worker
    m.arena->execute([&] {
        // Geometry half, per object.
        {
            ScopedTimer t(total.geometry_ms);
            while (m.objects.size() < scene.objects.size()) m.objects.emplace_back(&m.heap);
            tbb::parallel_for(std::size_t{0}, scene.objects.size(), [&](std::size_t i) {
                const Object& o = scene.objects[i];
                const Shading shading =
                    object_shading(scene.materials[o.material], *o.mesh, opt.shading, shadows);
                m.objects[i].record_sources = outputs.any();
                geometry(o, shading, gp, m.geometry_scratch.local(), m.objects[i], m.stats.local());
            });
        }
        // Active primitive determination: setup and binning, per slice of the triangles.
        {
            ScopedTimer t(total.bin_ms);
            m.first_triangle.assign(1, 0);
            for (std::size_t i = 0; i < scene.objects.size(); ++i)
                m.first_triangle.push_back(m.first_triangle.back() + m.objects[i].triangles.size());
            const std::size_t n = m.first_triangle.back();
            // Streamed stores only into memory a frame before touched: into fresh pages they
            // cost more than they save (each page's fault and zeroing, then the store past it).
            const bool stream = threads > 1 && m.primitives.capacity() >= n;
            m.primitives.ensure(n);
            prepare_pixel_lighting(m, scene, n);
            const bool stippled =
                std::any_of(m.materials.begin(), m.materials.end(),
                            [](const RasterMaterial& r) { return r.state.stipple_factor > 0; });
            if (stippled) {
                m.stipple_starts.ensure(n);
                rp.stipple_starts = m.stipple_starts.span();
            }
            if (outputs.any()) {
                m.sources.ensure(n);
                output_target.primitives = m.primitives.span().data();
                output_target.sources = m.sources.span().data();
                rp.outputs = &output_target;
            }
            rp.shading =
                ShadingContext{m.materials,         &m.lighting,       m.lit_planes.span(),
                               m.fast_terms.span(), m.specular_tables, rp.fog ? &*rp.fog : nullptr};
            if (reflective) rp.shading.environment = &environment;
            SetupParams sp;
            sp.cull = opt.cull;
            sp.interpolation = opt.interpolation;
            sp.fill_rule = opt.profile == Profile::GL ? FillRule::BottomLeft : FillRule::TopLeft;
            sp.width = scene.width;
            sp.height = scene.height;
            sp.sample_margin = rp.grid.sample_margin;
            sp.shading = rp.shading;
            // A slice per 4096 triangles, at most four a worker, in a whole number a worker:
            // three slices on two workers would leave one idle for a third of the phase.
            const auto workers = static_cast<std::size_t>(threads);
            const std::size_t wanted = std::min(workers * 4, n / 4096 + 1);
            slices = (wanted + workers - 1) / workers * workers;
            while (m.slices.size() < slices) m.slices.emplace_back(&m.heap);
            tbb::parallel_for(std::size_t{0}, slices, [&](std::size_t s) {
                setup_and_bin(m, sp, rp.grid, source_objects, n * s / slices, n * (s + 1) / slices,
                              rp.count_work, stippled, stream, m.slices[s], m.stats.local());
            });
        }
        // Rasterization half, per chunk.
        {
            ScopedTimer t(total.raster_ms);
            const BinnedFrame frame{m.primitives.span(), std::span(m.slices.data(), slices)};
            switch (opt.organisation) {
                case Organisation::Tessera:
                    tbb::parallel_for(0, rp.grid.count(), [&](int c) {
                        raster_chunk(frame, rp, c, m.chunk_scratch.local(), target,
                                     m.stats.local());
                    });
                    break;
                case Organisation::Heresy:
                    raster_heresy(frame, rp, target, m.stats, total.organisation);
                    break;
                case Organisation::Talisman:
                    raster_talisman(frame, rp, target, m.stats, total.organisation);
                    break;
                case Organisation::Tayra:
                    raster_tayra(frame, rp, target, m.stats, total.organisation);
                    break;
            }
        }
    });

    for (const Stats& s : m.stats) total += s;
    if (shadows) add_shadow_lookups(m.shadow, total);
    total.objects = scene.objects.size();
    total.passes = std::max<std::size_t>(1, scene.passes.size());
    total.chunks = static_cast<std::uint64_t>(rp.grid.count());
    total.threads = threads;
    total.options = opt;
    if (opt.counters) {
        total.counters = true;
        total.work.frame_pixels = pixels;
        const std::uint64_t lights = m.lighting.lights.size();
        total.work.pixel_light_evaluations =
            (total.pixels_lit_per_pixel - total.pixels_fast_phong) * lights;
        total.work.fast_phong_light_evaluations = total.pixels_fast_phong * lights;
        share_chunk_lines(rp.grid, m.chunk_lines, m.figures);
        share_texture_cache(opt.cache_size, opt.cache_line, opt.cache_ways, m.chunk_reads,
                            m.figures);
        total.chunk_figures = m.figures;
    }
    if (opt.organisation == Organisation::Tessera)
        total.organisation = tessera_organisation(total, rp.grid);
    total.frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return total;
}

}  // namespace tessera
