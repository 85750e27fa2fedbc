// Texture input (display traversal's data, section 1.16): PNG and JPEG files -> RGBA8 textures
// with their mip chains, and the built-in procedural textures. Files are untrusted: the size is
// checked from the header before texel memory is allocated, and every decoder error, warning or
// truncation becomes a one-line tessera::Error; the C libraries never print or exit.
#include <sys/stat.h>

#include <algorithm>
#include <climits>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

// After <cstdio>: jpeglib.h uses FILE and size_t without declaring them.
#include <fmt/format.h>
#include <jpeglib.h>
#include <png.h>

#include "core/jpeg_error.h"
#include "scene/dds_load.h"
#include "scene/ktx2_load.h"
#include "scene/memory_budget.h"
#include "scene/patterns.h"
#include "tessera/error.h"
#include "tessera/texture.h"

namespace tessera {
namespace {

constexpr std::size_t kMessageSize = 256;
// Chunks other than image data larger than this are refused by libpng (text, ICC profiles).
constexpr png_alloc_size_t kMaxPngChunk = 8u << 20;
// A valid progressive JPEG has about ten scans; thousands of tiny ones only burn time.
constexpr int kMaxJpegScans = 256;

bool size_in_range(unsigned long w, unsigned long h) {
    return w >= 1 && h >= 1 && w <= kMaxTextureSize && h <= kMaxTextureSize;
}

std::string size_message(unsigned long w, unsigned long h) {
    return fmt::format("image size {}x{} is out of range (1..{} texels a side)", w, h,
                       kMaxTextureSize);
}

std::uint32_t big_endian32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
           static_cast<std::uint32_t>(p[2]) << 8 | static_cast<std::uint32_t>(p[3]);
}

// ---- PNG ------------------------------------------------------------------------------------

// Plain data shared with libpng's callbacks, which may longjmp past anything in between.
struct PngContext {
    std::FILE* file;
    char error[kMessageSize];
};

void png_on_error(png_structp png, png_const_charp msg) {
    auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
    std::snprintf(ctx->error, kMessageSize, "%s", msg);
    png_longjmp(png, 1);
}
void png_on_warning(png_structp, png_const_charp) {}

void png_on_read(png_structp png, png_bytep data, std::size_t n) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    if (std::fread(data, 1, n, ctx->file) != n)
        png_error(png, std::ferror(ctx->file) ? "read error" : "the file is truncated");
}

// Reads the header and sets up the conversion of every colour type and depth to RGBA8. Only
// plain data lives here, across the setjmp.
bool png_read_header(png_structp png, png_infop info, PngContext* ctx, png_uint_32* width,
                     png_uint_32* height, std::size_t* row_bytes) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_read_fn(png, ctx, png_on_read);
    png_set_user_limits(png, kMaxTextureSize, kMaxTextureSize);
    png_set_chunk_malloc_max(png, kMaxPngChunk);
    png_read_info(png, info);
    const int colour = png_get_color_type(png, info);
    const int depth = png_get_bit_depth(png, info);
    const bool trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (trns) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_scale_16(png);  // rounds, where strip_16 truncates
    if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if ((colour & PNG_COLOR_MASK_ALPHA) == 0 && !trns) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    *width = png_get_image_width(png, info);
    *height = png_get_image_height(png, info);
    *row_bytes = png_get_rowbytes(png, info);
    return true;
}

bool png_read_pixels(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    return true;
}

// The memory a texture of w x h needs while it is loaded, against the caller's limit.
std::string memory_message(unsigned long w, unsigned long h, std::uint64_t max_bytes) {
    const std::uint64_t need = std::uint64_t{w} * h * memory::kTextureLoadBytesPerTexel;
    if (max_bytes == 0 || need <= max_bytes) return "";
    return fmt::format(
        "an image of {}x{} needs about {} to load, more than the {} left under the "
        "memory limit (--max-memory)",
        w, h, memory::format_bytes(need), memory::format_bytes(max_bytes));
}

