// Texture files and procedural textures (section 1.16): PNGs of every colour type written here
// byte by byte, JPEGs written with libjpeg, read back texel for texel; and bad input (missing,
// corrupt, truncated, zero-size or huge headers) refused with one clear error naming the file.
#include <cstdio>
#include <string>
#include <vector>

// After <cstdio>: jpeglib.h uses FILE and size_t without declaring them.
#include <gtest/gtest.h>
#include <jpeglib.h>
#include <png.h>
#include <zlib.h>

#include "tessera/error.h"
#include "tessera/texture.h"
#include "test_util.h"

namespace tessera {
namespace {

using Bytes = std::string;

void put32(Bytes& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

// A PNG chunk: length, type, data, CRC-32 of type and data.
Bytes chunk(const char* type, const Bytes& data) {
    Bytes out;
    put32(out, static_cast<std::uint32_t>(data.size()));
    const Bytes body = std::string(type, 4) + data;
    out += body;
    put32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                                                static_cast<uInt>(body.size()))));
    return out;
}

const Bytes kSignature("\x89PNG\r\n\x1a\n", 8);

Bytes ihdr(std::uint32_t w, std::uint32_t h, int depth, int colour_type) {
    Bytes d;
    put32(d, w);
    put32(d, h);
    d += {static_cast<char>(depth), static_cast<char>(colour_type), 0, 0, 0};
    return chunk("IHDR", d);
}

// A whole PNG: rows of raw samples (already packed to the bit depth), each given filter type 0.
Bytes png(int w, int h, int depth, int colour_type, const std::vector<Bytes>& rows,
          const Bytes& plte = "", const Bytes& trns = "") {
    Bytes raw;
    for (const Bytes& r : rows) raw += '\0' + r;
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    Bytes z(size, '\0');
    compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
             static_cast<uLong>(raw.size()));
    z.resize(size);
    Bytes out = kSignature + ihdr(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h),
                                  depth, colour_type);
    if (!plte.empty()) out += chunk("PLTE", plte);
    if (!trns.empty()) out += chunk("tRNS", trns);
    return out + chunk("IDAT", z) + chunk("IEND", "");
}

Bytes bytes(std::initializer_list<int> v) {
    Bytes out;
    for (int b : v) out.push_back(static_cast<char>(b));
    return out;
}

std::uint32_t rgba(int r, int g, int b, int a) {
    return static_cast<std::uint32_t>(r) | static_cast<std::uint32_t>(g) << 8 |
           static_cast<std::uint32_t>(b) << 16 | static_cast<std::uint32_t>(a) << 24;
}

// The file's row `row` (0 = top) is texel row height - 1 - row.
void expect_texels(const Texture& t, const std::vector<std::vector<std::uint32_t>>& rows) {
    ASSERT_EQ(t.height(), static_cast<int>(rows.size()));
    for (std::size_t row = 0; row < rows.size(); ++row) {
        ASSERT_EQ(t.width(), static_cast<int>(rows[row].size()));
        for (std::size_t x = 0; x < rows[row].size(); ++x)
            EXPECT_EQ(t.texel(0, static_cast<int>(x), t.height() - 1 - static_cast<int>(row)),
                      rows[row][x])
                << "file row " << row << ", column " << x;
    }
}

std::shared_ptr<const Texture> load_bytes(const std::string& name, const Bytes& data) {
    return load_texture(write_temp_file(name, data));
}

TEST(TextureLoad, PngRgba8) {
    const auto t =
        load_bytes("a.png", png(3, 2, 8, 6,
                                {bytes({255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0}),
                                 bytes({1, 2, 3, 4, 50, 60, 70, 80, 200, 201, 202, 203})}));
    expect_texels(*t, {{rgba(255, 0, 0, 255), rgba(0, 255, 0, 128), rgba(0, 0, 255, 0)},
                       {rgba(1, 2, 3, 4), rgba(50, 60, 70, 80), rgba(200, 201, 202, 203)}});
}

TEST(TextureLoad, PngRgb8GetsOpaqueAlpha) {
    const auto t = load_bytes(
        "rgb.png",
        png(2, 2, 8, 2, {bytes({10, 20, 30, 40, 50, 60}), bytes({70, 80, 90, 255, 254, 253})}));
    expect_texels(*t, {{rgba(10, 20, 30, 255), rgba(40, 50, 60, 255)},
                       {rgba(70, 80, 90, 255), rgba(255, 254, 253, 255)}});
}

