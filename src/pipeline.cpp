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
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/depth_check.h"
#include "raster/framebuffer.h"
#include "raster/setup.h"
#include "raster/shade.h"
#include "raster/surface.h"
#include "raster/texture_level.h"
#include "raster/texture_map.h"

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

// Per-worker scratch of the rasterization half: one chunk's buffers, for the largest chunk.
struct ChunkScratch {
    std::vector<float> depth = std::vector<float>(kMaxChunkSize * kMaxChunkSize);
    std::vector<std::uint32_t> id = std::vector<std::uint32_t>(kMaxChunkSize * kMaxChunkSize);
    std::vector<glm::vec4> colour = std::vector<glm::vec4>(kMaxChunkSize * kMaxChunkSize);
    std::vector<TexelFootprint> footprint = std::vector<TexelFootprint>(kMaxChunkSize * kMaxChunkSize);
    // The anti-aliased and transparent path: per-sample depth and IDs, the fragment pool, and
    // the resolved depth per pixel. Sized when first needed.
    std::vector<float> sample_depth;
    std::vector<std::uint32_t> sample_id;
    std::vector<float> resolved_depth = std::vector<float>(kMaxChunkSize * kMaxChunkSize);
    FragmentPool pool;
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

void add_texture_counters(const SampleCounters& c, Stats& st) {
    st.texels_fetched += c.texels;
    st.texture_bytes_read += c.texels * 4;
    for (int l = 0; l < kMaxMipLevels; ++l) st.mip_level_reads[l] += c.level_reads[l];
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

// Chapter 4 for one chunk without anti-aliasing or transparency: depth check of every listed
// primitive, then for the survivors only (lazy): texture level determination, shading, texture
// mapping; then the frame buffer write.
void raster_chunk_opaque(const FrameMemory& m, const Scene& scene, const ShadingContext& shading,
                         const ChunkRect& rect, int chunk, ChunkScratch& cs, FrameBuffer& fb,
                         Stats& st) {
    DepthChunk dc{rect, cs.depth.data(), cs.id.data(), 1};
    ColourChunk cc{rect, cs.colour.data()};
    FootprintChunk fc{rect, cs.footprint.data()};
    const bool depth_clip = scene.options.clip == ClipMode::Scissor;
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        for (const SliceBins& slice : m.slices)
            for (std::uint32_t id : slice.chunk(chunk))
                depth_check(m.primitives[id], id, scene.options.depth_func, depth_clip, dc, counters);
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
    }
    std::uint64_t textured = 0;
    if (m.any_texture) {
        ScopedTimer t(st.stage_ms.texture_level);
        textured = texture_level(dc, m.primitives, scene.materials, fc);
        st.pixels_textured += textured;
    }
    {
        ScopedTimer t(st.stage_ms.shade);
        const ShadeCounters counters =
            shade_chunk(dc, m.primitives, shading, glm::vec4(scene.background, 1.0f), cc);
        st.pixels_shaded += counters.shaded;
        st.pixels_lit_per_pixel += counters.lit_per_pixel;
    }
    if (textured) {
        ScopedTimer t(st.stage_ms.texture_map);
        SampleCounters counters;
        texture_map(dc, fc, m.primitives, scene.materials, cc, counters);
        add_texture_counters(counters, st);
    }
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, dc, fb);
    }
}

