// The pipeline of figure 2.1, top to bottom. Geometry (chapter 3) runs per object, binning
// (section 4.1) per slice of the frame's triangles, rasterization (chapter 4) per chunk; each
// unit of work reads shared inputs and writes only its own outputs, so any thread may run it and
// the image is the same for every thread count.
#include "pipeline.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/timer.h"
#include "geometry/clip.h"
#include "geometry/lighting.h"
#include "geometry/modeling.h"
#include "geometry/trivial_reject.h"
#include "geometry/types.h"
#include "geometry/viewing.h"
#include "geometry/viewport.h"
#include "raster/bin.h"
#include "raster/chunk.h"
#include "raster/coverage.h"
#include "raster/pixel_lighting.h"
#include "raster/setup.h"

namespace tessera {

// Per-worker scratch of the geometry half, sized by the largest object seen so far.
struct GeometryScratch {
    WorldMesh world;
    std::vector<std::uint8_t> codes, used, visible;
    std::vector<TriangleClass> classes;
    std::vector<glm::vec4> clip;
    std::vector<glm::vec4> lit;
    std::vector<glm::vec4> face_lit;
};


struct FrameMemory {
    std::vector<GeometryOutput> objects;        // one per scene object
    std::vector<std::size_t> first_triangle;    // prefix sums of objects' triangle counts
    std::vector<Primitive> primitives;          // frame-wide; the depth chunk's IDs index it
    // Per-pixel lighting beside the primitives, indexed like them; sized only in frames that
    // have Phong (lit_planes) or Fast Phong (both) primitives, so Gouraud frames pay nothing.
    std::vector<LitPlanes> lit_planes;
    std::vector<FastPhongTerms> fast_terms;
    std::vector<SpecularTable> specular_tables;  // by material; filled for Fast Phong materials
    std::vector<SliceBins> slices;              // bins, one set per slice of primitives
    tbb::enumerable_thread_specific<GeometryScratch> geometry_scratch;
    tbb::enumerable_thread_specific<ChunkScratch> chunk_scratch;
    tbb::enumerable_thread_specific<Stats> stats;
    std::unique_ptr<tbb::task_arena> arena;
    int arena_threads = -1;
    bool any_texture = false;  // this frame has a textured material: else texture stages are skipped
};

void FrameMemoryDeleter::operator()(FrameMemory* m) const { delete m; }
FrameMemoryPtr make_frame_memory() { return FrameMemoryPtr(new FrameMemory); }

namespace {

// What every object's geometry needs from the frame.
struct FrameConstants {
    ViewTransform view;
    LightingEnvironment lighting;
    ClipPlanes planes;
    int width, height;
    Shading shading;
};

// The shading an object gets: its material's, else the scene's. Per-pixel shading needs
// normals; a mesh without them is Gouraud shaded (lit by the ambient term alone).
Shading object_shading(const Material& material, const Mesh& mesh, Shading scene_default) {
    const Shading s = material.shading.value_or(scene_default);
    const bool per_pixel = s == Shading::Phong || s == Shading::FastPhong;
    return per_pixel && mesh.normals.empty() ? Shading::Gouraud : s;
}

// Chapter 3 for one object: modeling, trivial accept/reject, lighting, viewing, clipping,
// division by w and viewport mapping. Under Phong and Fast Phong shading, lighting moves to the
// raster half: the vertices carry their unlit Od, world-space normal and position instead.
void geometry(const Object& object, const Material& material, const FrameConstants& fc,
              GeometryScratch& s, GeometryOutput& out, Stats& st) {
    const Mesh& mesh = *object.mesh;
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.triangles.size();
    out.clear();
    out.material = object.material;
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
            trivial_reject(s.world.positions, mesh.triangles, fc.view.world_to_clip,
                           fc.planes.xy_extent, s.codes, s.classes, s.used);
        st.triangles_rejected += r.rejected;
        st.triangles_accepted += r.accepted;
        st.triangles_clipped += r.clipped;
    }
    const Shading shading = object_shading(material, mesh, fc.shading);
    out.shading = shading;
    const bool flat = shading == Shading::Flat;
    const bool per_pixel = shading == Shading::Phong || shading == Shading::FastPhong;
    {
        ScopedTimer t(st.stage_ms.lighting);
        if (flat) {
            s.visible.resize(nt);
            for (std::size_t i = 0; i < nt; ++i) s.visible[i] = s.classes[i] != TriangleClass::Reject;
            s.face_lit.resize(nt);
            light_faces(s.world.positions, mesh.triangles, s.visible, mesh.colours, material,
                        fc.lighting, s.face_lit);
        }
        s.lit.resize(nv);
        if (!flat && !per_pixel) {
            light_vertices(s.world.positions, s.world.normals, mesh.colours, s.used, material,
                           fc.lighting, s.lit);
            for (std::size_t i = 0; i < nv; ++i) st.vertices_lit += s.used[i];
        }
    }
    {
        ScopedTimer t(st.stage_ms.viewing);
        s.clip.resize(nv);
        viewing_transform(s.world.positions, s.used, fc.view.world_to_clip, s.clip);
    }
    {
        ScopedTimer t(st.stage_ms.clip);
        out.attributes.resize(nv);
        const bool has_uv = !mesh.texcoords.empty();
        const glm::vec4 material_od(material.od, 1.0f);
        for (std::size_t i = 0; i < nv; ++i) {
            if (!s.used[i]) continue;
            const glm::vec2 uv = has_uv ? mesh.texcoords[i] : glm::vec2(0.0f);
            if (per_pixel) {
                glm::vec4 od = mesh.colours.empty() ? material_od : mesh.colours[i];
                od.a = std::clamp(od.a * material.alpha, 0.0f, 1.0f);
                out.attributes[i] = {od, uv, s.world.normals[i], s.world.positions[i]};
            } else {
                out.attributes[i] = {s.lit[i], uv, glm::vec3(0.0f), glm::vec3(0.0f)};
            }
        }
        ClippedPolygon poly;
        for (std::size_t i = 0; i < nt; ++i) {
            const TriangleClass cls = s.classes[i];
            if (cls == TriangleClass::Reject) continue;
            const Triangle& tri = mesh.triangles[i];
            if (cls == TriangleClass::Accept) {
                out.triangles.push_back(tri);
                if (flat) out.face_colours.push_back(s.face_lit[i]);
                continue;
            }
            const std::uint8_t crossing = s.codes[tri.v[0]] | s.codes[tri.v[1]] | s.codes[tri.v[2]];
            ClipVertex cv[3];
            for (int k = 0; k < 3; ++k) cv[k] = {s.clip[tri.v[k]], out.attributes[tri.v[k]]};
            clip_triangle(cv[0], cv[1], cv[2], tri.v, crossing, fc.planes, poly);
            if (poly.count == 0) {
                ++st.triangles_clipped_away;
                continue;
            }
            std::uint32_t index[kMaxClippedVertices];
            for (int k = 0; k < poly.count; ++k) {
                if (poly.source[k] != kNewVertex) {
                    index[k] = poly.source[k];
                    continue;
                }
                index[k] = static_cast<std::uint32_t>(s.clip.size());
                s.clip.push_back(poly.v[k].position);
                out.attributes.push_back(poly.v[k].attr);
                s.used.push_back(1);
            }
            // The clipped polygon is convex: a fan from its first vertex covers it.
            for (int k = 1; k + 1 < poly.count; ++k) {
                out.triangles.push_back({{index[0], index[k], index[k + 1]}});
                if (flat) out.face_colours.push_back(s.face_lit[i]);
            }
            st.triangles_from_clipping += static_cast<std::uint64_t>(poly.count - 2);
        }
    }
    {
        ScopedTimer t(st.stage_ms.viewport);
        out.vertices.resize(s.clip.size());
        viewport_transform(s.clip, s.used, fc.width, fc.height, out.vertices);
    }
}


// Setup and binning of the frame's triangles [begin, end) (global indices) into one slice.
void setup_and_bin(FrameMemory& m, const Scene& scene, const LightingEnvironment& env,
                   const ChunkGrid& grid, std::size_t begin, std::size_t end, SliceBins& bins,
                   Stats& st) {
    SetupParams params;
    params.cull = scene.options.cull;
    params.interpolation = scene.options.interpolation;
    params.fill_rule = scene.options.profile == Profile::GL ? FillRule::BottomLeft : FillRule::TopLeft;
    params.width = grid.width;
    params.height = grid.height;
    params.sample_margin = grid.sample_margin;
    bins.clear();
    auto obj = std::upper_bound(m.first_triangle.begin(), m.first_triangle.end(), begin) - 1;
    std::size_t o = static_cast<std::size_t>(obj - m.first_triangle.begin());
    double setup_ms = 0, bin_ms = 0;
    {
        ScopedTimer t(setup_ms);
        for (std::size_t g = begin; g < end; ++g) {
            while (g >= m.first_triangle[o + 1]) ++o;
            const GeometryOutput& go = m.objects[o];
            const std::size_t local = g - m.first_triangle[o];
            const Triangle& tri = go.triangles[local];
            const ScreenVertex v[3] = {go.vertices[tri.v[0]], go.vertices[tri.v[1]], go.vertices[tri.v[2]]};
            const VertexAttributes a[3] = {go.attributes[tri.v[0]], go.attributes[tri.v[1]],
                                           go.attributes[tri.v[2]]};
            const glm::vec4* flat = go.face_colours.empty() ? nullptr : &go.face_colours[local];
            const Material& material = scene.materials[go.material];
            const bool textured = material.texture && material.sampler.mode != TextureMode::Off;
            const glm::vec2 texture_size = textured ? glm::vec2(static_cast<float>(material.texture->width()),
                                                                static_cast<float>(material.texture->height()))
                                                    : glm::vec2(0.0f);
            Primitive& p = m.primitives[g];
            const bool per_pixel = go.shading == Shading::Phong || go.shading == Shading::FastPhong;
            LitPlanes* lit = per_pixel ? &m.lit_planes[g] : nullptr;
            switch (setup_triangle(v, a, flat, textured ? &texture_size : nullptr, params, p, lit)) {
                case SetupResult::Culled: ++st.triangles_culled; continue;
                case SetupResult::Degenerate: ++st.triangles_degenerate; continue;
                case SetupResult::Offscreen: ++st.triangles_offscreen; continue;
                case SetupResult::Ok: break;
            }
            p.material = go.material;
            if (go.shading == Shading::FastPhong &&
                fast_phong_setup(v, a, p, *lit, material, env, m.fast_terms[g]))
                p.lit = PixelLit::FastPhong;
            const int entries = bins.add(p, static_cast<std::uint32_t>(g), grid);
            if (entries == 0) ++st.triangles_offscreen;
            else ++st.triangles_binned;
            st.bin_entries += static_cast<std::uint64_t>(entries);
        }
    }
    {
        ScopedTimer t(bin_ms);
        bins.finish(grid);
    }
    // Setup and the bin adds are interleaved; the adds are cheap next to setup, so the loop is
    // booked to setup and the sort to binning.
    st.stage_ms.setup += setup_ms;
    st.stage_ms.bin += bin_ms;
}


int hardware_threads() { return std::max(1, tbb::info::default_concurrency()); }

}  // namespace

