// Google Benchmark of whole frames of the benchmark scenes (bench/*.json), reusing one Renderer
// so that steady-state frames are measured. Reports triangles and pixels per second.
#include <string>

#include <benchmark/benchmark.h>

#include "tessera/tessera.h"

namespace {

void render_scene(benchmark::State& state, const std::string& file, int threads) {
    tessera::Scene scene = tessera::load_scene(std::string(TESSERA_SOURCE_DIR) + "/bench/" + file);
    scene.options.threads = threads;
    tessera::Renderer renderer;
    tessera::FrameBuffer fb;
    renderer.render(scene, fb);  // warm-up: the frame memory is allocated here, once
    std::uint64_t triangles = 0;
    for (auto _ : state) {
        const tessera::Stats& st = renderer.render(scene, fb);
        triangles += st.triangles_in;
        benchmark::DoNotOptimize(fb.rgba.data());
    }
    state.counters["triangles/s"] =
        benchmark::Counter(static_cast<double>(triangles), benchmark::Counter::kIsRate);
    state.counters["pixels/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * scene.width * scene.height,
                           benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(render_scene, spheres_10k_1thread, "spheres_10k.json", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render_scene, spheres_10k, "spheres_10k.json", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render_scene, spheres_100k, "spheres_100k.json", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render_scene, spheres_1m, "spheres_1m.json", 0)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