// zlib's deflate compresses at most 1032:1 (258-byte matches coded in 2 bits), so the image data
// of a PNG of w x h is at least its filtered size / 1032: a file much shorter than that cannot
// hold the picture it claims, and is refused before the picture's memory is allocated.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::uint64_t png_filtered_bytes(std::uint32_t w, std::uint32_t h, int depth, int colour) {
    const int channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 3 ? 1 : colour == 4 ? 2 : 4;
    const std::uint64_t row_bits = std::uint64_t{w} * static_cast<std::uint64_t>(channels * depth);
    return std::uint64_t{h} * (1 + (row_bits + 7) / 8);
}

// The IHDR's size, read by hand before libpng sees the file, so that the size checks and their
// messages do not depend on libpng's limits. Returns "" or what is wrong.
std::string png_check_ihdr(std::FILE* f, std::uint64_t file_size, std::uint64_t max_bytes) {
    unsigned char head[26];
    if (std::fread(head, 1, sizeof head, f) != sizeof head) return "the file is truncated";
    if (big_endian32(head + 8) != 13 || std::memcmp(head + 12, "IHDR", 4) != 0)
        return "the first chunk is not a valid IHDR";
    const std::uint32_t w = big_endian32(head + 16), h = big_endian32(head + 20);
    if (!size_in_range(w, h)) return size_message(w, h);
    if (std::string m = memory_message(w, h, max_bytes); !m.empty()) return m;
    const std::uint64_t least = png_filtered_bytes(w, h, head[24], head[25]) / kMaxDeflateRatio;
    if (file_size < least)
        return fmt::format("the file ({} bytes) is too short to hold a {}x{} image (at least {})",
                           file_size, w, h, least);
    return "";
}

std::shared_ptr<const Texture> load_png(const std::string& path, std::FILE* f,
                                        std::uint64_t file_size, std::uint64_t max_bytes) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot read PNG: {}", path, why));
    };
    if (const std::string why = png_check_ihdr(f, file_size, max_bytes); !why.empty())
        throw fail(why);
    std::rewind(f);

    PngContext ctx{f, ""};
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, png_on_error, png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    struct Destroy {
        png_structp& png;
        png_infop& info;
        ~Destroy() {
            png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr);
        }
    } destroy{png, info};
    if (!png || !info) throw fail("out of memory");

    png_uint_32 w = 0, h = 0;
    std::size_t row_bytes = 0;
    if (!png_read_header(png, info, &ctx, &w, &h, &row_bytes)) throw fail(ctx.error);
    if (!size_in_range(w, h)) throw fail(size_message(w, h));
    if (row_bytes != static_cast<std::size_t>(w) * 4)
        throw fail(fmt::format("unexpected row of {} bytes after conversion to RGBA8", row_bytes));

    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    std::vector<png_bytep> rows(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = rgba.data() + static_cast<std::size_t>(y) * w * 4;
    if (!png_read_pixels(png, rows.data())) throw fail(ctx.error);
    return Texture::create(path, static_cast<int>(w), static_cast<int>(h), rgba);
}

// ---- JPEG -----------------------------------------------------------------------------------

static_assert(kJpegMessageSize == kMessageSize);

struct JpegProgress {
    jpeg_progress_mgr mgr;  // first, as above
    JpegError* error;
};

void jpeg_on_progress(j_common_ptr cinfo) {
    if (!cinfo->is_decompressor) return;
    const auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
    if (d->input_scan_number <= kMaxJpegScans) return;
    auto* progress = reinterpret_cast<JpegProgress*>(cinfo->progress);
    std::snprintf(progress->error->message, kMessageSize, "more than %d scans", kMaxJpegScans);
    std::longjmp(progress->error->jump, 1);
}

bool jpeg_read_header_of(jpeg_decompress_struct* ci, JpegError* err, JpegProgress* progress,
                         std::FILE* f, bool* created) {
    if (setjmp(err->jump)) return false;
    // A texture that is partly grey is wrong: libjpeg's warnings are errors here.
    ci->err = jpeg_errors_to(*err, true);
    jpeg_create_decompress(ci);
    *created = true;
    progress->mgr.progress_monitor = jpeg_on_progress;
    ci->progress = &progress->mgr;
    jpeg_stdio_src(ci, f);
    jpeg_read_header(ci, TRUE);
    return true;
}

