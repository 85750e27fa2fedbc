// TREC, Talisman's JPEG-like texture codec (docs/textures.md, Compressed textures: TREC): each
// tile against libjpeg's own decode of the same tile written as an ordinary, complete JPEG
// file; quality (PSNR) and size against the quality knob on a photograph; tiles decoded in any
// order and alone; the decoded-block cache's counts; a rendered frame within the codec's error
// of the uncompressed frame, the same for every thread count and chunk size; the scene keys.
// clang-format off
#include <cstdio>  // jpeglib.h needs FILE first
#include <jpeglib.h>
// clang-format on

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>

#include "raster/texture_sample.h"
#include "raster/texture_storage.h"
#include "raster/trec_decode.h"
#include "tessera/error.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

constexpr const char* kPhoto = "/usr/share/assimp/models/IRRMesh/crackedground_1-6.jpg";

std::uint32_t channel(std::uint32_t t, int k) { return (t >> (8 * k)) & 0xFF; }

// A w x h crop of the photograph (cracked ground, assimp-testmodels, BSD-3-clause), from texel
// (100, 100) of its bottom-up texel grid.
std::shared_ptr<const Texture> photo(int w, int h) {
    static const auto full = load_texture(kPhoto);
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k)
                rgba[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4 + k] =
                    static_cast<std::uint8_t>(full->texel(0, x + 100, y + 100) >> (8 * k));
    return Texture::create("photo", w, h, rgba);
}

// Level l of a TREC texture, texel (x, y) at [y * width + x], decoded a tile at a time
// (Texture::texel decodes the texel's whole tile on every call).
std::vector<std::uint32_t> decoded_level(const Texture& t, int l) {
    const Texture::Storage& s = t.storage();
    const int w = t.level_width(l), h = t.level_height(l);
    std::vector<std::uint32_t> out(std::size_t(w) * h);
    for (int ty = 0; ty * 8 < h; ++ty)
        for (int tx = 0; tx * 8 < w; ++tx) {
            std::uint32_t tile[kTrecTexels];
            decode_trec_tile(s, s.trec.first_tile[l] + std::size_t(ty) * ((w + 7) / 8) + tx, tile);
            for (int r = 0; r < 8; ++r)
                for (int c = 0; c < 8; ++c) {
                    const int x = tx * 8 + c, y = h - 1 - (ty * 8 + r);
                    if (x < w && y >= 0) out[std::size_t(y) * w + x] = tile[r * 8 + c];
                }
        }
    return out;
}

// PSNR of level `l` of TREC texture b against a, over R, G, B; and the largest channel error.
double psnr(const Texture& a, const Texture& b, int l, int* max_error = nullptr) {
    double se = 0;
    int worst = 0;
    const int w = a.level_width(l), h = a.level_height(l);
    const std::vector<std::uint32_t> decoded = decoded_level(b, l);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) {
                const int d = int(channel(a.texel(l, x, y), k)) -
                              int(channel(decoded[std::size_t(y) * w + x], k));
                se += double(d) * d;
                worst = std::max(worst, std::abs(d));
            }
    if (max_error) *max_error = worst;
    return 10.0 * std::log10(255.0 * 255.0 / (se / (3.0 * w * h)));
}

// One 8x8 RGB tile as a complete baseline JPEG file (tables, JFIF marker, everything), written
// here with libjpeg's ordinary memory destination and the settings docs/textures.md states:
// quality q, 4:4:4, islow DCT, the standard Huffman tables.
std::vector<std::uint8_t> standalone_jpeg(const std::uint8_t rgb[8][24], int q) {
    jpeg_compress_struct ci{};
    jpeg_error_mgr err{};
    ci.err = jpeg_std_error(&err);
    jpeg_create_compress(&ci);
    unsigned char* out = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&ci, &out, &size);
    ci.image_width = ci.image_height = 8;
    ci.input_components = 3;
    ci.in_color_space = JCS_RGB;
    jpeg_set_defaults(&ci);
    jpeg_set_quality(&ci, q, TRUE);
    for (int c = 0; c < 3; ++c) ci.comp_info[c].h_samp_factor = ci.comp_info[c].v_samp_factor = 1;
    ci.dct_method = JDCT_ISLOW;
    jpeg_start_compress(&ci, TRUE);
    for (int y = 0; y < 8; ++y) {
        JSAMPROW row = const_cast<JSAMPROW>(rgb[y]);
        jpeg_write_scanlines(&ci, &row, 1);
    }
    jpeg_finish_compress(&ci);
    jpeg_destroy_compress(&ci);
    std::vector<std::uint8_t> file(out, out + size);
    std::free(out);
    return file;
}

