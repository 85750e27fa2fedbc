// The differential tests' shared helpers (differential.h).
#include "differential.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace tessera::reference {

namespace fs = std::filesystem;

namespace {

fs::path artefact_dir() {
    const char* env = std::getenv("TESSERA_REFERENCE_OUT");
    fs::path dir = env && *env ? fs::path(env) : fs::temp_directory_path() / "tessera_reference";
    fs::create_directories(dir);
    return dir;
}

}  // namespace

Scene load(const std::string& name) {
    LoadOptions lo;
    lo.width = kWidth;
    lo.height = kHeight;
    return load_scene(std::string(TESSERA_REFERENCE_SCENES) + "/" + name + ".json", lo);
}

Scene gl_profile(const Scene& in) {
    Scene s = in;
    Options o;
    o.chunk_size = in.options.chunk_size;
    o.clip = in.options.clip;
    o.shading = in.options.shading;
    o.depth_func = in.options.depth_func;
    o.cull = in.options.cull;
    o.profile = Profile::GL;
    s.options = o;
    return s;
}

Comparison render_and_compare(const Scene& scene, const std::string& label, FrameBuffer* ours_out,
                              const ReferenceOptions& ro, FrameBuffer* reference_out) {
    Scene s = scene;
    s.options.threads = 1;  // ctest runs tests side by side; the image is the same for any count
    Renderer renderer;
    FrameBuffer ours;
    renderer.render(s, ours);
    const FrameBuffer ref = render_reference(s, ro);
    const Comparison c = compare(ours, ref);
    // The figures docs/testing.md quotes.
    std::cout << fmt::format(
        "[reference] {}: PSNR {:.2f} dB, {} of {} pixels over 2/255, largest "
        "difference {}\n",
        label, c.psnr, c.over, c.pixels, c.max_difference);
    if (ours_out) *ours_out = ours;
    if (reference_out) *reference_out = ref;
    return c;
}

void expect_within(const Scene& scene, const std::string& label, Threshold t,
                   const ReferenceOptions& ro, FrameBuffer* reference_out) {
    FrameBuffer ours;
    const Comparison c = render_and_compare(scene, label, &ours, ro, reference_out);
    const bool ok = c.psnr >= t.min_psnr && c.over_fraction() <= t.max_over;
    EXPECT_GE(c.psnr, t.min_psnr) << label;
    EXPECT_LE(c.over_fraction(), t.max_over) << label << ": " << c.over << " pixels over 2/255";
    // With TESSERA_REFERENCE_OUT set, every comparison leaves its images (to look at them).
    const char* keep = std::getenv("TESSERA_REFERENCE_OUT");
    if (!ok || (keep && *keep)) {
        Scene s = scene;
        s.options.threads = 1;
        const FrameBuffer ref = render_reference(s, ro);
        std::string stem = label;
        for (char& ch : stem)
            if (ch == '/' || ch == ' ' || ch == ':') ch = '_';
        const fs::path dir = artefact_dir();
        write_png(ours, (dir / (stem + ".tessera.png")).string());
        write_png(ref, (dir / (stem + ".llvmpipe.png")).string());
        write_png(difference_image(ours, ref), (dir / (stem + ".diff.png")).string());
        if (!ok)
            ADD_FAILURE() << "images written to " << (dir / stem).string()
                          << ".{tessera,llvmpipe,diff}.png";
    }
}

Scene constant_colours(const Scene& in) {
    return unlit_triangles(in, [](std::uint32_t id) {
        const std::uint32_t h = (id + 1) * 2654435761u;
        return glm::vec4(float(h & 255) / 255.0f, float((h >> 8) & 255) / 255.0f,
                         float((h >> 16) & 255) / 255.0f, 1.0f);
    });
}

Scene gallery_scene(const std::string& name) {
    for (GalleryScene& g : gallery(kWidth, kHeight))
        if (g.name == name) return gl_profile(g.scene);
    throw Error("no gallery scene " + name);
}

}  // namespace tessera::reference
