// The reference renderer's vertex sources (reference.h, VertexSource): llvmpipe drawing from
// buffer objects or display lists must give the image it gives from client arrays, bit for bit
// (the same vertices reach GL), so that the benchmark's faster source measures the same picture.
// The bench scenes as bench/compare_llvmpipe.sh draws them, and the gallery, at a small size.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "differential.h"

namespace tessera::reference {
namespace {

struct Case {
    std::string label;
    Scene scene;
    ReferenceOptions options;
};

Scene bench_scene(const std::string& file) {
    LoadOptions lo;
    lo.width = 320;
    lo.height = 180;
    return load_scene(std::string(TESSERA_BENCH_SCENES) + "/" + file, lo);
}

std::vector<Case> cases() {
    std::vector<Case> out;
    ReferenceOptions submission;
    submission.transparency = Transparency::Submission;
    ReferenceOptions msaa = submission;
    msaa.msaa = 4;
    for (const char* f : {"spheres_10k.json", "textured.json", "transparent.json"}) {
        Scene s = bench_scene(f);
        s.options.antialias = Antialias::None;
        out.push_back({f, s, submission});
    }
    out.push_back({"spheres_10k_aa.json (4x MSAA)", bench_scene("spheres_10k_aa.json"), msaa});
    // tessera's sample positions: supersampled 4x4 and averaged.
    out.push_back({"spheres_10k_aa.json (supersampled)", bench_scene("spheres_10k_aa.json"), {}});
    // The gallery as the differential tests draw it: unlit and vertex-coloured meshes,
    // transparent layers composited exactly, and supersampled anti-aliasing.
    for (GalleryScene& g : gallery(kWidth, kHeight)) {
        Scene s = gl_profile(g.scene);
        if (s.options.shading != Shading::Flat && s.options.shading != Shading::Gouraud) continue;
        bool fixed_function = true;
        for (const Material& m : s.materials)
            fixed_function = fixed_function && m.model == LightingModel::Phong && !m.shading;
        // The reference draws passes from the client arrays only (reference_stencil.cpp).
        if (!fixed_function || !s.passes.empty()) continue;
        // Nor has it ground fog: the geometry is what this test compares.
        if (s.fog && is_ground_fog(s.fog->mode)) s.fog.reset();
        out.push_back({"gallery:" + g.name, s, {}});
        // The per-primitive level of detail draws each triangle alone with its own level (not on
        // the checker plane: it crosses the eye plane, which the reference refuses).
        if (g.name != "fig5_1_stone_quad") continue;
        for (Material& m : s.materials) m.sampler.lod = LodRule::Primitive;
        out.push_back({"gallery:" + g.name + ", per-primitive level", s, {}});
    }
    return out;
}

TEST(VertexSource, BufferObjectsAndDisplayListsDrawTheClientArraysImage) {
    ReferenceRenderer gl;
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.label);
        ReferenceOptions from = c.options;
        FrameBuffer client, buffers, lists;
        from.vertices = VertexSource::ClientArrays;
        gl.render(c.scene, client, from);
        from.vertices = VertexSource::BufferObjects;
        gl.render(c.scene, buffers, from);
        from.vertices = VertexSource::DisplayLists;
        gl.render(c.scene, lists, from);
        EXPECT_EQ(client.rgba, buffers.rgba) << "buffer objects";
        EXPECT_EQ(client.rgba, lists.rgba) << "display lists";
    }
}

TEST(VertexSource, BenchTimesEverySource) {
    // The bench path makes its buffers before the frames and deletes them after; a render
    // afterwards from client arrays still draws the same image.
    ReferenceRenderer gl;
    Scene s = bench_scene("spheres_10k.json");
    FrameBuffer before, after;
    gl.render(s, before);
    for (VertexSource v : {VertexSource::BufferObjects, VertexSource::DisplayLists}) {
        ReferenceOptions o;
        o.vertices = v;
        EXPECT_EQ(gl.bench(s, 2, 1, o).size(), 2u);
    }
    const auto all = gl.bench_sources(
        s, 3, 1, {},
        {VertexSource::ClientArrays, VertexSource::BufferObjects, VertexSource::DisplayLists});
    ASSERT_EQ(all.size(), 3u);
    for (const std::vector<double>& ms : all) EXPECT_EQ(ms.size(), 3u);
    gl.render(s, after);
    EXPECT_EQ(before.rgba, after.rgba);
}

}  // namespace
}  // namespace tessera::reference
