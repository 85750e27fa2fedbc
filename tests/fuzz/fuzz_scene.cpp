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
        // A model's or texture's error names that file first.
        const std::string what = e.what();
        tessera::fuzz::check_message(
            e.what(), what.rfind(TESSERA_SOURCE_DIR, 0) == 0 ? TESSERA_SOURCE_DIR : "fuzz.json");
    }
    return 0;
}
