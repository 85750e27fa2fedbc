// The command line as a user meets it: bad input gives one line naming the file and the problem,
// exit status 2, and no PNG; good input writes the images it says it wrote.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;

struct RunResult {
    int status;
    std::string out, err;
};

// ctest runs each test in its own process, several at once: one folder per process, removed
// when the process ends (make_temp_dir).
const fs::path& process_dir() {
    static const fs::path dir = make_temp_dir();
    return dir;
}

// Runs a shell command line, its output captured.
RunResult run_shell(const std::string& command) {
    static int calls = 0;
    const std::string stem = (process_dir() / std::to_string(calls++)).string();
    const std::string out = stem + ".out", err = stem + ".err";
    const std::string cmd = "{ " + command + "; } >" + out + " 2>" + err;
    const int raw = std::system(cmd.c_str());
    auto slurp = [](const std::string& p) {
        std::ifstream f(p);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// Runs the CLI with `args`.
RunResult run(const std::string& args) { return run_shell(std::string(TESSERA_CLI) + " " + args); }

fs::path scratch(const std::string& name) {
    const fs::path dir = process_dir() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string write(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
    return p.string();
}

std::size_t files_in(const fs::path& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.exists() || e.is_symlink();
    return n;
}

std::string names_in(const fs::path& dir) {
    std::string names;
    for (const auto& e : fs::directory_iterator(dir)) names += e.path().filename().string() + " ";
    return names;
}

void expect_bad_input(const std::string& name, const std::string& text,
                      const std::string& must_say) {
    const fs::path dir = scratch(name);
    const std::string scene = write(dir / (name + ".json"), text);
    const std::string png = (dir / "out.png").string();
    const RunResult r = run("render " + scene + " -o " + png);
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name + ".json"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(must_say), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(png)) << name;
    EXPECT_EQ(files_in(dir), 1u) << name;  // the scene alone: no temporary file left
}

const char* kGood = R"({"objects": [{"mesh": {"generator": "sphere"}}]})";

TEST(Cli, BadInputGivesOneLineAndExitStatus2) {
    expect_bad_input("malformed", R"({"objects": [ )", "parse error");
    expect_bad_input("unknown_key", R"({"objects": [], "lighs": []})", "lighs");
    expect_bad_input("wrong_type",
                     R"({"objects": [{"mesh": {"generator": "sphere", "radius": "big"}}]})",
                     "radius");
    expect_bad_input("missing_model", R"({"objects": [{"mesh": {"file": "nothere.obj"}}]})",
                     "nothere.obj");
    expect_bad_input("infinite",
                     R"({"objects": [{"mesh": {"generator": "sphere", "radius": 1e999}}]})",
                     "1e999");
    expect_bad_input(
        "index_range",
        R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,7]]}}]})",
        "7");
    expect_bad_input("empty_mesh", R"({"objects": [{"mesh": {"positions": [], "triangles": []}}]})",
                     "empty");
    expect_bad_input("bad_option", R"({"objects": [], "options": {"depth_func": "sometimes"}})",
                     "depth_func");
}

