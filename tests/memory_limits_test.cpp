// Memory before refusal: input that asks for too much (deep JSON, huge files, generators past the
// triangle limit, images claiming more than their data holds, textures past the memory limit)
// is refused before the memory is allocated. Each test measures its own process's peak resident
// memory (ctest runs every test in a process of its own) and bounds what the refusal cost.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/texture.h"
#include "test_util.h"

namespace tessera {
namespace {

// Peak resident memory of this process so far, bytes.
std::uint64_t peak_rss() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<std::uint64_t>(u.ru_maxrss) * 1024;
}

// Runs f, which must throw tessera::Error containing `says`, and checks that the peak resident
// memory grew by less than `budget` bytes meanwhile.
void expect_cheap_refusal(const std::function<void()>& f, const std::string& says,
                          std::uint64_t budget = 64ull << 20) {
    const std::uint64_t before = peak_rss();
    const std::string message = error_message(f);
    EXPECT_NE(message.find(says), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_LT(peak_rss() - std::min(before, peak_rss()), budget) << message;
}

// The error parse_scene gives for `json`, named bad.json.
std::string parse_error_of(const std::string& json) {
    return error_message([&] { parse_scene(json, "bad.json", make_temp_dir()); });
}

TEST(MemoryLimits, TheTriangleLimitCountsSharedMeshesOncePerUse) {
    // 1300 objects sharing one 39,600-triangle sphere draw 51.5 million triangles.
    std::string json = R"({"objects": [)";
    for (int i = 0; i < 1300; ++i)
        json += std::string(i ? "," : "") +
                R"({"mesh": {"generator": "sphere", "stacks": 100, "slices": 200}})";
    json += "]}";
    LoadOptions unlimited;  // the triangle limit alone, not the memory limit that comes first
    unlimited.max_memory = std::uint64_t{1} << 50;
    const std::string message =
        error_message([&] { parse_scene(json, "bad.json", make_temp_dir(), unlimited); });
    EXPECT_NE(message.find("bad.json: objects[1262].mesh: the scene would have"), std::string::npos)
        << message;
}

TEST(MemoryLimits, DeepNestingAndBinaryGarbageAreOneLineErrors) {
    // Deep nesting stops the parse at the nesting limit (DeepJsonStopsAtTheNestingLimit below
    // measures what it costs).
    const std::string deep = R"({"objects": [], "options": )" + std::string(100000, '[') +
                             std::string(100000, ']') + "}";
    EXPECT_EQ(parse_error_of(deep), "bad.json: values are nested more than 64 levels deep");
    const std::string shallow =
        R"({"objects": [], "options": )" + std::string(60, '[') + std::string(60, ']') + "}";
    EXPECT_NE(parse_error_of(shallow).find("bad.json: options: expected an object, got an array"),
              std::string::npos);
    EXPECT_NE(parse_error_of(std::string("\xff\xfe{}", 4)).find("bad.json:1:"), std::string::npos);
    EXPECT_NE(parse_error_of("").find("bad.json:1:1: parse error"), std::string::npos);
}

TEST(MemoryLimits, DeepJsonStopsAtTheNestingLimit) {
    const std::string deep = std::string(10'000'000, '[') + std::string(10'000'000, ']');
    expect_cheap_refusal([&] { parse_scene(deep, "deep.json", "."); },
                         "deep.json: values are nested more than 64 levels deep",
                         // the text itself and the estimate's margin, not the 2 GB of values
                         256ull << 20);
    // Nesting the scene format uses is far below the limit.
    EXPECT_NO_THROW(parse_scene(R"({"objects": [{"mesh": {"generator": "cube"},
        "transforms": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]}]})",
                                "ok.json", "."));
}

TEST(MemoryLimits, ALargeSceneFileIsRefusedBeforeItIsRead) {
    const std::string dir = make_temp_dir();
    const std::string path = dir + "/huge.json";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(ftruncate(fileno(f), (1ll << 30) + 1), 0);  // sparse: no disk, no memory
    std::fclose(f);
    expect_cheap_refusal([&] { load_scene(path); }, path + ": file is larger than 1073741824 bytes",
                         16ull << 20);
}

TEST(MemoryLimits, GeneratorsPastTheTriangleLimitAllocateNothing) {
    // Two planes of 33.5 million triangles each: the second passes the 50 million limit, which is
    // found before the first is generated (923 MB).
    const std::string two_planes = R"({"objects": [
        {"mesh": {"generator": "plane", "nx": 4096}},
        {"mesh": {"generator": "plane", "nx": 4096}}]})";
    LoadOptions unlimited;
    unlimited.max_memory = std::uint64_t{1} << 50;
    expect_cheap_refusal([&] { parse_scene(two_planes, "planes.json", ".", unlimited); },
                         "planes.json: objects[1].mesh: the scene would have 67108864 triangles");
    // Under a limit of 8 GiB the same scene is refused by its memory at the first plane: 33.5
    // million drawn triangles need about 13 GB.
    LoadOptions eight;
    eight.max_memory = 8ull << 30;
    expect_cheap_refusal([&] { parse_scene(two_planes, "planes.json", ".", eight); },
                         "planes.json: objects[0].mesh: the scene's meshes would need about");
}