// libjpeg's decode of a complete file: 8 rows of 8 RGB texels.
std::vector<std::uint8_t> decode_jpeg(const std::vector<std::uint8_t>& file) {
    jpeg_decompress_struct ci{};
    jpeg_error_mgr err{};
    ci.err = jpeg_std_error(&err);
    jpeg_create_decompress(&ci);
    jpeg_mem_src(&ci, file.data(), file.size());
    jpeg_read_header(&ci, TRUE);
    ci.out_color_space = JCS_RGB;
    jpeg_start_decompress(&ci);
    std::vector<std::uint8_t> rgb(8 * 8 * 3);
    while (ci.output_scanline < ci.output_height) {
        JSAMPROW row = rgb.data() + ci.output_scanline * 24;
        jpeg_read_scanlines(&ci, &row, 1);
    }
    jpeg_finish_decompress(&ci);
    jpeg_destroy_decompress(&ci);
    return rgb;
}

// The scan data of a complete JPEG file: after the SOS segment, before EOI.
std::vector<std::uint8_t> scan_data(const std::vector<std::uint8_t>& file) {
    for (std::size_t i = 0; i + 3 < file.size(); ++i)
        if (file[i] == 0xFF && file[i + 1] == 0xDA) {
            const std::size_t start = i + 2 + (std::size_t(file[i + 2]) << 8 | file[i + 3]);
            return {file.begin() + std::ptrdiff_t(start), file.end() - 2};
        }
    return {};
}

// Every tile of levels 0-2 of a 60x44 crop (edge tiles included: texels past the level's edge
// repeat its last column and row) at four qualities: the decoded texels are libjpeg's decode
// of the tile written as a complete JPEG file, bit for bit, and the bytes stored for the tile
// are that file's scan data, byte for byte.
TEST(Trec, EachTileIsTheScanOfAnOrdinaryJpegAndDecodesAsOne) {
    const auto src = photo(60, 44);
    for (int q : {10, 50, 75, 95}) {
        const auto t = Texture::compress(src, TextureFormat::TREC, q);
        ASSERT_EQ(t->format(), TextureFormat::TREC);
        const Texture::Storage& s = t->storage();
        int tiles = 0, wrong_texels = 0, wrong_scans = 0;
        for (int l = 0; l <= 2; ++l) {
            const int w = src->level_width(l), h = src->level_height(l);
            for (int ty = 0; ty * 8 < h; ++ty)
                for (int tx = 0; tx * 8 < w; ++tx, ++tiles) {
                    std::uint8_t rgb[8][24];
                    for (int r = 0; r < 8; ++r)
                        for (int c = 0; c < 8; ++c) {
                            const int x = std::min(tx * 8 + c, w - 1);
                            const int y = h - 1 - std::min(ty * 8 + r, h - 1);  // from the top
                            for (int k = 0; k < 3; ++k)
                                rgb[r][3 * c + k] = std::uint8_t(channel(src->texel(l, x, y), k));
                        }
                    const std::vector<std::uint8_t> file = standalone_jpeg(rgb, q);
                    const std::vector<std::uint8_t> want = decode_jpeg(file);
                    for (int r = 0; r < 8; ++r)
                        for (int c = 0; c < 8; ++c) {
                            const int x = tx * 8 + c, y = h - 1 - (ty * 8 + r);
                            if (x >= w || y < 0) continue;
                            const std::uint32_t got = t->texel(l, x, y);
                            for (int k = 0; k < 3; ++k)
                                wrong_texels += channel(got, k) != want[r * 24 + c * 3 + k];
                            wrong_texels += channel(got, 3) != 255;
                        }
                    const std::size_t i =
                        s.trec.first_tile[l] + std::size_t(ty) * ((w + 7) / 8) + std::size_t(tx);
                    const std::vector<std::uint8_t> stored(
                        s.blocks.begin() + std::ptrdiff_t(s.trec.offset[i]),
                        s.blocks.begin() + std::ptrdiff_t(s.trec.offset[i + 1]));
                    wrong_scans += stored != scan_data(file);
                }
        }
        EXPECT_EQ(tiles, 8 * 6 + 4 * 3 + 2 * 2) << "quality " << q;
        EXPECT_EQ(wrong_texels, 0) << "quality " << q;
        EXPECT_EQ(wrong_scans, 0) << "quality " << q;
    }
}