TEST(Cli, BadTexturesGiveOneLineAndExitStatus2) {
    expect_bad_input("missing_texture",
                     R"({"textures": [{"name": "t", "file": "nothere.png"}], "objects": []})",
                     "nothere.png");
    // A PNG signature followed by garbage.
    const fs::path dir = scratch("corrupt_png");
    write(dir / "bad.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, 'x'));
    const std::string scene =
        write(dir / "corrupt_png.json",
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
    for (const char* flag : {"--chunk-size", "--threads", "--clip", "--shading", "--depth-func",
                             "--cull", "--profile", "--stats", "--width", "--height"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(Cli, RendersASceneAndReportsStats) {
    const fs::path dir = scratch("good");
    const std::string scene = write(dir / "s.json", kGood);
    const std::string png = (dir / "s.png").string();
    const RunResult r =
        run("render " + scene + " -o " + png + " --width 64 --height 48 --stats=json");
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
    RunResult r =
        run("render gallery:fig5_2_cone -o " + png + " --width 64 --height 48 --profile gl");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(png));
    r = run(
        "bench gallery:fig5_2_cone --frames 1 --warmup 0 --width 32 --height 24 --profile thesis");
    EXPECT_EQ(r.status, 0) << r.err;
    r = run("render gallery:no_such_scene -o " + png);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("gallery:no_such_scene: no gallery scene of that name"), std::string::npos)
        << r.err;
    EXPECT_EQ(run("render gallery:fig5_2_cone --profile opengl -o " + png).status, 2);
}

TEST(Cli, OrganisationsRefuseWhatTheyCannotDrawInOneLine) {
    const std::string png = (scratch("organisation") / "cone.png").string();
    // The gallery anti-aliases; Heresy has no anti-aliasing: refused in one line.
    RunResult r =
        run("render gallery:fig5_2_cone --width 32 --height 24 --organisation heresy -o " + png);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("organisation heresy has no anti-aliasing"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(run("render gallery:fig5_2_cone --organisation voodoo -o " + png).status, 2);
    EXPECT_EQ(run("render gallery:fig5_2_cone --width 32 --height 24 --antialias none "
                  "--organisation tayra -o " +
                  png)
                  .status,
              0);
}

TEST(Cli, EveryErrorIsOneLinePrefixedTessera) {
    const fs::path dir = scratch("messages");
    const std::string scene = write(dir / "s.json", kGood);
    const std::string png = (dir / "o.png").string();
    for (const std::string& args : std::vector<std::string>{
             "render --width abc", "render --clip bogus", "render --no-such-flag", "bench",
             "render " + scene + " --max-memory lots -o " + png, "frobnicate",
             "render " + scene + " --threads 2000"}) {
        SCOPED_TRACE(args);
        const RunResult r = run(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err.rfind("tessera: error: ", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    // More threads than cores: done as asked, without a word from TBB.
    const RunResult many =
        run("render " + scene + " --threads 1000 --width 32 --height 24 -o " + png);
    EXPECT_EQ(many.status, 0) << many.err;
    EXPECT_EQ(many.err, "");
}

TEST(Cli, HelpShowsEnumNamesPlainly) {
    const RunResult r = run("render --help");
    EXPECT_NE(r.out.find("clip | scissor"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("none | abuffer8 | abuffer16"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("->"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--max-memory"), std::string::npos) << r.out;
}

TEST(Cli, MaxMemoryRefusesBeforeRendering) {
    const fs::path dir = scratch("max_memory");
    const std::string scene =
        write(dir / "plane.json", R"({"objects": [{"mesh": {"generator": "plane", "nx": 512}}]})");
    const std::string png = (dir / "o.png").string();
    const RunResult r = run("render " + scene + " --max-memory 100M -o " + png);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("plane.json: objects[0].mesh: the scene's meshes would need about"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
    EXPECT_EQ(run("render " + scene + " --max-memory 2G --width 32 --height 24 -o " + png).status,
              0);
    EXPECT_EQ(run("render gallery:fig5_2_cone --max-memory 0.5 -o " + png).status, 2);
}

// Output is written safely: a new file with a unique name, renamed into place; nothing planted
// beside the target is written through or destroyed; only regular files are replaced.
TEST(Cli, OutputNeverWritesThroughPlantedFilesOrLinks) {
    const fs::path dir = scratch("planted");
    const std::string scene = write(dir / "s.json", kGood);
    const std::string victim = write(dir / "victim.txt", "precious");
    fs::create_symlink(dir / "victim.txt", dir / "x.png.tmp");
    write(dir / "y.png.tmp", "user data");
    const auto small = std::string(" --width 32 --height 24");
    ASSERT_EQ(run("render " + scene + small + " -o " + (dir / "x.png").string()).status, 0);
    ASSERT_EQ(run("render " + scene + small + " -o " + (dir / "y.png").string()).status, 0);
    const auto slurp = [](const fs::path& p) {
        std::ifstream f(p);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    EXPECT_EQ(slurp(victim), "precious");
    EXPECT_TRUE(fs::is_symlink(dir / "x.png.tmp"));
    EXPECT_EQ(slurp(dir / "y.png.tmp"), "user data");
    EXPECT_EQ(files_in(dir), 6u);  // scene, victim, link, user file, two images

    // A link as the target is refused, and neither it nor what it names changes.
    fs::create_symlink(dir / "victim.txt", dir / "link.png");
    RunResult r = run("render " + scene + small + " -o " + (dir / "link.png").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(slurp(victim), "precious");
    // So are a folder, a device and an empty name.
    r = run("render " + scene + small + " -o " + dir.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
    r = run("render " + scene + small + " -o /dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/dev/null: cannot write PNG: is not a regular file"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    r = run_shell("cd " + dir.string() + " && " + TESSERA_CLI + " render " + scene + " -o ''");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the output path is empty"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(Cli, TwoRendersToOnePathBothSucceedWithAWholeImage) {
    const fs::path dir = scratch("race");
    const std::string a = write(dir / "a.json", kGood);
    const std::string b = write(
        dir / "b.json", R"({"objects": [{"mesh": {"generator": "cube"}, "colour": [1, 0, 0]}]})");
    const std::string png = (dir / "o.png").string();
    const std::string cli = TESSERA_CLI;
    const RunResult r = run_shell(cli + " render " + a + " -o " + png + " & p1=$!; " + cli +
                                  " render " + b + " -o " + png + " & p2=$!; wait $p1 && wait $p2");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(png));
    EXPECT_EQ(files_in(dir), 3u);  // two scenes and the image: no temporary file left
}

TEST(Cli, AnInterruptedWriteLeavesNoFile) {
    // A large image takes long enough to compress that the temporary file can be seen.
    const fs::path dir = scratch("interrupted");
    const std::string scene = write(dir / "s.json", kGood);
    const std::string png = (dir / "o.png").string();
    const std::string cmd = std::string(TESSERA_CLI) + " render " + scene +
                            " --width 4096 --height 4096 -o " + png + " >/dev/null 2>&1 & echo $!";
    std::FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    int pid = 0;
    ASSERT_EQ(std::fscanf(p, "%d", &pid), 1);
    pclose(p);
    bool seen = false;
    for (int i = 0; i < 600000 && !seen && !fs::exists(png); ++i) {
        for (const auto& e : fs::directory_iterator(dir))
            seen |= e.path().filename().string().rfind(".o.png.tmp-", 0) == 0;
        if (!seen) usleep(100);
    }
    ASSERT_TRUE(seen) << "the temporary file was never seen";
    kill(pid, SIGTERM);
    for (int i = 0; i < 100000 && kill(pid, 0) == 0; ++i) usleep(100);
    EXPECT_FALSE(fs::exists(png));
    EXPECT_EQ(files_in(dir), 1u) << names_in(dir);  // the scene alone
}

TEST(Cli, StatsToAFullOutputFail) {
    const RunResult r = run_shell(std::string(TESSERA_CLI) +
                                  " render gallery:fig5_2_cone --width 32 --height 24 --stats -o " +
                                  (scratch("full") / "o.png").string() + " >/dev/full");
    EXPECT_NE(r.status, 0);
}

}  // namespace

namespace {

const std::string kSeeds = std::string(TESSERA_SOURCE_DIR) + "/tests/fuzz/corpus/gltf/";

TEST(Cli, RendersGltfAndGlbModelsWithViewsAndCameras) {
    const fs::path dir = scratch("gltf");
    for (const std::string args :
         {kSeeds + "embedded.gltf", kSeeds + "binary.glb --view top",
          kSeeds + "sparse_modes.gltf --camera 1", kSeeds + "binary.glb --view iso --up z"}) {
        const std::string png = (dir / "out.png").string();
        fs::remove(png);
        const RunResult r = run("render " + args + " -o " + png);
        EXPECT_EQ(r.status, 0) << args << ": " << r.err;
        EXPECT_TRUE(fs::exists(png)) << args;
    }
}

TEST(Cli, BadGltfGivesOneLineExitStatus2AndNoImage) {
    const fs::path dir = scratch("bad_gltf");
    const std::string glb = write(dir / "one.glb", "g");
    const std::string png = (dir / "out.png").string();
    RunResult r = run("render " + glb + " -o " + png);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("tessera: error: " + glb + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(png));
    r = run("render " + kSeeds + "sparse_modes.gltf --camera nobody -o " + png);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--camera nobody: no such camera"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
    EXPECT_EQ(run("render " + kSeeds + "embedded.gltf --view sideways -o " + png).status, 2);
    const std::string scene = write(dir / "s.json", kGood);
    r = run("render " + scene + " --view top -o " + png);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("apply to model files"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
}

}  // namespace
