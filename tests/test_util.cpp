// Helpers the tests share: scratch files, catching tessera::Error messages, small scenes.
#include "test_util.h"

#include "raster/depth_check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/error.h"

namespace {

namespace fs = std::filesystem;

// Removes the directories made by make_temp_dir when the binary exits.
struct TempDirs {
    std::mutex mutex;
    std::vector<fs::path> dirs;
    ~TempDirs() {
        for (const fs::path& d : dirs) {
            std::error_code ec;
            fs::remove_all(d, ec);
        }
    }
};

TempDirs& temp_dirs() {
    static TempDirs dirs;
    return dirs;
}

}  // namespace

std::string make_temp_dir() {
    static std::atomic<unsigned> counter{0};
    const fs::path root = fs::temp_directory_path();
    for (int attempt = 0; attempt < 1000; ++attempt) {
        const fs::path dir =
            root / ("tessera-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::error_code ec;
        if (fs::create_directory(dir, ec)) {
            std::lock_guard lock(temp_dirs().mutex);
            temp_dirs().dirs.push_back(dir);
            return dir.string();
        }
    }
    throw std::runtime_error("make_temp_dir: cannot create a temporary directory");
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
    const fs::path path = fs::path(dir) / name;
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("write_file: cannot write " + path.string());
    return path.string();
}

std::string write_temp_file(const std::string& name, const std::string& text) {
    return write_file(make_temp_dir(), name, text);
}

tessera::FrameBuffer render_at(tessera::Scene s, int chunk, int threads) {
    s.options.chunk_size = chunk;
    s.options.threads = threads;
    tessera::Renderer r;
    tessera::FrameBuffer fb;
    r.render(s, fb);
    return fb;
}

tessera::Scene parallel_ambient_scene(int w, int h) {
    tessera::Scene s;
    s.width = w;
    s.height = h;
    s.camera.projection = tessera::Projection::Parallel;
    s.camera.prp = {0, 0, 1};
    s.camera.front = 1;
    s.camera.back = -1;
    tessera::Light ambient;
    ambient.type = tessera::LightType::Ambient;
    ambient.colour = {1, 1, 1};
    s.lights = {ambient};
    return s;
}

tessera::Scene facing_quad_scene(const FacingQuad& q) {
    tessera::Scene s;
    s.width = q.width;
    s.height = q.height;
    s.background = q.background;
    s.camera = tessera::look_at(q.eye, q.eye + glm::vec3(0, 0, -1), {0, 1, 0}, q.fovy,
                                float(q.width) / float(q.height), q.near_distance, q.far_distance);
    tessera::Light ambient;
    ambient.type = tessera::LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    auto mesh = std::make_shared<tessera::Mesh>(tessera::make_plane(4, 4));
    mesh->normals.clear();
    mesh->colours.assign(mesh->positions.size(), q.colour);
    tessera::Object o;
    o.name = "quad";
    o.mesh = mesh;
    o.transform = glm::scale(glm::translate(glm::mat4(1.0f), q.eye + glm::vec3(0, 0, -q.distance)),
                             glm::vec3(q.half));
    s.objects.push_back(o);
    return s;
}

std::string error_message(const std::function<void()>& f) {
    try {
        f();
    } catch (const tessera::Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than tessera::Error: " << e.what();
        return "";
    }
    ADD_FAILURE() << "threw nothing";
    return "";
}

std::string source_path(const std::string& relative) {
    return (fs::path(TESSERA_SOURCE_DIR) / relative).string();
}

std::vector<int> coverage_count(const std::vector<ScreenTriangle>& tris, int w, int h,
                                tessera::FillRule rule) {
    using namespace tessera;
    std::vector<int> count(std::size_t(w) * h, 0);
    // Padded as the depth check's vector kernels need (DepthChunk).
    std::vector<float> depth(count.size() + kMaxSimdLanes);
    std::vector<std::uint32_t> id(count.size() + kMaxSimdLanes);
    for (const ScreenTriangle& t : tris) {
        const ScreenVertex v[3] = {
            {t[0].x, t[0].y, 0.5f, 1}, {t[1].x, t[1].y, 0.5f, 1}, {t[2].x, t[2].y, 0.5f, 1}};
        VertexAttributes attr[3] = {};
        SetupParams params;
        params.fill_rule = rule;
        params.width = w;
        params.height = h;
        Primitive p{};
        if (setup_triangle(v, attr, nullptr, nullptr, params, p) != SetupResult::Ok) continue;
        DepthChunk dc{{0, 0, w, h}, depth.data(), id.data()};
        clear_depth_chunk(dc);
        DepthCheckCounters counters;
        depth_check(p, 7, DepthFunc::Always, false, dc, counters);
        for (std::size_t i = 0; i < count.size(); ++i) count[i] += id[i] == 7;
    }
    return count;
}

std::vector<ScreenTriangle> grid_triangles(const std::vector<glm::vec2>& g, int n) {
    std::vector<ScreenTriangle> tris;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::vec2 a = g[j * (n + 1) + i], b = g[j * (n + 1) + i + 1];
            const glm::vec2 c = g[(j + 1) * (n + 1) + i], d = g[(j + 1) * (n + 1) + i + 1];
            if ((i + j) % 2) {
                tris.push_back({a, b, d});
                tris.push_back({a, c, d});
            } else {
                tris.push_back({a, b, c});
                tris.push_back({b, d, c});
            }
        }
    return tris;
}

void for_each_simd_target(const std::function<void()>& body) {
    const std::vector<std::string> targets = tessera::simd_targets();
    ASSERT_FALSE(targets.empty());
    for (const std::string& t : targets) {
        ASSERT_TRUE(tessera::use_simd_target(t));
        ASSERT_EQ(tessera::simd_target(), t);
        SCOPED_TRACE("SIMD target " + t);
        body();
    }
    tessera::use_simd_target("");
}

bool same_bits_or_both_nan(const glm::vec4& a, const glm::vec4& b) {
    for (int k = 0; k < 4; ++k)
        if (std::memcmp(&a[k], &b[k], sizeof a[k]) != 0 && !(std::isnan(a[k]) && std::isnan(b[k])))
            return false;
    return true;
}
