// Fuzz target: a glTF file (a .glb when the input starts with "glTF", else .gltf JSON) and, after
// a line "#BIN", the bytes of m.bin it may name as an external buffer -> load_gltf(). Every
// outcome must be a model whose meshes the pipeline can draw, or a one-line tessera::Error naming
// the file.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::size_t split = glb ? std::string::npos : bytes.find("\n#BIN\n");
    const std::string main = bytes.substr(0, split);
    const std::string bin = split == std::string::npos ? "" : bytes.substr(split + 6);
    const std::string path = tessera::fuzz::write_file(
        glb ? "m.glb" : "m.gltf", reinterpret_cast<const std::uint8_t*>(main.data()), main.size());
    tessera::fuzz::write_file("m.bin", reinterpret_cast<const std::uint8_t*>(bin.data()),
                              bin.size());
    try {
        const tessera::LoadedModel m = tessera::load_gltf(path, tessera::fuzz::kMaxMemory);
        if (m.parts.empty() || m.parts.size() != m.part_material.size() ||
            m.parts.size() != m.part_transform.size())
            std::abort();
        tessera::Scene s;
        s.width = s.height = 8;
        s.materials = m.materials;
        for (std::size_t k = 0; k < m.parts.size(); ++k) {
            const tessera::Mesh& mesh = *m.parts[k];
            // Something to draw (validate() checks the indices).
            if (m.part_material[k] >= m.materials.size() ||
                (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()))
                std::abort();
            for (const glm::vec3& n : mesh.normals)
                if (!(std::fabs(glm::length(n) - 1.0f) < 1e-3f)) std::abort();
            s.objects.push_back({"part", m.parts[k], m.part_transform[k], m.part_material[k]});
        }
        // Indices in range, numbers finite, transforms invertible, materials in range.
        tessera::validate(s, "fuzz");
    } catch (const tessera::Error& e) {
        // One line, naming the glTF, or an image file it names (then the glTF in brackets).
        tessera::fuzz::check_message(e.what(), tessera::fuzz::scratch_dir() + "/");
    }
    return 0;
}
