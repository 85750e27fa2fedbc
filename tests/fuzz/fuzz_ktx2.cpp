// Fuzz target: bytes -> load_texture_faces(), read as a KTX 2.0 file (the input follows KTX 2.0's
// identifier; seeds carry it). Every outcome must be one texture or six square faces of one size,
// each with a consistent mip chain, or a one-line tessera::Error naming the file.
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string magic("\xABKTX 20\xBB\r\n\x1A\n", 12);
    std::string bytes(reinterpret_cast<const char*>(data), size);
    if (bytes.rfind(magic, 0) != 0) bytes = magic + bytes;
    const std::string path = tessera::fuzz::write_file(
        "t.ktx2", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    try {
        const auto faces = tessera::load_texture_faces(path, tessera::fuzz::kMaxMemory);
        if (faces.size() != 1 && faces.size() != 6) std::abort();
        for (const auto& t : faces) {
            if (t->width() != faces[0]->width() || t->height() != faces[0]->height()) std::abort();
            if (faces.size() == 6 && t->width() != t->height()) std::abort();
            tessera::fuzz::check_chain(*t);
        }
    } catch (const tessera::Error& e) {
        tessera::fuzz::check_message(e.what(), path + ": ");
    }
    return 0;
}
