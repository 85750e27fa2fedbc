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
        tessera::fuzz::check_chain(*tessera::load_texture(path, tessera::fuzz::kMaxMemory));
    } catch (const tessera::Error& e) {
        tessera::fuzz::check_message(e.what(), path + ": ");
    }
    return 0;
}
