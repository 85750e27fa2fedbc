// Fuzz target: image bytes -> load_texture(), as PNG (TESSERA_FUZZ_PNG: the input follows a PNG
// signature) or as JPEG (the input follows a JPEG start-of-image marker); an input that starts
// with "DDS " is read as a .dds file by either (the PNG corpus holds .dds seeds). Every outcome
// must be a texture with a consistent mip chain, or a one-line tessera::Error naming the file.
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/texture.h"

#ifdef TESSERA_FUZZ_PNG
static const std::string kMagic("\x89PNG\r\n\x1a\n", 8);
#else
static const std::string kMagic("\xff\xd8\xff", 3);
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    // Seeds carry their magic, mutants may not.
    if (bytes.rfind(kMagic, 0) != 0 && bytes.rfind("DDS ", 0) != 0) bytes = kMagic + bytes;
    const std::string path = tessera::fuzz::write_file(
        "t.img", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    try {
        const auto t = tessera::load_texture(path, tessera::fuzz::kMaxMemory);
        int w = t->width(), h = t->height();
        for (int l = 0; l < t->levels(); ++l) {
            if (t->level_width(l) != w || t->level_height(l) != h) std::abort();
            (void)t->texel(l, w - 1, h - 1);
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
        }
        if (t->level_width(t->levels() - 1) != 1 || t->level_height(t->levels() - 1) != 1)
            std::abort();
    } catch (const tessera::Error& e) {
        tessera::fuzz::check_message(e.what(), path + ": ");
    }
    return 0;
}