// Quality and size on a 128x128 crop of the photograph, level 0: PSNR rises with the quality,
// each above a floor set about 1-1.5 dB under what it measures; bits a texel (the tiles' scan data
// and their 4-byte offsets; the tables and headers, once per texture, apart) fall with it.
TEST(Trec, QualityKnobTradesPsnrForBits) {
    const auto src = photo(128, 128);
    const int qualities[] = {25, 50, 75, 95};
    const double floors[] = {27.0, 29.0, 31.5, 40.5};  // measured 28.16, 30.24, 32.60, 41.94
    double last_psnr = 0, last_bits = 0;
    for (int i = 0; i < 4; ++i) {
        const auto t = Texture::compress(src, TextureFormat::TREC, qualities[i]);
        const Texture::Storage& s = t->storage();
        const std::size_t tiles0 = 16 * 16;
        const double bits = 8.0 * (s.trec.offset[tiles0] + 4.0 * tiles0) / (128.0 * 128.0);
        int worst = 0;
        const double p = psnr(*src, *t, 0, &worst);
        std::cout << "[trec] photo 128x128 quality " << qualities[i] << ": " << p << " dB, " << bits
                  << " bits a texel (" << 24.0 / bits << ":1 of RGB), max error " << worst
                  << ", tables + headers " << s.trec.tables.size() + s.trec.header.size()
                  << " bytes\n";
        EXPECT_GT(p, floors[i]) << "quality " << qualities[i];
        EXPECT_GT(p, last_psnr) << "quality " << qualities[i];
        EXPECT_GT(bits, last_bits) << "quality " << qualities[i];
        last_psnr = p;
        last_bits = bits;
    }
}

// Tiles are independent: decoded in a shuffled order they give the same texels as in order,
// and a tile decodes the same with every other tile's bytes overwritten.
TEST(Trec, TilesDecodeInAnyOrderAndAlone) {
    const auto t = Texture::compress(photo(64, 48), TextureFormat::TREC, 75);
    const Texture::Storage& s = t->storage();
    const std::size_t n = s.trec.offset.size() - 1;
    std::vector<std::array<std::uint32_t, kTrecTexels>> in_order(n), shuffled(n);
    for (std::size_t i = 0; i < n; ++i) decode_trec_tile(s, i, in_order[i].data());
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(11));
    for (std::size_t i : order) decode_trec_tile(s, i, shuffled[i].data());
    EXPECT_EQ(shuffled, in_order);
    for (std::size_t i : {std::size_t(0), std::size_t(5), n / 2, n - 1}) {
        Texture::Storage alone = s;
        for (std::size_t b = 0; b < alone.blocks.size(); ++b)
            if (b < s.trec.offset[i] || b >= s.trec.offset[i + 1]) alone.blocks[b] = 0x5A;
        std::array<std::uint32_t, kTrecTexels> got;
        decode_trec_tile(alone, i, got.data());
        EXPECT_EQ(got, in_order[i]) << "tile " << i;
    }
}