TEST(MemoryLimits, MaxMemoryIsCheckedBeforeAllocating) {
    LoadOptions small;
    small.max_memory = 200ull << 20;
    // One plane of 2048^2: 8.4 million triangles, 300 bytes each to draw, and its mesh of 4.2
    // million vertices (estimated as 2 T + 2 at 48 bytes) and 8.4 million triangles (12 bytes).
    expect_cheap_refusal(
        [&] {
            parse_scene(R"({"objects": [{"mesh": {"generator": "plane", "nx": 2048}}]})", "p.json",
                        ".", small);
        },
        "p.json: objects[0].mesh: the scene's meshes would need about 3.2 GiB of memory in all, "
        "more than the");
    // A viewport alone can pass it: 8192^2 pixels of colour and depth are 512 MiB.
    expect_cheap_refusal(
        [&] {
            parse_scene(R"({"viewport": {"width": 8192, "height": 8192}, "objects": []})", "v.json",
                        ".", small);
        },
        "v.json: viewport: the scene would need about");
    // What fits, loads.
    EXPECT_NO_THROW(
        parse_scene(R"({"objects": [{"mesh": {"generator": "sphere"}}]})", "s.json", ".", small));
}

// LoadOptions::on_viewport, with which the CLI prepares the frame's memory, comes after the
// checks that refuse a scene before anything is allocated, and gives the size the overrides make.
TEST(MemoryLimits, TheViewportIsAnnouncedOnlyOnceTheSceneFits) {
    std::vector<std::pair<int, int>> calls;
    LoadOptions small;
    small.max_memory = 200ull << 20;
    small.on_viewport = [&](int w, int h) { calls.emplace_back(w, h); };
    EXPECT_THROW(parse_scene(R"({"viewport": {"width": 8192, "height": 8192}, "objects": []})",
                             "v.json", ".", small),
                 Error);
    EXPECT_THROW(parse_scene(R"({"objects": [{"mesh": {"generator": "plane", "nx": 2048}}]})",
                             "p.json", ".", small),
                 Error);
    EXPECT_TRUE(calls.empty());
    small.width = 300;
    parse_scene(R"({"viewport": {"width": 100, "height": 70},
                    "objects": [{"mesh": {"generator": "sphere"}}]})",
                "s.json", ".", small);
    EXPECT_EQ(calls, (std::vector<std::pair<int, int>>{{300, 70}}));
}

TEST(MemoryLimits, TexturesTogetherAreWithinTheLimit) {
    // Each 1024^2 procedural texture keeps 6 MiB (6 bytes a texel) and needs 16 MiB while it is
    // made (16); the frame takes 66.3 MiB (640x480 at 8 bytes, and 64 MiB). Under a limit of
    // 91 MiB the first two fit (66.3 + 6 + 16 <= 91 for the second), the third does not
    // (66.3 + 12 + 16 > 91).
    std::string json = R"({"objects": [], "textures": [)";
    for (int i = 0; i < 3; ++i)
        json += std::string(i ? "," : "") + R"({"name": "t)" + std::to_string(i) +
                R"(", "procedural": "checker", "size": 1024})";
    json += "]}";
    LoadOptions limit;
    limit.max_memory = 91ull << 20;
    const std::string message = error_message([&] { parse_scene(json, "t.json", ".", limit); });
    EXPECT_EQ(message.rfind("t.json: textures[2]: the scene would need about", 0), 0u) << message;
}

// A PNG header claiming 16000 x 16000 RGBA with 14 bytes of image data: refused from the file's
// size (deflate cannot compress 1 GB into that) before the 1 GB picture is allocated.
TEST(MemoryLimits, APngClaimingMoreThanItsDataHoldsIsRefusedFirst) {
    const auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                           static_cast<char>(v >> 8), static_cast<char>(v)};
    };
    std::string png("\x89PNG\r\n\x1a\n", 8);
    png += be32(13) + "IHDR" + be32(16000) + be32(16000) + std::string("\x08\x06\0\0\0", 5) +
           be32(0);  // the CRC is not reached
    png += be32(14) + "IDAT" + std::string(14, 'x') + be32(0);
    const std::string path = write_temp_file("claim.png", png);
    expect_cheap_refusal([&] { load_texture(path); }, "is too short to hold a 16000x16000 image");
    // The same header with a texture limit: the memory is refused by name.
    expect_cheap_refusal([&] { load_texture(path, 100ull << 20); }, "--max-memory");
}

// A JPEG whose frame header claims 16000 x 16000 over the data of a small picture: decoded into
// memory that grows with the rows decoded, so the data runs out long before 1 GB is allocated.
TEST(MemoryLimits, AJpegClaimingMoreThanItsDataHoldsFailsEarly) {
    // The smallest baseline JPEG libjpeg writes for 8 x 8 grey, then its SOF0 size patched.
    const std::string dir = make_temp_dir();
    std::string jpeg;
    {
        std::ifstream in(source_path("tests/fuzz/corpus/jpeg/grey8.jpg"), std::ios::binary);
        jpeg.assign(std::istreambuf_iterator<char>(in), {});
    }
    ASSERT_FALSE(jpeg.empty()) << "tests/fuzz/corpus/jpeg/grey8.jpg is missing";
    const std::size_t sof = jpeg.find("\xff\xc0");
    ASSERT_NE(sof, std::string::npos);
    jpeg[sof + 5] = jpeg[sof + 7] = static_cast<char>(16000 >> 8);
    jpeg[sof + 6] = jpeg[sof + 8] = static_cast<char>(16000 & 0xff);
    const std::string path = write_file(dir, "claim.jpg", jpeg);
    expect_cheap_refusal([&] { load_texture(path); }, "cannot read JPEG");
}

TEST(MemoryLimits, TheDefaultIsHalfThePhysicalMemory) {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::uint64_t kb = 0;
    meminfo >> key >> kb;
    ASSERT_EQ(key, "MemTotal:");
    // MemTotal leaves out the kernel's own reservation, so it is a little below the physical
    // pages the default is computed from.
    const double ratio = static_cast<double>(default_max_memory()) / (kb * 1024.0);
    EXPECT_GE(ratio, 0.5);
    EXPECT_LT(ratio, 0.55);
}

}  // namespace
}  // namespace tessera
