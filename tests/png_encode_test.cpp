// The PNG encoder in bands (core/png_encode.cpp), decoded by libpng: every sample back as it was
// for each bit depth and channel count, at sizes of one pixel, one row and many bands; the same
// bytes at every thread count.
#include <gtest/gtest.h>
#include <png.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

#include "core/png_encode.h"

namespace tessera {
namespace {

struct Decoded {
    int width = 0, height = 0, bit_depth = 0, channels = 0;
    std::vector<std::uint8_t> samples;  // 16-bit ones in native order
    std::string error;
};

struct Reader {
    const std::vector<std::uint8_t>* file;
    std::size_t at = 8;
};

void on_error(png_structp png, png_const_charp msg) {
    *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
    png_longjmp(png, 1);
}

void read_bytes(png_structp png, png_bytep out, png_size_t n) {
    Reader& r = *static_cast<Reader*>(png_get_io_ptr(png));
    if (r.at + n > r.file->size()) png_error(png, "read past the end");
    std::memcpy(out, r.file->data() + r.at, n);
    r.at += n;
}

// libpng's low-level reader: no conversion but 16-bit samples to native order.
Decoded decode(const std::vector<std::uint8_t>& file) {
    Decoded d;
    if (file.size() < 8 || png_sig_cmp(file.data(), 0, 8) != 0) {
        d.error = "no PNG signature";
        return d;
    }
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d.error, on_error, nullptr);
    png_infop info = png_create_info_struct(png);
    Reader r{&file};
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png)) == 0) {
        png_set_read_fn(png, &r, read_bytes);
        png_set_sig_bytes(png, 8);
        png_read_info(png, info);
        d.width = static_cast<int>(png_get_image_width(png, info));
        d.height = static_cast<int>(png_get_image_height(png, info));
        d.bit_depth = png_get_bit_depth(png, info);
        d.channels = png_get_channels(png, info);
        if (d.bit_depth == 16) png_set_swap(png);
        const std::size_t row = png_get_rowbytes(png, info);
        d.samples.resize(row * static_cast<std::size_t>(d.height));
        for (int y = 0; y < d.height; ++y) rows.push_back(d.samples.data() + row * y);
        png_read_image(png, rows.data());
        png_read_end(png, nullptr);
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return d;
}

// Samples of a w x h image: a smooth ramp with noise in it (runs and no runs for the deflater).
std::vector<std::uint8_t> image(int w, int h, int channels, int bytes) {
    std::vector<std::uint8_t> v(static_cast<std::size_t>(w) * h * channels * bytes);
    std::uint32_t seed = 12345;
    for (std::size_t i = 0; i < v.size(); ++i) {
        seed = seed * 1664525u + 1013904223u;
        const std::size_t pixel = i / static_cast<std::size_t>(channels * bytes);
        const bool noisy = (pixel / 97) % 3 == 0;
        v[i] = static_cast<std::uint8_t>(noisy ? seed >> 24 : (pixel % w) + i % 7);
    }
    return v;
}

TEST(PngEncode, LibpngDecodesEverySampleBack) {
    struct Case {
        int w, h, bit_depth, channels;
    };
    for (const Case c :
         {Case{1, 1, 8, 4}, Case{3, 2, 8, 4}, Case{1000, 1, 8, 3}, Case{1, 700, 8, 1},
          Case{7, 40000, 8, 4}, Case{5, 7, 16, 1}, Case{333, 900, 16, 3}, Case{1920, 1080, 8, 4}}) {
        const int bytes = c.bit_depth / 8;
        const std::vector<std::uint8_t> px = image(c.w, c.h, c.channels, bytes);
        const std::size_t row = static_cast<std::size_t>(c.w) * c.channels * bytes;
        const std::vector<std::uint8_t> file =
            encode_png(c.w, c.h, c.bit_depth, c.channels, px.data(), row);
        const Decoded d = decode(file);
        const std::string what = std::to_string(c.w) + "x" + std::to_string(c.h) + " " +
                                 std::to_string(c.bit_depth) + "-bit, " +
                                 std::to_string(c.channels) + " channels";
        ASSERT_EQ(d.error, "") << what;
        EXPECT_EQ(d.width, c.w) << what;
        EXPECT_EQ(d.height, c.h) << what;
        EXPECT_EQ(d.bit_depth, c.bit_depth) << what;
        EXPECT_EQ(d.channels, c.channels) << what;
        EXPECT_TRUE(d.samples == px) << what;
    }
    // The tall and the 1080p images are many bands: the concatenated stream is what is checked.
    EXPECT_GE(40000 / png_band_rows(7 * 4 + 1), 3);
    EXPECT_GE(1080 / png_band_rows(1920 * 4 + 1), 3);
}

TEST(PngEncode, RowsApartFromTheirWidthAreRead) {
    // A row padded to 16 bytes: only its first w * 4 are the image's.
    const int w = 3, h = 5;
    std::vector<std::uint8_t> px(16 * h, 0xee);
    std::vector<std::uint8_t> want;
    for (int y = 0; y < h; ++y)
        for (int i = 0; i < w * 4; ++i) {
            px[static_cast<std::size_t>(y * 16 + i)] = static_cast<std::uint8_t>(y * 40 + i);
            want.push_back(static_cast<std::uint8_t>(y * 40 + i));
        }
    const Decoded d = decode(encode_png(w, h, 8, 4, px.data(), 16));
    ASSERT_EQ(d.error, "");
    EXPECT_TRUE(d.samples == want);
    // Stored bottom row first (OpenGL's order), read with a negative stride: rows reversed.
    const Decoded up = decode(encode_png(w, h, 8, 4, px.data() + 16 * (h - 1), -16));
    ASSERT_EQ(up.error, "");
    for (int y = 0; y < h; ++y)
        EXPECT_TRUE(std::equal(up.samples.begin() + y * w * 4, up.samples.begin() + (y + 1) * w * 4,
                               want.begin() + (h - 1 - y) * w * 4))
            << "row " << y;
}

TEST(PngEncode, SameBytesAtEveryThreadCount) {
    const std::vector<std::uint8_t> px = image(640, 480, 4, 1);
    std::vector<std::uint8_t> one, two, three;
    tbb::task_arena(1).execute([&] { one = encode_png(640, 480, 8, 4, px.data(), 640 * 4); });
    tbb::task_arena(2).execute([&] { two = encode_png(640, 480, 8, 4, px.data(), 640 * 4); });
    tbb::task_arena(3).execute([&] { three = encode_png(640, 480, 8, 4, px.data(), 640 * 4); });
    EXPECT_TRUE(one == two);
    EXPECT_TRUE(one == three);
}

}  // namespace
}  // namespace tessera
