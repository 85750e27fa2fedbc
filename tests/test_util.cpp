// Helpers the tests share: scratch files, and catching tessera::Error messages.
#include "test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <vector>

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