// The transparent primitives of a chunk over `region` of it, into fragments, then the resolve of
// the region. When the fragment pool runs out, the region's two halves are done one after the
// other, each with the whole pool: no fragment is lost, and the opaque depth chunk, already
// complete, is reused.
void resolve_region(const FrameMemory& m, const Scene& scene, const ShadingContext& shading,
                    const DepthChunk& dc, const ChunkRect& region, int chunk, ChunkScratch& cs,
                    ColourChunk& cc, Stats& st) {
    const SamplePattern& pattern = sample_pattern(scene.options.antialias);
    const bool depth_clip = scene.options.clip == ClipMode::Scissor;
    const DepthFunc func = scene.options.depth_func;
    SampleCounters texture_counters;
    bool fits = true;
    {
        ScopedTimer t(st.stage_ms.depth_check);
        const int capacity = kFragmentPoolPerPixel * scene.options.chunk_size * scene.options.chunk_size;
        cs.pool.reset(dc.rect.w * dc.rect.h, capacity);
        DepthCheckCounters counters;
        FragmentCounters fragments;
        const auto shade = [&](Fragment& f, int x, int y) {
            f.colour = surface_colour(m.primitives[f.prim], f.prim, x, y, shading, texture_counters);
            f.shaded = true;
            ++st.pixels_shaded;       // a merge needs its colour now, so it counts as shaded
            ++st.fragments_shaded;
            st.pixels_lit_per_pixel += m.primitives[f.prim].lit != PixelLit::None;
        };
        for (const SliceBins& slice : m.slices) {
            for (std::uint32_t id : slice.chunk(chunk)) {
                if (!m.primitives[id].transparent) continue;
                fits = depth_check_transparent(m.primitives[id], id, func, depth_clip, pattern, dc, region,
                                               cs.pool, shade, counters, fragments);
                if (!fits) break;
            }
            if (!fits) break;
        }
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
        st.fragments_made += fragments.made;
        st.fragments_merged += fragments.merged;
        st.fragments_discarded_early += fragments.discarded_early;
        st.peak_fragments_per_pixel = std::max(st.peak_fragments_per_pixel, fragments.peak_per_pixel);
        st.peak_fragments_per_chunk = std::max(st.peak_fragments_per_chunk, fragments.peak_per_chunk);
        st.fragment_pool_bytes = cs.pool.bytes();
    }
    if (!fits) {
        ++st.chunk_splits;
        ChunkRect a = region, b = region;
        if (region.w >= region.h) {
            a.w = region.w / 2;
            b.x0 = region.x0 + a.w;
            b.w = region.w - a.w;
        } else {
            a.h = region.h / 2;
            b.y0 = region.y0 + a.h;
            b.h = region.h - a.h;
        }
        add_texture_counters(texture_counters, st);
        resolve_region(m, scene, shading, dc, a, chunk, cs, cc, st);
        resolve_region(m, scene, shading, dc, b, chunk, cs, cc, st);
        return;
    }
    {
        ScopedTimer t(st.stage_ms.blend);
        BlendCounters counters;
        blend_chunk(dc, region, cs.pool, pattern, m.primitives, shading, glm::vec4(scene.background, 1.0f), cc,
                    cs.resolved_depth.data(), texture_counters, counters);
        st.pixels_shaded += counters.surfaces_shaded;
        st.fragments_shaded += counters.fragments_shaded;
        st.pixels_lit_per_pixel += counters.lit_per_pixel;
    }
    add_texture_counters(texture_counters, st);
}

// Chapter 4 for a chunk with anti-aliasing or transparent primitives: the opaque primitives into
// the per-sample depth chunk, then the transparent ones into fragments and the resolve
// (resolve_region), then the frame buffer.
void raster_chunk_fragments(const FrameMemory& m, const Scene& scene, const ShadingContext& shading,
                            const ChunkRect& rect, int chunk, ChunkScratch& cs, FrameBuffer& fb,
                            Stats& st) {
    const SamplePattern& pattern = sample_pattern(scene.options.antialias);
    DepthChunk dc{rect, cs.sample_depth.data(), cs.sample_id.data(), pattern.count};
    {
        ScopedTimer t(st.stage_ms.depth_check);
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        const bool depth_clip = scene.options.clip == ClipMode::Scissor;
        // One sample a pixel (transparency without anti-aliasing) is the opaque path's depth
        // check: the same positions, the same bits.
        for (const SliceBins& slice : m.slices)
            for (std::uint32_t id : slice.chunk(chunk))
                if (!m.primitives[id].transparent) {
                    if (pattern.count == 1)
                        depth_check(m.primitives[id], id, scene.options.depth_func, depth_clip, dc, counters);
                    else
                        depth_check_samples(m.primitives[id], id, scene.options.depth_func, depth_clip,
                                            pattern, dc, counters);
                }
        st.pixels_rasterized += counters.rasterized;
        st.pixels_depth_passed += counters.passed;
    }
    ColourChunk cc{rect, cs.colour.data()};
    resolve_region(m, scene, shading, dc, rect, chunk, cs, cc, st);
    {
        ScopedTimer t(st.stage_ms.framebuffer);
        write_chunk(cc, DepthChunk{rect, cs.resolved_depth.data(), nullptr, 1}, fb);
    }
}

void raster_chunk(const FrameMemory& m, const Scene& scene, const ShadingContext& shading,
                  const ChunkGrid& grid, int chunk, ChunkScratch& cs, FrameBuffer& fb, Stats& st) {
    const ChunkRect rect = grid.rect(chunk);
    bool transparent = false, empty = true;
    for (const SliceBins& slice : m.slices) {
        empty = empty && slice.chunk(chunk).empty();
        for (std::uint32_t id : slice.chunk(chunk)) transparent |= m.primitives[id].transparent;
    }
    if (empty) {  // nothing to depth-test, shade or blend: the background, at frame-buffer speed
        ScopedTimer t(st.stage_ms.framebuffer);
        write_empty_chunk(rect, glm::vec4(scene.background, 1.0f), fb);
        return;
    }
    if (!transparent && scene.options.antialias == Antialias::None)
        return raster_chunk_opaque(m, scene, shading, rect, chunk, cs, fb, st);
    const std::size_t samples = static_cast<std::size_t>(sample_pattern(scene.options.antialias).count);
    const std::size_t need = static_cast<std::size_t>(grid.chunk_size) * grid.chunk_size * samples;
    if (cs.sample_depth.size() < need) {
        cs.sample_depth.resize(need);
        cs.sample_id.resize(need);
    }
    raster_chunk_fragments(m, scene, shading, rect, chunk, cs, fb, st);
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
                raster_chunk(m, scene, shading, grid, c, m.chunk_scratch.local(), fb, m.stats.local());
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