Stats render_frame(const Scene& scene, FrameMemory& m, FrameBuffer& fb) {
    Stats total;
    const auto start = std::chrono::steady_clock::now();
    const Options& opt = scene.options;
    const int threads = opt.threads > 0 ? opt.threads : hardware_threads();
    if (m.arena_threads != threads) {
        m.arena = std::make_unique<tbb::task_arena>(threads);
        m.arena_threads = threads;
    }
    for (Stats& s : m.stats) s = Stats{};
    m.any_texture = std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& mat) {
        return mat.texture && mat.sampler.mode != TextureMode::Off;
    });

    fb.width = scene.width;
    fb.height = scene.height;
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * scene.height;
    fb.rgba.resize(pixels * 4);
    fb.depth.resize(pixels);

    FrameConstants fc{view_transform(scene.camera), lighting_environment(scene),
                      clip_planes(opt.clip, scene.width, scene.height), scene.width, scene.height,
                      opt.shading};
    const ChunkGrid grid(opt.chunk_size, scene.width, scene.height, sample_margin(opt.antialias));

    m.arena->execute([&] {
        // Geometry half, per object.
        {
            ScopedTimer t(total.geometry_ms);
            m.objects.resize(scene.objects.size());
            tbb::parallel_for(std::size_t{0}, scene.objects.size(), [&](std::size_t i) {
                const Object& o = scene.objects[i];
                geometry(o, scene.materials[o.material], fc, m.geometry_scratch.local(),
                         m.objects[i], m.stats.local());
            });
        }
        // Active primitive determination: setup and binning, per slice of the triangles.
        {
            ScopedTimer t(total.bin_ms);
            m.first_triangle.assign(1, 0);
            for (const GeometryOutput& go : m.objects)
                m.first_triangle.push_back(m.first_triangle.back() + go.triangles.size());
            const std::size_t n = m.first_triangle.back();
            if (m.primitives.size() < n) m.primitives.resize(n);
            bool phong = false, fast = false;
            for (const GeometryOutput& go : m.objects) {
                phong |= go.shading == Shading::Phong || go.shading == Shading::FastPhong;
                fast |= go.shading == Shading::FastPhong;
            }
            if (phong && m.lit_planes.size() < n) m.lit_planes.resize(n);
            if (fast && m.fast_terms.size() < n) m.fast_terms.resize(n);
            m.specular_tables.resize(scene.materials.size());
            for (const GeometryOutput& go : m.objects) {
                SpecularTable& table = m.specular_tables[go.material];
                if (go.shading == Shading::FastPhong && table.n != scene.materials[go.material].n)
                    table = make_specular_table(scene.materials[go.material].n);
            }
            const std::size_t slices = std::min<std::size_t>(
                static_cast<std::size_t>(threads) * 4, std::max<std::size_t>(1, n / 4096 + 1));
            m.slices.resize(slices);
            tbb::parallel_for(std::size_t{0}, slices, [&](std::size_t s) {
                setup_and_bin(m, scene, fc.lighting, grid, n * s / slices, n * (s + 1) / slices, m.slices[s],
                              m.stats.local());
            });
        }
        // Rasterization half, per chunk.
        {
            ScopedTimer t(total.raster_ms);
            const ShadingContext shading{scene.materials, &fc.lighting, m.lit_planes, m.fast_terms,
                                         m.specular_tables};
            tbb::parallel_for(0, grid.count(), [&](int c) {
                raster_chunk(ChunkInputs{m.primitives, m.slices, m.any_texture}, scene, shading, grid, c,
                             m.chunk_scratch.local(), fb, m.stats.local());
            });
        }
    });

    for (const Stats& s : m.stats) total += s;
    total.objects = scene.objects.size();
    total.chunks = static_cast<std::uint64_t>(grid.count());
    total.threads = threads;
    total.frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return total;
}

}  // namespace tessera