// A miss decodes a whole 8x8 tile into the cache: its four 4x4 blocks are then hits, and the
// bytes counted are the tile's scan data and its offset, read from the storage's offsets.
TEST(Trec, DecodedBlockCacheReadsATileOnce) {
    const auto t = Texture::compress(photo(64, 64), TextureFormat::TREC, 75);
    const Texture::Storage& s = t->storage();
    Sampler sm;
    sm.filter = TextureFilter::Nearest;
    SampleCounters c;
    const auto at = [](int i) { return (float(i) + 0.5f) / 64.0f; };
    // Texel rows 63 and 59, columns 0 and 4: the top-left tile's four blocks.
    for (int y : {63, 59})
        for (int x : {0, 4}) {
            const glm::vec4 got = sample(*t, sm, at(x), at(y), 0.0f, c);
            EXPECT_EQ(std::uint32_t(std::lround(got.r * 255)), channel(t->texel(0, x, y), 0));
        }
    EXPECT_EQ(c.blocks.misses, 1u);
    EXPECT_EQ(c.blocks.hits, 3u);
    EXPECT_EQ(c.blocks.bytes_read, s.trec.offset[1] - s.trec.offset[0] + 4u);
    sample(*t, sm, at(8), at(63), 0.0f, c);  // the next tile to the right
    EXPECT_EQ(c.blocks.misses, 2u);
    EXPECT_EQ(c.blocks.bytes_read, s.trec.offset[2] + 8u);
}

// One chunk's cache keeps one decompressor and the tables of the texture it last decoded: two
// textures of different qualities (different tables) sampled in turn through one cache give
// each its own decoded texels, as Texture::texel (a decompressor of its own) decodes them.
TEST(Trec, OneCacheDecodesTexturesOfDifferentTablesInTurn) {
    const auto src = photo(64, 64);
    const auto a = Texture::compress(src, TextureFormat::TREC, 20);
    const auto b = Texture::compress(src, TextureFormat::TREC, 90);
    Sampler sm;
    sm.filter = TextureFilter::Nearest;
    SampleCounters c;
    int wrong = 0;
    for (int k = 0; k < 64; ++k) {
        const int x = (k * 8) % 64, y = (k / 8) * 8;  // a new tile each time, so every read misses
        const float u = (float(x) + 0.5f) / 64.0f, v = (float(y) + 0.5f) / 64.0f;
        for (const Texture* t : {a.get(), b.get()}) {
            const glm::vec4 got = sample(*t, sm, u, v, 0.0f, c);
            for (int ch = 0; ch < 3; ++ch)
                wrong += std::lround(got[ch] * 255) != long(channel(t->texel(0, x, y), ch));
        }
    }
    EXPECT_EQ(c.blocks.misses, 128u);
    EXPECT_EQ(wrong, 0);
}

// With the instrumented model on, each chunk's figures carry the texture bytes its texture
// mapping read (for TREC its tiles'); over the chunks they are the frame's.
TEST(Trec, ChunkFiguresCountEachChunksTileBytes) {
    Scene s = parallel_ambient_scene(96, 64);
    s.materials[0].texture = Texture::compress(photo(64, 64), TextureFormat::TREC, 60);
    s.materials[0].sampler.filter = TextureFilter::Nearest;
    s.objects.push_back(
        {"quad", std::make_shared<const Mesh>(make_plane(1, 1)), glm::mat4(1.0f), 0});
    s.options.counters = true;
    Renderer r;
    FrameBuffer fb;
    const Stats& st = r.render(s, fb);
    ASSERT_EQ(st.chunk_figures.size(), 6u);  // 3 x 2 chunks of 32
    std::uint64_t sum = 0;
    int reading = 0;
    for (const ChunkFigures& c : st.chunk_figures) {
        sum += c.texture_bytes;
        reading += c.texture_bytes > 0;
    }
    EXPECT_GT(st.texture_blocks_decoded, 0u);
    EXPECT_EQ(sum, st.texture_bytes_read);
    EXPECT_EQ(reading, 6);
}

