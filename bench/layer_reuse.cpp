// Image layers re-used across frames (docs/layers.md): the frames of an animated scene rendered
// in full (every layer every frame) and with reuse at each threshold given: per frame the time,
// pixels shaded, layers rendered and the PSNR against the full render, as CSV on stdout; last
// the same frames as one image without layers ("plain").
// Usage: layer_reuse SCENE.json [--thresholds 0,0.25,0.5,1,2] [--budget K] [--threads N]
//        [--png-frame K --png-dir DIR]  (frame K of the full render and of each threshold as PNG)
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tessera/tessera.h"

using namespace tessera;

namespace {

double psnr(const FrameBuffer& a, const FrameBuffer& b) {
    double se = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c, ++n) {
            const double d = double(a.rgba[i + c]) - double(b.rgba[i + c]);
            se += d * d;
        }
    if (se == 0.0) return INFINITY;
    return 10.0 * std::log10(255.0 * 255.0 / (se / double(n)));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: layer_reuse SCENE.json [--thresholds LIST] [--budget K] "
                     "[--threads N] [--png-frame K --png-dir DIR]\n");
        return 2;
    }
    const std::string path = argv[1];
    std::vector<double> thresholds{0, 0.25, 0.5, 1, 2};
    int budget = 0, threads = 0, png_frame = -1;
    std::string png_dir;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "--thresholds") {
            thresholds.clear();
            std::stringstream ss(v);
            for (std::string t; std::getline(ss, t, ',');) thresholds.push_back(std::stod(t));
        } else if (k == "--budget") {
            budget = std::stoi(v);
        } else if (k == "--threads") {
            threads = std::stoi(v);
        } else if (k == "--png-frame") {
            png_frame = std::stoi(v);
        } else if (k == "--png-dir") {
            png_dir = v;
        }
    }
    try {
        Scene scene = load_scene(path);
        scene.options.threads = threads;
        const Animation animation = load_animation(path);
        std::vector<FrameBuffer> full(animation.frames);
        std::printf(
            "mode,threshold,frame,ms,compositor_ms,pixels_shaded,layers,layers_rendered,psnr\n");
        const auto run = [&](bool reuse, double threshold) {
            Scene s = scene;
            s.layer_reuse.enabled = reuse;
            s.layer_reuse.threshold = static_cast<float>(threshold);
            s.layer_reuse.budget = budget;
            Renderer r;
            FrameBuffer fb;
            for (int k = 0; k < animation.frames; ++k) {
                FrameBuffer& out = reuse ? fb : full[k];
                const Stats& st = r.render(scene_at_frame(s, animation, k), out);
                const double q = reuse ? psnr(out, full[k]) : INFINITY;
                std::printf("%s,%g,%d,%.3f,%.3f,%llu,%llu,%llu,%.3f\n", reuse ? "reuse" : "full",
                            reuse ? threshold : -1.0, k, st.frame_ms, st.compositor_ms,
                            static_cast<unsigned long long>(st.pixels_shaded),
                            static_cast<unsigned long long>(st.layers),
                            static_cast<unsigned long long>(st.layers_rendered), q);
                if (k == png_frame && !png_dir.empty())
                    write_png(out, reuse ? fmt::format("{}/reuse_{}.png", png_dir, threshold)
                                         : fmt::format("{}/full.png", png_dir));
            }
        };
        run(false, 0);
        for (double t : thresholds) run(true, t);
        // The same frames as one image without layers, for what layering itself costs.
        Scene plain = scene;
        plain.layers.clear();
        for (Object& o : plain.objects) o.layer = 0;
        Renderer r;
        FrameBuffer fb;
        for (int k = 0; k < animation.frames; ++k) {
            const Stats& st = r.render(scene_at_frame(plain, animation, k), fb);
            std::printf("plain,-1,%d,%.3f,0,%llu,1,1,%.3f\n", k, st.frame_ms,
                        static_cast<unsigned long long>(st.pixels_shaded), psnr(fb, full[k]));
            if (k == png_frame && !png_dir.empty())
                write_png(fb, fmt::format("{}/plain.png", png_dir));
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "layer_reuse: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
