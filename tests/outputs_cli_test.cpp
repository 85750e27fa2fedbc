// tessera render --outputs: the files docs/outputs.md names, readable by NumPy, holding what the
// library renders (the OpenEXR depth read back by OpenEXR's own reader); a bad output name is
// one line, exit 2, nothing written.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command, std::string* err = nullptr) {
    const std::string err_path = make_temp_dir() + "/err";
    const int raw = std::system((command + " 2>" + err_path).c_str());
    if (err) {
        std::ifstream f(err_path);
        *err = std::string(std::istreambuf_iterator<char>(f), {});
    }
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

const std::string kScene = source_path("scenes/examples/look_at.json");
constexpr int kW = 80, kH = 45;

std::string render_command(const std::string& outputs, const fs::path& out) {
    return std::string(TESSERA_CLI) + " render " + kScene + " --width 80 --height 45 --outputs " +
           outputs + " -o " + out.string() + " >/dev/null";
}

TEST(OutputsCli, AnUnknownOutputIsOneLineAndWritesNothing) {
    const fs::path dir = make_temp_dir();
    std::string err;
    EXPECT_EQ(run(render_command("rgb,albedo", dir / "out.png"), &err), 2);
    EXPECT_EQ(err.rfind("tessera: error: --outputs: unknown output 'albedo'", 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(OutputsCli, FilesAreNamedBesideTheImageAndHoldWhatTheLibraryRenders) {
    const fs::path dir = make_temp_dir();
    ASSERT_EQ(run(render_command("depth,object_id,primitive_id,normal", dir / "f.png")), 0);
    // Without rgb in the list there is no colour image; nothing temporary is left.
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"f.depth.exr", "f.depth.npy", "f.depth.png",
                                               "f.normal.npy", "f.object_id.npy", "f.object_id.png",
                                               "f.primitive_id.npy"}));

    LoadOptions lo;
    lo.width = kW;
    lo.height = kH;
    Renderer r;
    FrameBuffer fb;
    r.render(load_scene(kScene, lo), fb, {true, true, true, true});
    const auto check = [&](const std::string& name, const void* data, std::size_t bytes,
                           const std::string& dtype, const std::string& shape) {
        const fs::path p = dir / ("f." + name + ".npy");
        // NumPy itself parses the header, where the build found a Python.
#ifdef TESSERA_PYTHON3
        const std::string py = std::string(TESSERA_PYTHON3) +
                               " -c \"import numpy; a = numpy.load('" + p.string() +
                               "'); assert a.dtype == numpy.dtype('" + dtype +
                               "') and a.shape == " + shape + ", (a.dtype, a.shape)\"";
        EXPECT_EQ(run(py), 0) << name;
#endif
        const std::string file = slurp(p);
        ASSERT_GT(file.size(), bytes) << name;
        const std::size_t header = file.size() - bytes;
        EXPECT_EQ(header % 64, 0u) << name;
        EXPECT_EQ(std::memcmp(file.data() + header, data, bytes), 0) << name;
    };
    check("depth", fb.eye_depth.data(), fb.eye_depth.size() * 4, "<f4", "(45, 80)");
    check("object_id", fb.object_id.data(), fb.object_id.size() * 4, "<u4", "(45, 80)");
    check("primitive_id", fb.primitive_id.data(), fb.primitive_id.size() * 4, "<u4", "(45, 80)");
    check("normal", fb.normal.data(), fb.normal.size() * 4, "<f4", "(45, 80, 3)");
    for (const char* png : {"f.depth.png", "f.object_id.png"}) {
        const std::string file = slurp(dir / png);
        ASSERT_GT(file.size(), 26u);
        EXPECT_EQ(file[24], 16) << png;  // IHDR bit depth
        EXPECT_EQ(file[25], 0) << png;   // greyscale
    }

    // The OpenEXR depth: one float channel "Z" over the whole image, the same bits as the
    // library's eye depth (+inf where nothing was drawn).
    Imf::InputFile exr((dir / "f.depth.exr").c_str());
    const Imath::Box2i window = exr.header().dataWindow();
    EXPECT_EQ(window.max.x - window.min.x + 1, kW);
    EXPECT_EQ(window.max.y - window.min.y + 1, kH);
    std::vector<std::string> channels;
    for (auto c = exr.header().channels().begin(); c != exr.header().channels().end(); ++c) {
        channels.push_back(c.name());
        EXPECT_EQ(c.channel().type, Imf::FLOAT) << c.name();
    }
    EXPECT_EQ(channels, std::vector<std::string>{"Z"});
    std::vector<float> z(static_cast<std::size_t>(kW) * kH, -1.0f);
    Imf::FrameBuffer slices;
    slices.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                                  sizeof(float) * kW));
    exr.setFrameBuffer(slices);
    exr.readPixels(window.min.y, window.max.y);
    ASSERT_EQ(z.size(), fb.eye_depth.size());
    EXPECT_EQ(std::memcmp(z.data(), fb.eye_depth.data(), z.size() * sizeof(float)), 0);
    EXPECT_TRUE(std::any_of(z.begin(), z.end(), [](float d) { return std::isinf(d); }));
    EXPECT_TRUE(std::any_of(z.begin(), z.end(), [](float d) { return std::isfinite(d); }));
}

TEST(OutputsCli, RgbInTheListWritesThePngThatPlainRenderWrites) {
    const fs::path dir = make_temp_dir();
    ASSERT_EQ(run(render_command("rgb,object_id", dir / "a.png")), 0);
    ASSERT_EQ(run(std::string(TESSERA_CLI) + " render " + kScene + " --width 80 --height 45 -o " +
                  (dir / "b.png").string() + " >/dev/null"),
              0);
    EXPECT_EQ(slurp(dir / "a.png"), slurp(dir / "b.png"));
    EXPECT_TRUE(fs::exists(dir / "a.object_id.npy"));
}

}  // namespace
}  // namespace tessera
