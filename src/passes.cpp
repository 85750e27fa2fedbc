// Passes over the retained scene, unrolled into the objects the geometry half draws.
#include "passes.h"

#include "rect_overlay.h"

namespace tessera {

Scene expand_passes(const Scene& scene, std::vector<int>& material_pass) {
    Scene out = scene;
    out.objects.clear();
    out.materials.clear();
    out.rects.clear();
    // Without passes (a scene with rectangles alone): the one pass of every object.
    if (out.passes.empty()) out.passes.emplace_back();
    material_pass.clear();
    const auto nm = static_cast<std::uint32_t>(scene.materials.size());
    for (std::size_t p = 0; p < out.passes.size(); ++p) {
        const Pass& pass = out.passes[p];
        for (const Material& m : scene.materials) {
            out.materials.push_back(m);
            material_pass.push_back(static_cast<int>(p));
        }
        for (const Object& o : scene.objects) {
            bool drawn = pass.objects.empty();
            for (const std::string& name : pass.objects) drawn = drawn || name == o.name;
            if (!drawn) continue;
            Object d = o;
            d.transform = pass.transform * o.transform;
            d.material = static_cast<std::uint32_t>(p) * nm + o.material;
            out.objects.push_back(std::move(d));
        }
    }
    add_rect_overlays(scene, out, material_pass);
    return out;
}

}  // namespace tessera
