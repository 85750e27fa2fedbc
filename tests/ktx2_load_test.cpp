// KTX 2.0 files (scene/ktx2_load.h): files the test writes byte by byte from the specification's
// layout (identifier, header, index, level index, levels smallest first at aligned offsets), not
// by the reader's code: every level kept as the file gives it, row order, the chain completed
// past the file's levels, BC1/BC3/BC7 blocks whose texels the formats' specifications give,
// cube maps' faces in order; and malformed variants, each refused in one line naming the file.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/environment_read.h"
#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

using Bytes = std::vector<std::uint8_t>;

void put32(Bytes& b, std::size_t at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) b[at + k] = std::uint8_t(v >> (8 * k));
}
void put64(Bytes& b, std::size_t at, std::uint64_t v) {
    put32(b, at, std::uint32_t(v));
    put32(b, at + 4, std::uint32_t(v >> 32));
}

// A KTX 2.0 file: section 3 of the specification. `levels[l]` holds level l's images, every
// face of it one after the other. The data format descriptor is a lone dfdTotalSize (the reader
// does not interpret it); the levels are stored smallest first, each at a multiple of `align`.
struct Ktx2 {
    std::uint32_t vk = 37, type_size = 1, width = 4, height = 4, depth = 0, layers = 0, faces = 1;
    std::uint32_t level_count = 1, scheme = 0;
    std::vector<Bytes> levels;
    std::uint32_t align = 16;

    Bytes bytes() const {
        const std::uint32_t n = std::max<std::uint32_t>(1, level_count);
        Bytes b(80 + 24 * std::size_t(n), 0);
        const std::uint8_t id[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                     0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
        std::memcpy(b.data(), id, 12);
        const std::uint32_t header[9] = {vk,     type_size, width,       height, depth,
                                         layers, faces,     level_count, scheme};
        for (int k = 0; k < 9; ++k) put32(b, 12 + 4 * k, header[k]);
        put32(b, 48, std::uint32_t(b.size()));  // dfdByteOffset
        put32(b, 52, 4);                        // dfdByteLength
        b.resize(b.size() + 4);
        put32(b, b.size() - 4, 4);
        for (std::uint32_t l = n; l-- > 0;) {
            while (b.size() % align) b.push_back(0);
            const Bytes& d = l < levels.size() ? levels[l] : Bytes{};
            put64(b, 80 + 24 * l, b.size());
            put64(b, 80 + 24 * l + 8, d.size());
            put64(b, 80 + 24 * l + 16, d.size());
            b.insert(b.end(), d.begin(), d.end());
        }
        return b;
    }
};

std::string write(const std::string& name, const Bytes& b) {
    static const std::string dir = make_temp_dir();
    return write_file(dir, name, std::string(b.begin(), b.end()));
}

// w x h RGBA8 texels, row 0 the top: texel (x, row) = (seed + x, 10 * row, level marker, 255).
Bytes rgba_image(int w, int h, int seed) {
    Bytes b;
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x)
            b.insert(b.end(), {std::uint8_t(seed + x), std::uint8_t(10 * row),
                               std::uint8_t(40 * seed), 255});
    return b;
}

std::uint32_t rgba(int r, int g, int b, int a) {
    return std::uint32_t(r | g << 8 | b << 16 | a << 24);
}

TEST(Ktx2Files, Rgba8EveryLevelAsTheFileGivesItTopRowFirst) {
    // 8x4 with its whole chain 8x4, 4x2, 2x1, 1x1; each level unlike a filter of the one before.
    Ktx2 k;
    k.width = 8;
    k.height = 4;
    k.level_count = 4;
    k.align = 4;
    for (int l = 0; l < 4; ++l)
        k.levels.push_back(rgba_image(std::max(1, 8 >> l), std::max(1, 4 >> l), l + 1));
    const std::string path = write("rgba8.ktx2", k.bytes());
    const auto t = load_texture(path);
    ASSERT_EQ(t->format(), TextureFormat::RGBA8);
    ASSERT_EQ(t->levels(), 4);
    for (int l = 0; l < 4; ++l) {
        const int w = t->level_width(l), h = t->level_height(l);
        for (int row = 0; row < h; ++row)
            for (int x = 0; x < w; ++x)  // texel y = 0 is the bottom: the file's last row
                EXPECT_EQ(t->texel(l, x, h - 1 - row), rgba(l + 1 + x, 10 * row, 40 * (l + 1), 255))
                    << "level " << l << " (" << x << ", " << row << ")";
    }
}

