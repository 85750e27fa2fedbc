// Images for the comparison: scenes recoloured per triangle, and the PSNR / difference of two
// images (reference.h).
#include "reference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "tessera/error.h"

namespace tessera::reference {

Scene unlit_triangles(const Scene& in, const std::function<glm::vec4(std::uint32_t)>& colour) {
    Scene s = in;
    Light ambient;
    ambient.type = LightType::Ambient;
    ambient.colour = glm::vec3(1.0f);
    s.lights = {ambient};
    Material unlit;
    unlit.name = "unlit";
    unlit.ka = 1.0f;
    unlit.kd = 0.0f;
    unlit.ks = 0.0f;
    s.materials = {unlit};
    std::uint32_t id = 0;
    for (Object& o : s.objects) {
        Mesh m;
        const Mesh& src = *o.mesh;
        for (const Triangle& t : src.triangles) {
            const glm::vec4 c = colour(id++);
            Triangle nt;
            for (int k = 0; k < 3; ++k) {
                nt.v[k] = static_cast<std::uint32_t>(m.positions.size());
                m.positions.push_back(src.positions[t.v[k]]);
                m.colours.push_back(c);
            }
            m.triangles.push_back(nt);
        }
        o.mesh = std::make_shared<const Mesh>(std::move(m));
        o.material = 0;
    }
    return s;
}

Comparison compare(const FrameBuffer& a, const FrameBuffer& b, int tolerance) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
        throw Error(fmt::format("compare: images differ in size ({}x{} and {}x{})", a.width,
                                a.height, b.width, b.height));
    Comparison c;
    c.pixels = static_cast<std::size_t>(a.width) * a.height;
    double squared = 0;
    for (std::size_t i = 0; i < c.pixels; ++i) {
        int worst = 0;
        for (int k = 0; k < 3; ++k) {
            const int d = std::abs(int(a.rgba[i * 4 + k]) - int(b.rgba[i * 4 + k]));
            squared += double(d) * d;
            worst = std::max(worst, d);
        }
        if (worst > tolerance) ++c.over;
        c.max_difference = std::max(c.max_difference, worst);
    }
    const double mse = squared / (3.0 * double(c.pixels));
    c.psnr =
        mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return c;
}

FrameBuffer difference_image(const FrameBuffer& a, const FrameBuffer& b, int tolerance, int gain) {
    FrameBuffer d;
    d.width = a.width;
    d.height = a.height;
    d.rgba.assign(a.rgba.size(), 0);
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < pixels && i * 4 < b.rgba.size(); ++i) {
        int worst = 0;
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(int(a.rgba[i * 4 + k]) - int(b.rgba[i * 4 + k])));
        const auto grey = static_cast<std::uint8_t>(std::min(255, worst * gain));
        d.rgba[i * 4 + 0] = grey;
        d.rgba[i * 4 + 1] = worst > tolerance ? 0 : grey;
        d.rgba[i * 4 + 2] = worst > tolerance ? 0 : grey;
        if (worst > tolerance) d.rgba[i * 4 + 0] = 255;
        d.rgba[i * 4 + 3] = 255;
    }
    return d;
}

}  // namespace tessera::reference
