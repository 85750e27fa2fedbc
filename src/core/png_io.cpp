// PNG output through libpng. The image goes to a temporary file that is renamed into place only
// when complete, so a failed write never leaves a half-written PNG behind.
#include <png.h>

#include <csetjmp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/error.h"
#include "tessera/renderer.h"

namespace tessera {
namespace {

// libpng reports errors by longjmp; this function keeps only plain data in scope across the
// setjmp, and returns false with the message in `error` (a buffer of 256 bytes).
void on_png_error(png_structp png, png_const_charp msg) {
    char* error = static_cast<char*>(png_get_error_ptr(png));
    std::snprintf(error, 256, "%s", msg);
    png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

bool write_image(png_structp png, png_infop info, std::FILE* f, const FrameBuffer& fb) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(fb.width), static_cast<png_uint_32>(fb.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 3);  // fast: renders are written often, read rarely
    png_write_info(png, info);
    for (int y = 0; y < fb.height; ++y)
        png_write_row(png, fb.rgba.data() + static_cast<std::size_t>(y) * fb.width * 4);
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

void write_png(const FrameBuffer& fb, const std::string& path) {
    if (fb.width <= 0 || fb.height <= 0 ||
        fb.rgba.size() != static_cast<std::size_t>(fb.width) * fb.height * 4)
        throw Error(fmt::format("{}: frame buffer is empty or inconsistent", path));
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    char error[256] = "";
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    std::string failure;
    if (!png || !info) failure = "out of memory";
    else if (!write_image(png, info, f, fb)) failure = error;
    png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
    const bool closed = std::fclose(f) == 0;
    if (failure.empty() && !closed) failure = std::strerror(errno);
    std::error_code ec;
    if (failure.empty()) {
        std::filesystem::rename(tmp, path, ec);
        if (ec) failure = ec.message();
    }
    if (!failure.empty()) {
        std::filesystem::remove(tmp, ec);
        throw Error(fmt::format("{}: cannot write PNG: {}", path, failure));
    }
}

}  // namespace tessera
