// Fuzz target: scene JSON text -> parse_scene(), resolving model and texture paths against
// tests/fuzz/files (an OBJ with its MTL, a PNG and a JPEG). Every outcome must be a scene or a
// one-line tessera::Error naming a file; any other exception, crash, leak or sanitizer report is
// a finding.
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tessera::LoadOptions options;
    options.max_memory = tessera::fuzz::kMaxMemory;
    try {
        const tessera::Scene s = tessera::parse_scene(
            text, "fuzz.json", TESSERA_SOURCE_DIR "/tests/fuzz/files", options);
        tessera::validate(s, "fuzz.json");  // what the loader returns is always a valid scene
    } catch (const tessera::Error& e) {
        // One line, naming the scene, or naming a model or texture file first and then the key
        // of the scene that refers to it.
        const std::string what = e.what();
        if (what.rfind("fuzz.json", 0) != 0 &&
            what.find(" (referenced by fuzz.json: ") == std::string::npos)
            tessera::fuzz::check_message(e.what(), "fuzz.json");
        tessera::fuzz::check_message(e.what(), "");
    }
    return 0;
}
