// The golden model against the float pipeline (docs/fixed-point.md): each scene rendered both
// ways, and per scene the largest difference of a channel (8-bit units), the PSNR of the fixed
// image against the float one, the pixels that differ at all and those differing by more than
// `bound`. Scenes: gallery:NAME or scene files; Phong shading is replaced by Fast Phong, or by
// Gouraud where fixed arithmetic refuses Fast Phong too (its lights or model), and the row says so.
// --filter and --lod set every texture's filter and level-of-detail rule.
//   fixed_compare [--size WxH] [--bound N] [--antialias MODE] [--filter F] [--lod RULE] SCENE...
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "tessera/tessera.h"

using namespace tessera;

int main(int argc, char** argv) {
    int w = 320, h = 240, bound = 1;
    std::string aa, filter, lod;
    std::vector<std::string> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc)
            std::sscanf(argv[++i], "%dx%d", &w, &h);
        else if (a == "--bound" && i + 1 < argc)
            bound = std::atoi(argv[++i]);
        else if (a == "--antialias" && i + 1 < argc)
            aa = argv[++i];
        else if (a == "--filter" && i + 1 < argc)
            filter = argv[++i];
        else if (a == "--lod" && i + 1 < argc)
            lod = argv[++i];
        else
            inputs.push_back(a);
    }
    std::printf("| scene | size | max abs diff | PSNR (dB) | pixels differing | beyond %d |\n",
                bound);
    std::printf("|---|---|---|---|---|---|\n");
    for (const std::string& in : inputs) {
        Scene s;
        if (in.rfind("gallery:", 0) == 0) {
            for (GalleryScene& g : gallery(w, h))
                if (g.name == in.substr(8)) s = std::move(g.scene);
        } else {
            LoadOptions lo;
            lo.width = w;
            lo.height = h;
            s = load_scene(in, lo);
        }
        const auto per_pixel = [](Shading x) {
            return x == Shading::Phong || x == Shading::FastPhong;
        };
        // Per-pixel lighting as Fast Phong where the golden model takes it, else Gouraud.
        const auto replace = [&](Shading by) {
            bool replaced = false;
            if (per_pixel(s.options.shading)) s.options.shading = by, replaced = true;
            for (Material& m : s.materials)
                if (m.shading && per_pixel(*m.shading)) m.shading = by, replaced = true;
            return replaced;
        };
        if (!aa.empty()) s.options.antialias = *parse_antialias(aa);
        for (Material& m : s.materials) {
            if (!filter.empty()) m.sampler.filter = *parse_texture_filter(filter);
            if (!lod.empty()) m.sampler.lod = *parse_lod_rule(lod);
        }
        const char* mark = replace(Shading::FastPhong) ? " (fast_phong)" : "";
        Renderer r;
        FrameBuffer f, x;
        s.options.arithmetic = Arithmetic::Fixed;
        try {
            r.render(s, x);
        } catch (const Error&) {
            if (!replace(Shading::Gouraud)) throw;
            mark = " (gouraud)";
            r.render(s, x);
        }
        s.options.arithmetic = Arithmetic::Float;
        r.render(s, f);
        int worst = 0;
        std::size_t differ = 0, beyond = 0;
        double se = 0;
        for (std::size_t p = 0; p < f.rgba.size() / 4; ++p) {
            int d = 0;
            for (int c = 0; c < 3; ++c) {
                const int e = std::abs(int(f.rgba[p * 4 + c]) - int(x.rgba[p * 4 + c]));
                d = std::max(d, e);
                se += double(e) * e;
            }
            worst = std::max(worst, d);
            differ += d > 0;
            beyond += d > bound;
        }
        const double mse = se / (3.0 * double(f.rgba.size() / 4));
        const double psnr = mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
        std::printf("| %s%s | %dx%d | %d | %.1f | %zu | %zu |\n", in.c_str(), mark, s.width,
                    s.height, worst, psnr, differ, beyond);
    }
    return 0;
}