// The decoded rows, in memory that grows (doubling) with the rows decoded, so that a file
// claiming a large picture and holding little data fails before the picture is allocated.
// Plain data across the setjmp: the vector lives in the caller.
struct JpegRows {
    std::vector<std::uint8_t>* rgba;
    std::size_t row_bytes;
};

bool jpeg_read_pixels(jpeg_decompress_struct* ci, JpegError* err, JpegRows out) {
    if (setjmp(err->jump)) return false;
    ci->out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo: grey, YCbCr and RGB to RGBA, alpha 255
    jpeg_start_decompress(ci);
    if (ci->output_components != 4) {
        std::snprintf(err->message, kMessageSize, "unexpected output of %d components",
                      ci->output_components);
        return false;
    }
    std::size_t capacity_rows = 0;
    while (ci->output_scanline < ci->output_height) {
        const std::size_t y = ci->output_scanline;
        if (y == capacity_rows) {
            capacity_rows = std::min<std::size_t>(std::max<std::size_t>(64, 2 * capacity_rows),
                                                  ci->output_height);
            out.rgba->resize(capacity_rows * out.row_bytes);
        }
        JSAMPROW row = out.rgba->data() + y * out.row_bytes;
        jpeg_read_scanlines(ci, &row, 1);
    }
    // Reads on to the end-of-image marker: data after the last row, or a missing end, is an error.
    jpeg_finish_decompress(ci);
    return true;
}

std::shared_ptr<const Texture> load_jpeg(const std::string& path, std::FILE* f,
                                         std::uint64_t max_bytes) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot read JPEG: {}", path, why));
    };
    jpeg_decompress_struct ci{};
    JpegError err{};
    JpegProgress progress{};
    progress.error = &err;
    bool created = false;
    struct Destroy {
        jpeg_decompress_struct& ci;
        bool& created;
        ~Destroy() {
            if (created) jpeg_destroy_decompress(&ci);
        }
    } destroy{ci, created};

    if (!jpeg_read_header_of(&ci, &err, &progress, f, &created)) throw fail(err.message);
    const JDIMENSION w = ci.image_width, h = ci.image_height;
    if (!size_in_range(w, h)) throw fail(size_message(w, h));
    if (std::string m = memory_message(w, h, max_bytes); !m.empty()) throw fail(m);
    // libjpeg's own buffers (a progressive file keeps every coefficient of the picture) within
    // the budget too: past it libjpeg fails instead of allocating.
    if (max_bytes != 0)
        ci.mem->max_memory_to_use = static_cast<long>(std::min<std::uint64_t>(max_bytes, LONG_MAX));
    switch (ci.jpeg_color_space) {
        case JCS_GRAYSCALE:
        case JCS_YCbCr:
        case JCS_RGB: break;
        case JCS_CMYK:
        case JCS_YCCK: throw fail("CMYK JPEG is not supported (convert it to RGB)");
        default:
            throw fail(
                fmt::format("unsupported colour space with {} components", ci.num_components));
    }
    std::vector<std::uint8_t> rgba;
    if (!jpeg_read_pixels(&ci, &err, JpegRows{&rgba, static_cast<std::size_t>(w) * 4}))
        throw fail(err.message);
    if (ci.output_width != w || ci.output_height != h) throw fail("unexpected output size");
    return Texture::create(path, static_cast<int>(w), static_cast<int>(h), rgba);
}

