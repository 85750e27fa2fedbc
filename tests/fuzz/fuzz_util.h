// Fuzz targets' shared helpers (libFuzzer, docs/testing.md): a scratch folder per process for the
// files a loader must read, and the checks every error must pass (one line, naming the file).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tessera/texture.h"

namespace tessera::fuzz {

// Memory a fuzzed input may ask for: well inside libFuzzer's 2 GB RSS limit.
inline constexpr std::uint64_t kMaxMemory = 1ull << 30;

// A folder of this process's own, in memory where the machine has /dev/shm.
inline const std::string& scratch_dir() {
    static const std::string dir = [] {
        std::string pattern = access("/dev/shm", W_OK) == 0 ? "/dev/shm/tessera-fuzz-XXXXXX"
                                                            : "/tmp/tessera-fuzz-XXXXXX";
        if (!mkdtemp(pattern.data())) std::abort();
        return pattern;
    }();
    return dir;
}

inline std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const std::string path = scratch_dir() + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

// An error message must be one line and start with what it names; anything else is a bug, and
// the fuzzer is stopped on it.
inline void check_message(const char* what, const std::string& must_start) {
    if (std::strchr(what, '\n') != nullptr || std::string(what).rfind(must_start, 0) != 0) {
        std::fprintf(stderr, "bad error message (must start with '%s'): %s\n", must_start.c_str(),
                     what);
        std::abort();
    }
}

// A texture's mip chain must halve down to 1x1, and every level's last texel must be readable.
inline void check_chain(const Texture& t) {
    int w = t.width(), h = t.height();
    for (int l = 0; l < t.levels(); ++l) {
        if (t.level_width(l) != w || t.level_height(l) != h) std::abort();
        (void)t.texel(l, w - 1, h - 1);
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    if (t.level_width(t.levels() - 1) != 1 || t.level_height(t.levels() - 1) != 1) std::abort();
}

}  // namespace tessera::fuzz