TEST(Ktx2Files, LevelsPastTheFilesAreFilteredFromItsLast) {
    // levelCount 2 of a chain of 4: levels 2 and 3 are the box filter of level 1, here a
    // constant, which every level of the filter keeps exactly.
    Ktx2 k;
    k.width = 8;
    k.height = 4;
    k.level_count = 2;
    k.levels.push_back(rgba_image(8, 4, 1));
    Bytes constant;
    for (int i = 0; i < 8; ++i) constant.insert(constant.end(), {200, 100, 50, 255});
    k.levels.push_back(constant);
    const auto t = load_texture(write("two_levels.ktx2", k.bytes()));
    ASSERT_EQ(t->levels(), 4);
    for (int l = 1; l < 4; ++l) EXPECT_EQ(t->texel(l, 0, 0), rgba(200, 100, 50, 255)) << l;
    // levelCount 0: one level stored, the whole chain made from it.
    k.level_count = 0;
    k.levels.resize(1);
    EXPECT_EQ(load_texture(write("zero_levels.ktx2", k.bytes()))->levels(), 4);
}

// BC1 block of one RGB565 colour, indices 0 (S3TC: colour 0).
Bytes bc1_block(int r5, int g6, int b5) {
    const int c = r5 << 11 | g6 << 5 | b5;
    return {
        std::uint8_t(c), std::uint8_t(c >> 8), std::uint8_t(c), std::uint8_t(c >> 8), 0, 0, 0, 0};
}
int widen5(int v) { return v << 3 | v >> 2; }
int widen6(int v) { return v << 2 | v >> 4; }

// BC7 mode 6 block (Khronos Data Format 1.3, section 21): one subset, RGBA endpoints of 7 bits
// and a p-bit each, all indices 0: every texel is endpoint 0, (c << 1 | p).
Bytes bc7_mode6(int r7, int g7, int b7, int a7, int p) {
    Bytes b(16, 0);
    int bit = 0;
    const auto put = [&](int value, int bits) {
        for (int i = 0; i < bits; ++i, ++bit)
            if (value >> i & 1) b[bit / 8] |= std::uint8_t(1 << (bit % 8));
    };
    put(1 << 6, 7);  // mode 6: six zero bits, then a one
    for (const int c : {r7, r7, g7, g7, b7, b7, a7, a7}) put(c, 7);
    put(p, 1);
    put(p, 1);
    return b;
}