TEST(TextureLoad, PngGreyAndGreyAlpha) {
    const auto g = load_bytes("g.png", png(3, 1, 8, 0, {bytes({0, 128, 255})}));
    expect_texels(*g, {{rgba(0, 0, 0, 255), rgba(128, 128, 128, 255), rgba(255, 255, 255, 255)}});
    const auto ga = load_bytes("ga.png", png(2, 1, 8, 4, {bytes({100, 7, 200, 250})}));
    expect_texels(*ga, {{rgba(100, 100, 100, 7), rgba(200, 200, 200, 250)}});
    // 1-bit grey: 0 black, 1 white; 8 pixels in one byte, most significant first.
    const auto g1 = load_bytes("g1.png", png(8, 1, 1, 0, {bytes({0b10110000})}));
    const std::uint32_t w = rgba(255, 255, 255, 255), k = rgba(0, 0, 0, 255);
    expect_texels(*g1, {{w, k, w, w, k, k, k, k}});
}

TEST(TextureLoad, PngPaletteWithAndWithoutTransparency) {
    const Bytes plte = bytes({255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 8, 7});
    const auto p = load_bytes("p.png", png(4, 1, 8, 3, {bytes({3, 2, 1, 0})}, plte));
    expect_texels(*p, {{rgba(9, 8, 7, 255), rgba(0, 0, 255, 255), rgba(0, 255, 0, 255),
                        rgba(255, 0, 0, 255)}});
    // tRNS gives the first two entries alpha; the rest stay opaque.
    const auto pt =
        load_bytes("pt.png", png(4, 1, 8, 3, {bytes({0, 1, 2, 3})}, plte, bytes({0, 99})));
    expect_texels(
        *pt, {{rgba(255, 0, 0, 0), rgba(0, 255, 0, 99), rgba(0, 0, 255, 255), rgba(9, 8, 7, 255)}});
    // 2-bit indices: four to a byte.
    const auto p2 = load_bytes("p2.png", png(4, 1, 2, 3, {bytes({0b00011011})}, plte));
    expect_texels(*p2, {{rgba(255, 0, 0, 255), rgba(0, 255, 0, 255), rgba(0, 0, 255, 255),
                         rgba(9, 8, 7, 255)}});
}

TEST(TextureLoad, Png16BitRoundsToEightBits) {
    // Samples big-endian; 8-bit value round(v * 255 / 65535): 0x00ff -> 1 (truncation gives 0).
    const auto t =
        load_bytes("16.png", png(2, 1, 16, 6,
                                 {bytes({0x00, 0xff, 0x80, 0x80, 0xff, 0xff, 0x12, 0x34, 0x00, 0x00,
                                         0x7f, 0x7f, 0xab, 0xab, 0xff, 0xff})}));
    expect_texels(*t, {{rgba(1, 128, 255, 0x12), rgba(0, 127, 171, 255)}});
    const auto g = load_bytes("g16.png", png(1, 1, 16, 0, {bytes({0x40, 0x40})}));
    expect_texels(*g, {{rgba(64, 64, 64, 255)}});
}

TEST(TextureLoad, PngInterlacedByLibpng) {
    // Adam7 spreads a 7x5 image over all seven passes.
    const int w = 7, h = 5;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = static_cast<std::uint8_t>(i * 37 + 11);
    const std::string path = make_temp_dir() + "/adam7.png";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_ADAM7,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    std::vector<png_bytep> rows(h);
    for (int y = 0; y < h; ++y) rows[y] = pixels.data() + static_cast<std::size_t>(y) * w * 4;
    png_set_rows(png, info, rows.data());
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    const auto t = load_texture(path);
    std::vector<std::vector<std::uint32_t>> want(h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = rows[y] + x * 4;
            want[y].push_back(rgba(p[0], p[1], p[2], p[3]));
        }
    expect_texels(*t, want);
}

TEST(TextureLoad, FormatComesFromTheBytesNotTheName) {
    const auto t = load_bytes("looks_like.jpg", png(1, 1, 8, 2, {bytes({1, 2, 3})}));
    expect_texels(*t, {{rgba(1, 2, 3, 255)}});
}

