// Fuzz target: an OBJ file and, after a line "#MTL", the MTL file it may name as m.mtl ->
// load_obj(). Every outcome must be a model whose meshes the pipeline can draw, or a one-line
// tessera::Error naming the OBJ or the MTL.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::size_t split = text.find("\n#MTL\n");
    const std::string obj = text.substr(0, split);
    const std::string mtl = split == std::string::npos ? "" : text.substr(split + 6);
    const std::string obj_path = tessera::fuzz::write_file(
        "m.obj", reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size());
    tessera::fuzz::write_file("m.mtl", reinterpret_cast<const std::uint8_t*>(mtl.data()),
                              mtl.size());
    try {
        const tessera::LoadedModel m = tessera::load_obj(obj_path, tessera::fuzz::kMaxMemory);
        if (m.parts.empty() || m.parts.size() != m.part_material.size()) std::abort();
        for (std::size_t k = 0; k < m.parts.size(); ++k) {
            const tessera::Mesh& mesh = *m.parts[k];
            // Something to draw: triangles, lines or points, each naming vertices it has.
            if (m.part_material[k] >= m.materials.size() ||
                (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()))
                std::abort();
            const auto in_range = [&](std::uint32_t v) { return v < mesh.positions.size(); };
            for (const tessera::Triangle& t : mesh.triangles)
                for (const std::uint32_t v : t.v)
                    if (!in_range(v)) std::abort();
            for (const tessera::Line& l : mesh.lines)
                if (!in_range(l.v[0]) || !in_range(l.v[1])) std::abort();
            for (const std::uint32_t v : mesh.points)
                if (!in_range(v)) std::abort();
            for (const glm::vec3& n : mesh.normals)
                if (!(std::fabs(glm::length(n) - 1.0f) < 1e-3f)) std::abort();
        }
        tessera::Scene s;
        s.width = s.height = 8;
        for (const auto& part : m.parts) s.objects.push_back({"part", part, glm::mat4(1.0f), 0});
        tessera::validate(s, "fuzz");  // positions finite, attribute lists consistent
    } catch (const tessera::Error& e) {
        // One line, naming the OBJ or MTL, or a texture an MTL names (any path) and then the MTL.
        const std::string what = e.what();
        if (what.find("(map_Kd of material ") == std::string::npos)
            tessera::fuzz::check_message(e.what(), tessera::fuzz::scratch_dir() + "/");
        tessera::fuzz::check_message(e.what(), "");
    }
    return 0;
}