// The decoders read a FILE*, for files and for images held in memory (a glTF buffer or data
// URI) alike, so both go through the same checks.
std::shared_ptr<const Texture> decode_stream(const std::string& name, std::FILE* f,
                                             std::uint64_t size, std::uint64_t max_bytes) {
    // The format from the magic bytes, whatever the extension or MIME type says.
    unsigned char magic[12] = {};
    const std::size_t n = std::fread(magic, 1, sizeof magic, f);
    if (std::ferror(f)) throw Error(fmt::format("{}: read error", name));
    std::rewind(f);
    if (n >= 8 && png_sig_cmp(magic, 0, 8) == 0) return load_png(name, f, size, max_bytes);
    if (n >= 3 && magic[0] == 0xff && magic[1] == 0xd8 && magic[2] == 0xff)
        return load_jpeg(name, f, max_bytes);
    if (n >= 4 && std::memcmp(magic, "DDS ", 4) == 0) return load_dds(name, f, size, max_bytes);
    if (n == sizeof magic && std::memcmp(magic, kKtx2Identifier, sizeof magic) == 0) {
        auto faces = load_ktx2(name, f, size, max_bytes);
        if (faces.size() != 1)
            throw Error(
                fmt::format("{}: a KTX2 cube map is not a 2D texture (a material's "
                            "environment takes it as its cube)",
                            name));
        return faces[0];
    }
    throw Error(fmt::format("{}: {}", name,
                            n == 0 ? "the file is empty" : "not a PNG, JPEG, DDS or KTX2 file"));
}

}  // namespace

std::shared_ptr<const Texture> decode_texture(const std::string& name,
                                              const std::vector<std::uint8_t>& bytes,
                                              std::uint64_t max_bytes) {
    if (bytes.empty()) throw Error(fmt::format("{}: the image is empty", name));
    std::FILE* f = fmemopen(const_cast<std::uint8_t*>(bytes.data()), bytes.size(), "rb");
    if (!f) throw Error(fmt::format("{}: cannot read the image", name));
    struct Close {
        std::FILE* f;
        ~Close() { std::fclose(f); }
    } close{f};
    return decode_stream(name, f, bytes.size(), max_bytes);
}

namespace {

// fn(file, size) on the regular file at `path`, closed afterwards.
template <typename Fn>
auto with_file(const std::string& path, Fn&& fn) {
    // Only regular files: opening a FIFO would wait for a writer, a device could be endless.
    struct stat st {};
    if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
        throw Error(fmt::format("{}: cannot open file", path));
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw Error(fmt::format("{}: cannot open file", path));
    struct Close {
        std::FILE* f;
        ~Close() { std::fclose(f); }
    } close{f};
    return fn(f, static_cast<std::uint64_t>(st.st_size));
}

}  // namespace

std::shared_ptr<const Texture> load_texture(const std::string& path, std::uint64_t max_bytes) {
    return with_file(path, [&](std::FILE* f, std::uint64_t size) {
        return decode_stream(path, f, size, max_bytes);
    });
}

std::vector<std::shared_ptr<const Texture>> load_texture_faces(const std::string& path,
                                                               std::uint64_t max_bytes) {
    return with_file(path, [&](std::FILE* f, std::uint64_t size) {
        std::uint8_t magic[sizeof kKtx2Identifier] = {};
        const std::size_t n = std::fread(magic, 1, sizeof magic, f);
        std::rewind(f);
        if (n == sizeof magic && std::memcmp(magic, kKtx2Identifier, sizeof magic) == 0)
            return load_ktx2(path, f, size, max_bytes);
        return std::vector<std::shared_ptr<const Texture>>{decode_stream(path, f, size, max_bytes)};
    });
}

std::shared_ptr<const Texture> make_procedural_texture(const std::string& pattern, int size) {
    const patterns::PatternFn fn = patterns::find(pattern);
    if (!fn)
        throw Error(fmt::format("{}: unknown procedural texture (expected checker, stone or rings)",
                                pattern));
    if (size < 1 || size > kMaxTextureSize)
        throw Error(fmt::format("{}: procedural texture size must be 1..{}, got {}", pattern,
                                kMaxTextureSize, size));
    // Each texel is the pattern at its centre; row 0 is the top (v near 1), as create() expects.
    const auto n = static_cast<std::size_t>(size);
    std::vector<std::uint8_t> rgba(n * n * 4);
    const float inv = 1.0f / static_cast<float>(size);
    for (int r = 0; r < size; ++r) {
        const float v = (static_cast<float>(size - 1 - r) + 0.5f) * inv;
        for (int x = 0; x < size; ++x) {
            const glm::vec4 c = fn({(static_cast<float>(x) + 0.5f) * inv, v});
            std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(r) * n + x) * 4;
            for (int k = 0; k < 4; ++k)
                p[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
        }
    }
    return Texture::create(pattern, size, size, rgba);
}

}  // namespace tessera