// A JPEG written by libjpeg: w x h of one colour (or grey), to memory.
Bytes jpeg(int w, int h, int components, J_COLOR_SPACE space, const std::vector<int>& colour) {
    jpeg_compress_struct ci{};
    jpeg_error_mgr err{};
    ci.err = jpeg_std_error(&err);
    jpeg_create_compress(&ci);
    unsigned char* buf = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&ci, &buf, &size);
    ci.image_width = static_cast<JDIMENSION>(w);
    ci.image_height = static_cast<JDIMENSION>(h);
    ci.input_components = components;
    ci.in_color_space = space;
    jpeg_set_defaults(&ci);
    jpeg_set_quality(&ci, 95, TRUE);
    jpeg_start_compress(&ci, TRUE);
    std::vector<unsigned char> row(static_cast<std::size_t>(w * components));
    for (int x = 0; x < w; ++x)
        for (int c = 0; c < components; ++c)
            row[static_cast<std::size_t>(x * components + c)] =
                static_cast<unsigned char>(colour[static_cast<std::size_t>(c)]);
    while (ci.next_scanline < ci.image_height) {
        JSAMPROW r = row.data();
        jpeg_write_scanlines(&ci, &r, 1);
    }
    jpeg_finish_compress(&ci);
    Bytes out(reinterpret_cast<const char*>(buf), size);
    jpeg_destroy_compress(&ci);
    std::free(buf);
    return out;
}

void expect_colour_near(const Texture& t, int r, int g, int b, int tol) {
    for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x) {
            const std::uint32_t p = t.texel(0, x, y);
            EXPECT_NEAR(static_cast<int>(p & 0xff), r, tol);
            EXPECT_NEAR(static_cast<int>((p >> 8) & 0xff), g, tol);
            EXPECT_NEAR(static_cast<int>((p >> 16) & 0xff), b, tol);
            EXPECT_EQ(p >> 24, 255u);
        }
}

TEST(TextureLoad, JpegRgbAndGrey) {
    const auto t = load_bytes("c.jpg", jpeg(17, 9, 3, JCS_RGB, {200, 60, 30}));
    EXPECT_EQ(t->width(), 17);
    EXPECT_EQ(t->height(), 9);
    expect_colour_near(*t, 200, 60, 30, 4);
    const auto g = load_bytes("g.jpeg", jpeg(8, 8, 1, JCS_GRAYSCALE, {90}));
    expect_colour_near(*g, 90, 90, 90, 2);
}