// Each chunk decodes each tile it uses once. A 704x128 noise texture on 128x128 pixels, nearest
// with max_lod 0 (level 0): pixel (px, py) reads texel floor(5.5 (px + 0.5)) across and 127 - py
// up, never at a tile's edge. A chunk's row of pixels crosses 23 tiles, whose four blocks each
// (92) collide in the decoded-block cache's 128 direct-mapped entries, and the next 7 rows
// cross the same tiles again: behind the block cache alone they would be decoded again. The
// tiles each chunk sees are computed here from the layout (tiles row by row from the top,
// docs/textures.md); the chunk's texture bytes must be their scan data and offsets, each once.
TEST(Trec, EachChunkReadsEachOfItsTilesOnce) {
    constexpr int kW = 704, kH = 128, kPixels = 128, kTilesX = kW / 8;
    std::vector<std::uint8_t> rgba(std::size_t(kW) * kH * 4, 255);
    std::uint32_t lcg = 1;
    for (std::size_t i = 0; i < rgba.size(); ++i)
        if (i % 4 != 3) rgba[i] = std::uint8_t((lcg = lcg * 1664525u + 1013904223u) >> 24);
    const auto t =
        Texture::compress(Texture::create("noise", kW, kH, rgba), TextureFormat::TREC, 70);
    Scene s = parallel_ambient_scene(kPixels, kPixels);
    s.materials[0].texture = t;
    s.materials[0].sampler.filter = TextureFilter::Nearest;
    s.materials[0].sampler.max_lod = 0.0f;
    s.objects.push_back(
        {"quad", std::make_shared<const Mesh>(make_plane(1, 1)), glm::mat4(1.0f), 0});
    s.options.counters = true;
    const Texture::Storage& st = t->storage();
    Renderer r;
    FrameBuffer fb;
    const Stats& stats = r.render(s, fb);
    ASSERT_EQ(stats.chunk_figures.size(), 16u);
    std::uint64_t tiles = 0;
    for (int c = 0; c < 16; ++c) {
        std::vector<bool> seen(std::size_t(kTilesX) * (kH / 8), false);
        std::uint64_t bytes = 0, seen_here = 0;
        for (int py = (c / 4) * 32; py < (c / 4) * 32 + 32; ++py)
            for (int px = (c % 4) * 32; px < (c % 4) * 32 + 32; ++px) {
                const int x = int(std::floor(5.5 * (px + 0.5))), y = kH - 1 - py;
                const std::size_t tile = std::size_t((kH - 1 - y) / 8) * kTilesX + x / 8;
                if (seen[tile]) continue;
                seen[tile] = true;
                bytes += st.trec.offset[tile + 1] - st.trec.offset[tile] + 4;
                ++seen_here;
            }
        EXPECT_EQ(stats.chunk_figures[std::size_t(c)].texture_bytes, bytes) << "chunk " << c;
        EXPECT_LE(seen_here, std::uint64_t(kTrecTiles));
        tiles += seen_here;
    }
    EXPECT_EQ(stats.texture_blocks_decoded, tiles);
    EXPECT_GE(tiles, 16u * 4u * 22u);
}

// The decoded tiles change no texel: trilinear samples over a receding footprint (lambda 0 to
// 3, many tiles of four levels) are the same bits through a cache that keeps one decoded tile,
// two, or the chunk's kTrecTiles; keeping fewer only decodes more.
TEST(Trec, DecodedTilesKeptChangeNoTexel) {
    const auto t = Texture::compress(photo(128, 128), TextureFormat::TREC, 50);
    Sampler sm;
    sm.filter = TextureFilter::Trilinear;
    constexpr std::size_t kPixels = 48 * 48;
    auto fields = std::make_unique<FootprintArray<kPixels>>();
    const Footprints run = fields->view();
    for (int j = 0; j < 48; ++j)
        for (int i = 0; i < 48; ++i) {
            TexelFootprint f{};
            f.u = (float(i) + 0.5f) / 48.0f;
            f.v = std::pow((float(j) + 0.5f) / 48.0f, 0.5f);
            f.lambda = 3.0f * float(j) / 47.0f;
            f.taps = 1;
            run.set(static_cast<std::size_t>(j * 48 + i), f);
        }
    std::vector<glm::vec4> want(kPixels);
    SampleCounters full;
    ASSERT_EQ(full.blocks.trec_capacity, kTrecTiles);
    for (std::size_t k = 0; k < kPixels; k += 48)
        sample_run(*t, sm, run.from(k), 48, TextureMode::Replace, want.data() + k, full);
    for (int capacity : {1, 2}) {
        SampleCounters few;
        few.blocks.trec_capacity = capacity;
        std::vector<glm::vec4> got(kPixels);
        for (std::size_t k = 0; k < kPixels; k += 48)
            sample_run(*t, sm, run.from(k), 48, TextureMode::Replace, got.data() + k, few);
        int differ = 0;
        for (std::size_t k = 0; k < kPixels; ++k)
            differ += std::memcmp(&got[k], &want[k], sizeof(glm::vec4)) != 0;
        EXPECT_EQ(differ, 0) << capacity << " tiles kept";
        EXPECT_GT(few.blocks.misses, full.blocks.misses) << capacity << " tiles kept";
        EXPECT_EQ(few.blocks.hits + few.blocks.misses, full.blocks.hits + full.blocks.misses);
    }
}