TEST(Ktx2Files, BlockFormatsDecodeToTheirSpecificationsTexels) {
    // 8x8, two levels of one block colour each: BC1 (vkFormat 133), BC3 (137, BC1's colour and
    // an alpha block of a0 = 77, index 0), BC7 (145, mode 6).
    struct Case {
        std::uint32_t vk;
        TextureFormat format;
        Bytes block0, block1;
        std::uint32_t texel0, texel1;
    };
    Bytes bc3_0 = {77, 77, 0, 0, 0, 0, 0, 0}, bc3_1 = {200, 200, 0, 0, 0, 0, 0, 0};
    const Bytes c0 = bc1_block(31, 0, 10), c1 = bc1_block(3, 40, 31);
    bc3_0.insert(bc3_0.end(), c0.begin(), c0.end());
    bc3_1.insert(bc3_1.end(), c1.begin(), c1.end());
    const Case cases[] = {
        {133, TextureFormat::BC1, c0, c1, rgba(widen5(31), 0, widen5(10), 255),
         rgba(widen5(3), widen6(40), widen5(31), 255)},
        {137, TextureFormat::BC3, bc3_0, bc3_1, rgba(widen5(31), 0, widen5(10), 77),
         rgba(widen5(3), widen6(40), widen5(31), 200)},
        {145, TextureFormat::BC7, bc7_mode6(100, 20, 60, 127, 1), bc7_mode6(5, 90, 33, 64, 0),
         rgba(201, 41, 121, 255), rgba(10, 180, 66, 128)},
    };
    for (const Case& c : cases) {
        Ktx2 k;
        k.vk = c.vk;
        k.width = k.height = 8;
        k.level_count = 2;
        Bytes l0;
        for (int i = 0; i < 4; ++i) l0.insert(l0.end(), c.block0.begin(), c.block0.end());
        k.levels = {l0, c.block1};
        const auto t = load_texture(write("blocks.ktx2", k.bytes()));
        ASSERT_EQ(t->format(), c.format) << c.vk;
        EXPECT_EQ(t->texel(0, 5, 2), c.texel0) << c.vk;
        EXPECT_EQ(t->texel(1, 3, 3), c.texel1) << c.vk;
    }
}

TEST(Ktx2Files, CubeMapFacesInOrderAndThroughAnEnvironment) {
    Ktx2 k;
    k.faces = 6;
    k.vk = 43;  // R8G8B8A8_SRGB: taken as stored
    Bytes faces;
    for (int f = 0; f < 6; ++f)
        for (int i = 0; i < 16; ++i) faces.insert(faces.end(), {std::uint8_t(30 * f), 7, 9, 255});
    k.levels = {faces};
    const std::string path = write("cube.ktx2", k.bytes());
    const auto six = load_texture_faces(path);
    ASSERT_EQ(six.size(), 6u);
    for (int f = 0; f < 6; ++f) EXPECT_EQ(six[f]->texel(0, 2, 1), rgba(30 * f, 7, 9, 255)) << f;
    const std::string e = error_message([&] { load_texture(path); });
    EXPECT_NE(e.find("cube map"), std::string::npos) << e;
    // A scene names it as an environment's cube; as a material's texture it is refused.
    const std::string dir = path.substr(0, path.rfind('/'));
    const auto scene = [](const std::string& material) {
        return "{\"textures\": [{\"name\": \"sky\", \"file\": \"cube.ktx2\"}], \"materials\": [" +
               material + "], \"objects\": []}";
    };
    const Scene s = parse_scene(scene("{\"name\": \"m\", \"environment\": {\"cube\": \"sky\"}}"),
                                "s.json", dir);
    ASSERT_TRUE(s.materials[1].environment);
    EXPECT_EQ(s.materials[1].environment->faces[3]->texel(0, 0, 0), rgba(90, 7, 9, 255));
    for (const std::string bad : {"{\"name\": \"m\", \"texture\": \"sky\"}",
                                  "{\"name\": \"m\", \"environment\": {\"sphere\": \"sky\"}}"}) {
        const std::string m = error_message([&] { parse_scene(scene(bad), "s.json", dir); });
        EXPECT_NE(m.find("s.json"), std::string::npos) << m;
        EXPECT_NE(m.find("cube map"), std::string::npos) << m;
    }
}