// Every error names the file first and is one line. (How much memory refusing takes is checked
// in memory_limits_test.cpp; how long it takes is no test's business.)
void expect_refused(const std::string& path, const std::string& what) {
    const std::string msg = error_message([&] { load_texture(path); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(TextureLoadErrors, MissingEmptyAndUnknownFiles) {
    const std::string dir = make_temp_dir();
    expect_refused(dir + "/nothing.png", "cannot open file");
    expect_refused(dir, "cannot open file");  // a folder
    expect_refused(write_file(dir, "empty.png", ""), "empty");
    expect_refused(write_file(dir, "text.png", "hello, world\n"),
                   "not a PNG, JPEG, DDS or KTX2 file");
}

TEST(TextureLoadErrors, CorruptPng) {
    const std::string dir = make_temp_dir();
    // Random bytes after a valid signature.
    Bytes noise = kSignature;
    std::uint32_t s = 12345;
    for (int i = 0; i < 2000; ++i)
        noise.push_back(static_cast<char>((s = s * 1664525u + 1013904223u) >> 24));
    expect_refused(write_file(dir, "noise.png", noise), "cannot read PNG");
    // A valid header followed by random bytes.
    expect_refused(write_file(dir, "noise2.png", kSignature + ihdr(4, 4, 8, 6) + noise.substr(8)),
                   "cannot read PNG");
    // A valid IDAT chunk whose zlib stream is garbage.
    expect_refused(write_file(dir, "zlib.png",
                              kSignature + ihdr(4, 4, 8, 6) + chunk("IDAT", noise.substr(8, 100)) +
                                  chunk("IEND", "")),
                   "cannot read PNG");
    // A flipped bit in the image data: the CRC catches it.
    std::vector<Bytes> rows;
    for (int y = 0; y < 64; ++y) {
        Bytes r;
        for (int x = 0; x < 64 * 4; ++x)
            r.push_back(static_cast<char>((s = s * 1664525u + 1013904223u) >> 24));
        rows.push_back(r);
    }
    const Bytes good = png(64, 64, 8, 6, rows);
    ASSERT_NO_THROW(load_bytes("good.png", good));
    Bytes flipped = good;
    flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
    expect_refused(write_file(dir, "flipped.png", flipped), "cannot read PNG");
    // Truncated in the middle of the image data, and just after the header.
    expect_refused(write_file(dir, "half.png", good.substr(0, good.size() / 2)), "truncated");
    expect_refused(write_file(dir, "head.png", good.substr(0, 33)), "cannot read PNG");
    expect_refused(write_file(dir, "sig.png", good.substr(0, 12)), "truncated");
}

TEST(TextureLoadErrors, PngSizeOutOfRangeBeforeAllocating) {
    const std::string dir = make_temp_dir();
    for (auto [w, h] : {std::pair<std::uint32_t, std::uint32_t>{0, 16},
                        {16, 0},
                        {100000, 100000},
                        {kMaxTextureSize + 1, 1},
                        {0x7fffffff, 0x7fffffff}}) {
        // A header with a correct CRC, then a tiny IDAT: only the size is wrong.
        const Bytes file = kSignature + ihdr(w, h, 8, 6) + chunk("IDAT", "x") + chunk("IEND", "");
        expect_refused(write_file(dir, "big.png", file), "out of range");
    }
}

TEST(TextureLoadErrors, CorruptJpeg) {
    const std::string dir = make_temp_dir();
    const Bytes good = jpeg(64, 48, 3, JCS_RGB, {10, 200, 100});
    ASSERT_NO_THROW(load_bytes("good.jpg", good));
    // Truncated inside the entropy-coded data.
    expect_refused(write_file(dir, "half.jpg", good.substr(0, good.size() / 2)),
                   "cannot read JPEG");
    // The entropy-coded data overwritten by a marker-free pattern.
    Bytes body = good;
    for (std::size_t i = body.size() / 2; i < body.size() - 2; ++i)
        body[i] = static_cast<char>(0x5a);
    expect_refused(write_file(dir, "body.jpg", body), "cannot read JPEG");
    // Only the start of the header.
    expect_refused(write_file(dir, "head.jpg", good.substr(0, 20)), "cannot read JPEG");
    // CMYK is refused by name.
    expect_refused(write_file(dir, "cmyk.jpg", jpeg(8, 8, 4, JCS_CMYK, {0, 0, 0, 0})), "CMYK");
    // A frame header claiming 20000x20000: refused before decoding.
    Bytes big = good;
    const std::size_t sof = big.find("\xff\xc0");
    ASSERT_NE(sof, std::string::npos);
    big[sof + 5] = big[sof + 7] = static_cast<char>(20000 >> 8);
    big[sof + 6] = big[sof + 8] = static_cast<char>(20000 & 0xff);
    expect_refused(write_file(dir, "big.jpg", big), "out of range");
}

TEST(ProceduralTexture, Patterns) {
    const auto c = make_procedural_texture("checker", 64);
    EXPECT_EQ(c->width(), 64);
    EXPECT_EQ(c->levels(), 7);
    // 8x8 squares: texels 0..7 of a row agree, texel 8 differs, and so on.
    for (int x = 0; x < 64; ++x) {
        EXPECT_EQ(c->texel(0, x, 0), c->texel(0, x - x % 8, 0));
        EXPECT_EQ(c->texel(0, x, 3), c->texel(0, x, 0));
        EXPECT_NE(c->texel(0, x, 0), c->texel(0, x, 8));
    }
    EXPECT_NE(c->texel(0, 0, 0), c->texel(0, 8, 0));

    const auto r = make_procedural_texture("rings", 100);
    EXPECT_EQ(r->texel(0, 50, 50), rgba(255, 255, 255, 255));  // the centre is white
    EXPECT_EQ(r->texel(0, 2, 2), rgba(255, 255, 255, 255));    // so is the corner
    const std::uint32_t ring = r->texel(0, 85, 50);            // radius 0.355: red
    EXPECT_GT(ring & 0xff, 200u);
    EXPECT_LT((ring >> 8) & 0xff, 40u);

    const auto s1 = make_procedural_texture("stone", 32), s2 = make_procedural_texture("stone", 32);
    bool grey = true, varied = false;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const std::uint32_t p = s1->texel(0, x, y);
            EXPECT_EQ(p, s2->texel(0, x, y));
            grey = grey && ((p & 0xff) == ((p >> 8) & 0xff));
            varied = varied || p != s1->texel(0, 0, 0);
        }
    EXPECT_TRUE(grey);
    EXPECT_TRUE(varied);

    EXPECT_NE(error_message([] { make_procedural_texture("marble", 16); }).find("marble"),
              std::string::npos);
    EXPECT_NE(error_message([] { make_procedural_texture("checker", 0); }).find("1..16384"),
              std::string::npos);
    EXPECT_NE(error_message([] { make_procedural_texture("checker", 20000); }).find("1..16384"),
              std::string::npos);
}

}  // namespace
}  // namespace tessera