// A plane receding from the camera, the whole photograph on it twice over, trilinear.
std::string receding_scene(const std::string& format) {
    return R"({"viewport": {"width": 120, "height": 80},
        "camera": {"look_at": {"eye": [0, 0.7, 2.2], "target": [0, 0, -0.5], "up": [0, 1, 0],
                               "fovy": 50, "near": 0.1, "far": 20}},
        "lights": [{"type": "ambient", "colour": [1, 1, 1]}],
        "textures": [{"name": "t", "file": ")" +
           std::string(kPhoto) + R"(", "filter": "trilinear", "mode": "replace", )" + format +
           R"(}],
        "materials": [{"name": "m", "texture": "t"}],
        "objects": [{"name": "ground", "material": "m", "mesh": {
            "positions": [[-1, 0, 1], [1, 0, 1], [1, 0, -3], [-1, 0, -3]],
            "texcoords": [[0, 0], [2, 0], [2, 4], [0, 4]], "triangles": [[0, 1, 2], [0, 2, 3]]}}]})";
}

// Through the pipeline, every pixel is a convex combination (trilinear weights, coverage) of
// texels at the same places in both textures, so it differs from the rgba8 frame's by at most
// the codec's largest texel error over the levels (measured here from the texels), plus 1 for
// rounding; it is bit for bit the frame of an rgba8 texture holding the decoded texels; and it is
// the same for every chunk size and thread count.
TEST(Trec, RenderIsWithinTheCodecErrorOfTheUncompressedRender) {
    const std::string dir = make_temp_dir();
    const Scene plain =
        load_scene(write_file(dir, "rgba8.json", receding_scene(R"("format": "rgba8")")));
    const Scene trec = load_scene(
        write_file(dir, "trec.json", receding_scene(R"("format": "trec", "trec_quality": 50)")));
    const Texture& t = *trec.materials.back().texture;
    ASSERT_EQ(t.format(), TextureFormat::TREC);
    const auto src = load_texture(kPhoto);
    int codec_error = 0;
    for (int l = 0; l < t.levels(); ++l) {
        int e = 0;
        psnr(*src, t, l, &e);
        codec_error = std::max(codec_error, e);
    }
    const FrameBuffer a = render_at(plain, 32, 1), b = render_at(trec, 32, 1);
    int worst = 0;
    double se = 0;
    std::size_t textured = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
        worst = std::max(worst, d);
        if (i % 4 != 3) se += double(d) * d;
        textured += i % 4 == 0 && a.depth[i / 4] < 1.0f;
    }
    const double frame_psnr = 10.0 * std::log10(255.0 * 255.0 / (se / (0.75 * a.rgba.size())));
    std::cout << "[trec] receding plane, quality 50: frame PSNR " << frame_psnr
              << " dB, max pixel error " << worst << ", codec's max texel error " << codec_error
              << "\n";
    EXPECT_GT(textured, a.rgba.size() / 16);  // a quarter of the pixels at least
    EXPECT_GT(worst, 0);                      // the codec is lossy: the frames do differ
    EXPECT_LE(worst, codec_error + 1);
    // Sampled through the decoded-block cache, the TREC texture is filtered exactly as an
    // uncompressed texture holding its decoded texels at every level would be.
    auto storage = allocate_storage(t.width(), t.height());
    for (int l = 0; l < t.levels(); ++l) {
        const std::vector<std::uint32_t> d = decoded_level(t, l);
        for (int y = 0; y < t.level_height(l); ++y)
            for (int x = 0; x < t.level_width(l); ++x)
                storage->at(l, x, y) = d[std::size_t(y) * t.level_width(l) + x];
    }
    Scene as_rgba8 = plain;
    as_rgba8.materials.back().texture =
        std::make_shared<const Texture>("decoded", t.width(), t.height(), std::move(storage));
    EXPECT_EQ(render_at(as_rgba8, 32, 1).rgba, b.rgba);
    for (int chunk : {8, 16, 64})
        for (int threads : {1, 2, 7})
            ASSERT_EQ(render_at(trec, chunk, threads).rgba, b.rgba)
                << "chunk " << chunk << " threads " << threads;
}

