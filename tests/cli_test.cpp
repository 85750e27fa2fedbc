// The command line as a user meets it: bad input gives one line naming the file and the problem,
// exit status 2, and no PNG; good input writes the images it says it wrote.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct RunResult {
    int status;
    std::string out, err;
};

RunResult run(const std::string& args) {
    // ctest runs each test in its own process, several at once: one folder per process.
    static int calls = 0;
    const fs::path dir = fs::temp_directory_path() / ("tessera_cli_test_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string stem = (dir / std::to_string(calls++)).string();
    const std::string out = stem + ".out", err = stem + ".err";
    const std::string cmd = std::string(TESSERA_CLI) + " " + args + " >" + out + " 2>" + err;
    const int raw = std::system(cmd.c_str());
    auto slurp = [](const std::string& p) {
        std::ifstream f(p);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("tessera_cli_test_" + std::to_string(getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string write(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
    return p.string();
}

void expect_bad_input(const std::string& name, const std::string& text, const std::string& must_say) {
    const fs::path dir = scratch(name);
    const std::string scene = write(dir / (name + ".json"), text);
    const std::string png = (dir / "out.png").string();
    const RunResult r = run("render " + scene + " -o " + png);
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name + ".json"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(must_say), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(png)) << name;
    EXPECT_FALSE(fs::exists(png + ".tmp")) << name;
}

const char* kGood = R"({"objects": [{"mesh": {"generator": "sphere"}}]})";

TEST(Cli, BadInputGivesOneLineAndExitStatus2) {
    expect_bad_input("malformed", R"({"objects": [ )", "parse error");
    expect_bad_input("unknown_key", R"({"objects": [], "lighs": []})", "lighs");
    expect_bad_input("wrong_type", R"({"objects": [{"mesh": {"generator": "sphere", "radius": "big"}}]})", "radius");
    expect_bad_input("missing_model", R"({"objects": [{"mesh": {"file": "nothere.obj"}}]})", "nothere.obj");
    expect_bad_input("infinite", R"({"objects": [{"mesh": {"generator": "sphere", "radius": 1e999}}]})", "1e999");
    expect_bad_input("index_range",
                     R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,7]]}}]})",
                     "7");
    expect_bad_input("empty_mesh", R"({"objects": [{"mesh": {"positions": [], "triangles": []}}]})", "empty");
    expect_bad_input("bad_option", R"({"objects": [], "options": {"depth_func": "sometimes"}})", "depth_func");
}

TEST(Cli, BadTexturesGiveOneLineAndExitStatus2) {
    expect_bad_input("missing_texture",
                     R"({"textures": [{"name": "t", "file": "nothere.png"}], "objects": []})", "nothere.png");
    // A PNG signature followed by garbage.
    const fs::path dir = scratch("corrupt_png");
    write(dir / "bad.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, 'x'));
    const std::string scene = write(dir / "corrupt_png.json",
                                    R"({"textures": [{"name": "t", "file": "bad.png"}], "objects": []})");
    const RunResult r = run("render " + scene + " -o " + (dir / "out.png").string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("bad.png"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(Cli, MissingSceneFile) {
    const RunResult r = run("render /nonexistent/scene.json -o /tmp/never.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent/scene.json"), std::string::npos) << r.err;
}

TEST(Cli, BadFlagValueIsRejected) {
    const fs::path dir = scratch("flags");
    const std::string scene = write(dir / "s.json", kGood);
    EXPECT_EQ(run("render " + scene + " --chunk-size 12 -o " + (dir / "o.png").string()).status, 2);
    EXPECT_EQ(run("render " + scene + " --depth-func sometimes").status, 2);
    EXPECT_FALSE(fs::exists(dir / "o.png"));
}

TEST(Cli, HelpListsThePipelineOptions) {
    const RunResult r = run("render --help");
    EXPECT_EQ(r.status, 0);
    for (const char* flag : {"--chunk-size", "--threads", "--clip", "--shading", "--depth-func", "--cull",
                             "--profile", "--stats", "--width", "--height"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(Cli, RendersASceneAndReportsStats) {
    const fs::path dir = scratch("good");
    const std::string scene = write(dir / "s.json", kGood);
    const std::string png = (dir / "s.png").string();
    const RunResult r = run("render " + scene + " -o " + png + " --width 64 --height 48 --stats=json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(png));
    EXPECT_NE(r.out.find("\"pixels_shaded\""), std::string::npos) << r.out;
}

TEST(Cli, GalleryWritesOnePngPerScene) {
    const fs::path dir = scratch("gallery");
    const RunResult r = run("render -o " + dir.string() + " --width 80 --height 60");
    ASSERT_EQ(r.status, 0) << r.err;
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(dir)) pngs += e.path().extension() == ".png";
    EXPECT_GE(pngs, 3);
    EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST(Cli, RendersOneGallerySceneByNameUnderEitherProfile) {
    const fs::path dir = scratch("gallery_one");
    const std::string png = (dir / "cone.png").string();
    RunResult r = run("render gallery:fig5_2_cone -o " + png + " --width 64 --height 48 --profile gl");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(png));
    r = run("bench gallery:fig5_2_cone --frames 1 --warmup 0 --width 32 --height 24 --profile thesis");
    EXPECT_EQ(r.status, 0) << r.err;
    r = run("render gallery:no_such_scene -o " + png);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("gallery:no_such_scene: no gallery scene of that name"), std::string::npos) << r.err;
    EXPECT_EQ(run("render gallery:fig5_2_cone --profile opengl -o " + png).status, 2);
}

}  // namespace
