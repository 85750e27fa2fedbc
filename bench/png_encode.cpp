// tessera's PNG encoder against libpng with the same settings (level 1, every row Paeth, zlib's
// run-length strategy), on the RGBA8 images of the given PNG files: milliseconds of an encode
// (the best of --rounds, default 5, libpng and the bands alternated) and the files' sizes; the
// bands at 1 thread and at every core (docs/benchmarks.md, "PNG encoding in bands").
//   png_encode [--rounds N] IMAGE.png...
#include <png.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/png_encode.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void append(png_structp png, png_bytep data, png_size_t n) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + n);
}
void no_flush(png_structp) {}

std::vector<std::uint8_t> libpng_encode(const std::vector<std::uint8_t>& rgba, int w, int h) {
    std::vector<std::uint8_t> out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        std::fprintf(stderr, "png_encode: libpng failed\n");
        std::exit(1);
    }
    png_set_write_fn(png, &out, append, no_flush);
    png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
    png_set_compression_strategy(png, Z_RLE);
    png_write_info(png, info);
    for (int y = 0; y < h; ++y)
        png_write_row(png, const_cast<std::uint8_t*>(rgba.data()) + std::size_t(y) * w * 4);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    int rounds = 5;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--rounds" && i + 1 < argc)
            rounds = std::max(1, std::atoi(argv[++i]));
        else
            files.push_back(a);
    }
    const int cores = tbb::info::default_concurrency();
    std::printf(
        "| image | libpng (ms / bytes) | bands, 1 thread (ms) | bands, %d threads (ms / "
        "bytes) |\n|---|---|---|---|\n",
        cores);
    for (const std::string& file : files) {
        png_image img{};
        img.version = PNG_IMAGE_VERSION;
        if (!png_image_begin_read_from_file(&img, file.c_str())) {
            std::fprintf(stderr, "png_encode: %s: %s\n", file.c_str(), img.message);
            return 2;
        }
        img.format = PNG_FORMAT_RGBA;
        std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(img));
        png_image_finish_read(&img, nullptr, rgba.data(), 0, nullptr);
        const int w = int(img.width), h = int(img.height);
        double best[3] = {1e30, 1e30, 1e30};
        std::size_t size[2] = {0, 0};
        for (int r = 0; r < rounds; ++r) {
            auto t0 = Clock::now();
            size[0] = libpng_encode(rgba, w, h).size();
            best[0] = std::min(best[0], ms_since(t0));
            for (int k = 1; k <= 2; ++k) {
                tbb::task_arena(k == 1 ? 1 : cores).execute([&] {
                    t0 = Clock::now();
                    size[1] = tessera::encode_png(w, h, 8, 4, rgba.data(), w * 4).size();
                    best[k] = std::min(best[k], ms_since(t0));
                });
            }
        }
        std::printf("| %s (%dx%d) | %.1f / %zu | %.1f | %.1f / %zu |\n", file.c_str(), w, h,
                    best[0], size[0], best[1], best[2], size[1]);
    }
    return 0;
}