// The scene keys: "format": "trec" with "trec_quality" 1..100; a quality out of range, of the
// wrong type or beside another format is refused in one line naming the key.
TEST(Trec, SceneKeysChooseItAndBadValuesAreRefused) {
    const auto scene = [](const std::string& texture) {
        return R"({"viewport": {"width": 16, "height": 16},
            "textures": [{"name": "t", "procedural": "stone", "size": 32, )" +
               texture + R"(}],
            "materials": [{"name": "m", "texture": "t"}],
            "objects": [{"mesh": {"generator": "plane"}, "material": "m"}]})";
    };
    const Scene s = load_scene(write_temp_file("trec.json", scene(R"("format": "trec")")));
    ASSERT_EQ(s.materials.back().texture->format(), TextureFormat::TREC);
    EXPECT_EQ(s.materials.back().texture->storage().trec.quality, kDefaultTrecQuality);
    const Scene s9 =
        load_scene(write_temp_file("trec9.json", scene(R"("format": "trec", "trec_quality": 9)")));
    EXPECT_EQ(s9.materials.back().texture->storage().trec.quality, 9);
    const auto refused = [&](const std::string& texture, const std::string& want) {
        const std::string path = write_temp_file("bad_trec.json", scene(texture));
        const std::string m = error_message([&] { load_scene(path); });
        EXPECT_NE(m.find(path + ": textures[0]." + want), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    };
    refused(R"("format": "trec", "trec_quality": 0)", "trec_quality");
    refused(R"("format": "trec", "trec_quality": 101)", "trec_quality");
    refused(R"("format": "trec", "trec_quality": "high")", "trec_quality");
    refused(R"("format": "trec", "trec_quality": 50.5)", "trec_quality");
    refused(R"("format": "bc1", "trec_quality": 50)", "trec_quality: applies to");
    refused(R"("trec_quality": 50)", "trec_quality: applies to");
    refused(R"("format": "trex")", "format: unknown value 'trex'");
}

// TREC holds no alpha: a texture with a texel of alpha below 255 is refused, naming it.
TEST(Trec, TransparentTexturesAreRefused) {
    std::vector<std::uint8_t> rgba(16 * 16 * 4, 255);
    rgba[4 * 37 + 3] = 128;
    const auto src = Texture::create("glass", 16, 16, rgba);
    const std::string m = error_message([&] { Texture::compress(src, TextureFormat::TREC, 75); });
    EXPECT_NE(m.find("glass: cannot encode as trec: texel (5, 13) of level 0 has alpha 128"),
              std::string::npos)
        << m;
    EXPECT_EQ(Texture::compress(
                  Texture::create("opaque", 16, 16, std::vector<std::uint8_t>(16 * 16 * 4, 255)),
                  TextureFormat::TREC)
                  ->format(),
              TextureFormat::TREC);
}

}  // namespace
}  // namespace tessera
