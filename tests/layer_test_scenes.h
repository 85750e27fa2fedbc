// Layer images and layered scenes for the tests of image layers and of the compositor's counts
// (tests/layers_test.cpp, tests/compositor_counts_test.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "compositor/compositor.h"
#include "tessera/tessera.h"

namespace tessera::layer_test {

// A synthetic layer image: premultiplied RGBA8 from a function of the texel.
struct Image {
    int w, h;
    std::vector<std::uint8_t> rgba;
    LayerImage layer(const Affine2& warp = {}) const {
        LayerImage l;
        l.width = w;
        l.height = h;
        l.rgba = rgba.data();
        l.warp = warp;
        return l;
    }
};

template <typename F>
Image make_image(int w, int h, F texel) {
    Image im{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::array<int, 4> t = texel(x, y);
            for (int c = 0; c < 4; ++c)
                im.rgba[(static_cast<std::size_t>(y) * w + x) * 4 + c] =
                    static_cast<std::uint8_t>(t[c]);
        }
    return im;
}

inline Affine2 affine(double a, double b, double c, double d, double e, double f) {
    Affine2 m;
    m.m[0] = a, m.m[1] = b, m.m[2] = c, m.m[3] = d, m.m[4] = e, m.m[5] = f;
    return m;
}

// Two quads under a parallel camera (16 pixels a unit), the back one past the window, the front
// one within it (pixels 8..32 by 8..40), and an ambient light of 1 with ka 1, kd 0:
// each pixel's colour is its material's Od (alpha its material's alpha).
inline std::string quads_scene(const std::string& layers, const std::string& back_layer,
                               const std::string& front_layer, double front_alpha,
                               const std::string& extra = "") {
    return R"({"viewport": {"width": 64, "height": 48, "background": [0.1, 0.2, 0.3]},
      "camera": {"vrp": [0, 0, 0], "vpn": [0, 0, 1], "vup": [0, 1, 0], "prp": [0, 0, 10],
                 "window": [-2, 2, -1.5, 1.5], "front": 5, "back": -5, "projection": "parallel"},
      "lights": [{"type": "ambient", "colour": [1, 1, 1]}],
      "materials": [{"name": "b", "ka": 1, "kd": 0, "od": [0.8, 0.3, 0.2]},
                    {"name": "f", "ka": 1, "kd": 0, "od": [0.1, 0.6, 0.9], "alpha": )" +
           std::to_string(front_alpha) + R"(}],
      "layers": )" +
           layers + extra + R"(,
      "objects": [
        {"name": "back", "material": "b", )" +
           back_layer + R"(
         "mesh": {"positions": [[-3, -3, -1], [3, -3, -1], [3, 3, -1], [-3, 3, -1]],
                  "triangles": [[0, 1, 2], [0, 2, 3]]}},
        {"name": "front", "material": "f", )" +
           front_layer + R"(
         "mesh": {"positions": [[-1.5, -1, 1], [0, -1, 1], [0, 1, 1], [-1.5, 1, 1]],
                  "triangles": [[0, 1, 2], [0, 2, 3]]}}]})";
}

inline FrameBuffer render(const Scene& s) {
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    return fb;
}

}  // namespace tessera::layer_test