TEST(Ktx2Files, MalformedFilesAreRefusedInOneLine) {
    const auto good = [] {
        Ktx2 k;
        k.levels = {rgba_image(4, 4, 1)};
        return k;
    };
    struct Case {
        std::string name, what;
        Bytes bytes;
    };
    std::vector<Case> cases;
    const auto variant = [&](const std::string& name, const std::string& what, auto&& change) {
        Ktx2 k = good();
        change(k);
        cases.push_back({name, what, k.bytes()});
    };
    const auto patched = [&](const std::string& name, const std::string& what, std::size_t at,
                             std::uint64_t value, int width) {
        Bytes b = good().bytes();
        if (width == 8)
            put64(b, at, value);
        else
            put32(b, at, std::uint32_t(value));
        cases.push_back({name, what, b});
    };
    Bytes truncated = good().bytes();
    truncated.resize(60);
    cases.push_back({"short.ktx2", "header is truncated", truncated});
    variant("basis.ktx2", "BasisLZ", [](Ktx2& k) { k.scheme = 1; });
    variant("zstd.ktx2", "Zstandard", [](Ktx2& k) { k.scheme = 2; });
    variant("undefined.ktx2", "vkFormat 0", [](Ktx2& k) { k.vk = 0; });
    variant("rgb.ktx2", "vkFormat 23", [](Ktx2& k) { k.vk = 23; });  // R8G8B8_UNORM
    variant("typesize.ktx2", "typeSize", [](Ktx2& k) { k.type_size = 4; });
    variant("3d.ktx2", "3D", [](Ktx2& k) { k.depth = 4; });
    variant("1d.ktx2", "1D", [](Ktx2& k) { k.height = 0; });
    variant("array.ktx2", "arrays", [](Ktx2& k) { k.layers = 3; });
    variant("faces.ktx2", "faceCount", [](Ktx2& k) { k.faces = 2; });
    variant("wide.ktx2", "out of range", [](Ktx2& k) { k.width = 16385; });
    variant("narrow.ktx2", "out of range", [](Ktx2& k) { k.width = 0; });
    variant("cube.ktx2", "square", [](Ktx2& k) {
        k.faces = 6;
        k.height = 2;
    });
    variant("levels.ktx2", "at most 3", [](Ktx2& k) { k.level_count = 4; });
    variant("length.ktx2", "need 64", [](Ktx2& k) { k.levels[0].resize(60); });
    // Huge sizes whose levels the file cannot hold: refused from the index, before allocating.
    variant("huge.ktx2", "need 1073741824", [](Ktx2& k) { k.width = k.height = 16384; });
    // The level index: an offset past the end, one whose sum with the length wraps 2^64, one
    // inside the header, an uncompressed length that differs, the index itself truncated.
    patched("past.ktx2", "outside the file", 80, 1u << 20, 8);
    patched("wrap.ktx2", "outside the file", 80, ~std::uint64_t{0} - 7, 8);
    patched("header.ktx2", "outside the file", 80, 16, 8);
    patched("uncompressed.ktx2", "uncompressed", 96, 65, 8);
    patched("dfd.ktx2", "past the end", 48, 1u << 30, 4);
    patched("sgd.ktx2", "global data", 72, 8, 8);
    Bytes index_cut = good().bytes();
    index_cut.resize(90);
    cases.push_back({"index.ktx2", "level index is truncated", index_cut});
    for (const Case& c : cases) {
        const std::string path = write(c.name, c.bytes);
        const std::string m = error_message([&] { load_texture(path); });
        EXPECT_EQ(m.rfind(path + ": cannot read KTX2: ", 0), 0u) << c.name << ": " << m;
        EXPECT_NE(m.find(c.what), std::string::npos) << c.name << ": " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    // Another identifier ("KTX 11") is not recognized as KTX 2.0 at all.
    Bytes wrong_id = good().bytes();
    wrong_id[6] = '1';
    const std::string id_path = write("id.ktx2", wrong_id);
    EXPECT_NE(error_message([&] { load_texture(id_path); }).find("not a PNG, JPEG, DDS or KTX2"),
              std::string::npos);
    // Within the memory limit only.
    const std::string path = write("good.ktx2", good().bytes());
    EXPECT_NE(error_message([&] { load_texture(path, 200); }).find("memory limit"),
              std::string::npos);
    EXPECT_EQ(load_texture(path)->width(), 4);
}

}  // namespace
}  // namespace tessera
