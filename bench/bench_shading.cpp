// Shading methods against triangle size (issue 5; thesis section 4.5.2 claims Fast Phong breaks
// even with Phong at 10-pixel triangles). One sphere of 200 pixels' radius, tessellated so that
// its visible triangles average 1 to 10,000 pixels, rendered with Gouraud, Phong and Fast Phong
// on one thread. Counters: tri_px, the mean visible triangle area; shade_ms and setup_ms, the
// stages' times; for Fast Phong, max_err and mean_err against Phong in 8-bit levels over the
// pixels the sphere covers.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "lit_sphere_scene.h"
#include "tessera/renderer.h"

namespace {

using namespace tessera;

constexpr int kSize = 512;
constexpr float kRadiusPixels = 200.0f;

int stacks_for(double triangle_pixels) {
    // 2 stacks^2 * 2 triangles, half of them facing the viewer, cover pi r^2 pixels.
    const double s =
        std::sqrt(3.14159265 * kRadiusPixels * kRadiusPixels / (2.0 * triangle_pixels));
    return std::max(2, static_cast<int>(std::lround(s)));
}

Scene sphere_scene(int stacks, Shading shading) {
    LitSpheres spec;
    spec.width = spec.height = kSize;
    // fovy 45 at distance d: the half height tan(22.5) d maps to 256 pixels.
    spec.distance = 256.0f / kRadiusPixels / std::tan(glm::radians(22.5f));
    spec.stacks = stacks;
    spec.shading = shading;
    Scene s = lit_sphere_scene(spec);
    s.options.cull = CullMode::Back;
    s.options.threads = 1;
    return s;
}

void shading_at_size(benchmark::State& state, Shading shading, double triangle_pixels) {
    const Scene scene = sphere_scene(stacks_for(triangle_pixels), shading);
    Renderer r;
    FrameBuffer fb;
    double shade_ms = 0, setup_ms = 0;
    Stats st;
    for (auto _ : state) {
        st = r.render(scene, fb);
        shade_ms += st.stage_ms.shade;
        setup_ms += st.stage_ms.setup;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["tri_px"] =
        double(st.pixels_shaded) / double(std::max<std::uint64_t>(1, st.triangles_binned));
    state.counters["shade_ms"] = shade_ms / n;
    state.counters["setup_ms"] = setup_ms / n;
    state.counters["pixels"] = double(st.pixels_shaded);
    if (shading == Shading::FastPhong) {
        FrameBuffer phong;
        Renderer().render(sphere_scene(stacks_for(triangle_pixels), Shading::Phong), phong);
        int worst = 0;
        double sum = 0;
        std::uint64_t count = 0;
        for (std::size_t i = 0; i < fb.depth.size(); ++i) {
            if (fb.depth[i] >= 1.0f) continue;
            for (int k = 0; k < 3; ++k) {
                const int e = std::abs(int(fb.rgba[i * 4 + k]) - int(phong.rgba[i * 4 + k]));
                worst = std::max(worst, e);
                sum += e;
            }
            ++count;
        }
        state.counters["max_err"] = worst;
        state.counters["mean_err"] = count ? sum / (3.0 * double(count)) : 0.0;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * st.pixels_shaded));
}

const int kRegistered = [] {
    for (double size : {1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0}) {
        for (Shading sh : {Shading::Gouraud, Shading::Phong, Shading::FastPhong}) {
            const std::string name =
                std::string(to_string(sh)) + "/tri_" + std::to_string(int(size));
            benchmark::RegisterBenchmark(name.c_str(), shading_at_size, sh, size)
                ->Unit(benchmark::kMillisecond);
        }
    }
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
