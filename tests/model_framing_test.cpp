// Framing a bare model as model viewers do (tessera/loaders.h, ModelSceneOptions): a 3/4 view by
// default, the six axis views and the isometric one, +Y or +Z up. Checked by where the eye ends
// up relative to the model and by what a render shows: a flat model seen edge-on covers almost
// nothing, seen from the default view it covers its projected area; a cube in 3/4 view shows
// three faces, each lit differently.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "tessera/loaders.h"
#include "tessera/renderer.h"
#include "test_util.h"

namespace tessera {
namespace {

// A unit square in the YZ plane (x = 0): invisible in a view down -Z.
const char* kYzSquare = "v 0 -1 -1\nv 0 1 -1\nv 0 1 1\nv 0 -1 1\nf 1 2 3 4\n";
// A cube of edge 2 around the origin, outward faces.
const char* kCube =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 4 8 7 3\nf 1 2 6 5\n";

struct Shot {
    int pixels = 0;
    std::set<std::uint32_t> colours;
};

Shot shoot(const std::string& path, ModelView view, UpAxis up = UpAxis::Y) {
    ModelSceneOptions o;
    o.width = 160;
    o.height = 120;
    o.view = view;
    o.up = up;
    const Scene s = load_model_scene(path, o);
    Renderer r;
    FrameBuffer fb;
    r.render(s, fb);
    Shot shot;
    for (std::size_t i = 0; i < fb.rgba.size(); i += 4) {
        const std::uint32_t c = fb.rgba[i] | fb.rgba[i + 1] << 8 | fb.rgba[i + 2] << 16;
        if (c == 0) continue;
        ++shot.pixels;
        shot.colours.insert(c);
    }
    return shot;
}

TEST(ModelFraming, AModelInTheYzPlaneIsVisibleByDefault) {
    const std::string path = write_temp_file("yz.obj", kYzSquare);
    EXPECT_EQ(shoot(path, ModelView::Front).pixels, 0);  // edge on
    EXPECT_GT(shoot(path, ModelView::ThreeQuarter).pixels, 160 * 120 / 20);
    // Seen square on from the right, the square fills its framed area: side 2 of a sphere of
    // radius sqrt 2 framed at r / sin(22.5 deg) * 1.1 covers H cos(22.5 deg) / (1.1 sqrt 2) px.
    const double side = 120 * std::cos(22.5 * 3.14159265358979 / 180) / (1.1 * std::sqrt(2.0));
    EXPECT_NEAR(shoot(path, ModelView::Right).pixels, side * side, 0.03 * side * side);
    EXPECT_NEAR(shoot(path, ModelView::Left).pixels, side * side, 0.03 * side * side);
}

TEST(ModelFraming, ACubeInThreeQuarterViewShowsThreeFacesLitApart) {
    const std::string path = write_temp_file("cube.obj", kCube);
    ModelSceneOptions o;
    o.width = 160;
    o.height = 120;
    o.view = ModelView::Front;
    // Flat shading: one colour a face, so the faces seen are the colours counted.
    const auto faces = [&](ModelView v) {
        o.view = v;
        Scene s = load_model_scene(path, o);
        s.options.shading = Shading::Flat;
        Renderer r;
        FrameBuffer fb;
        r.render(s, fb);
        std::set<std::uint32_t> colours;
        for (std::size_t i = 0; i < fb.rgba.size(); i += 4) {
            const std::uint32_t c = fb.rgba[i] | fb.rgba[i + 1] << 8 | fb.rgba[i + 2] << 16;
            if (c != 0) colours.insert(c);
        }
        return colours.size();
    };
    EXPECT_EQ(faces(ModelView::Front), 1u);  // a square
    EXPECT_EQ(faces(ModelView::ThreeQuarter), 3u);
    EXPECT_EQ(faces(ModelView::Iso), 3u);
}

TEST(ModelFraming, ViewsPutTheEyeOnTheNamedSide) {
    const std::string path = write_temp_file("cube.obj", kCube);
    const auto eye = [&](ModelView v, UpAxis up) {
        ModelSceneOptions o;
        o.view = v;
        o.up = up;
        return glm::normalize(eye_position(load_model_scene(path, o).camera));
    };
    const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
    EXPECT_TRUE(near(eye(ModelView::Front, UpAxis::Y), {0, 0, 1}));
    EXPECT_TRUE(near(eye(ModelView::Back, UpAxis::Y), {0, 0, -1}));
    EXPECT_TRUE(near(eye(ModelView::Right, UpAxis::Y), {1, 0, 0}));
    EXPECT_TRUE(near(eye(ModelView::Left, UpAxis::Y), {-1, 0, 0}));
    EXPECT_TRUE(near(eye(ModelView::Top, UpAxis::Y), {0, 1, 0}));
    EXPECT_TRUE(near(eye(ModelView::Bottom, UpAxis::Y), {0, -1, 0}));
    EXPECT_TRUE(near(eye(ModelView::Iso, UpAxis::Y), glm::normalize(glm::vec3(1, 1, 1))));
    // +Z up (CAD): the front looks along +Y, the top down -Z.
    EXPECT_TRUE(near(eye(ModelView::Front, UpAxis::Z), {0, -1, 0}));
    EXPECT_TRUE(near(eye(ModelView::Top, UpAxis::Z), {0, 0, 1}));
    // The 3/4 view: above, in front and to the right.
    const glm::vec3 q = eye(ModelView::ThreeQuarter, UpAxis::Y);
    EXPECT_GT(q.x, 0.3f);
    EXPECT_GT(q.y, 0.3f);
    EXPECT_GT(q.z, 0.5f);
    const glm::vec3 qz = eye(ModelView::ThreeQuarter, UpAxis::Z);
    EXPECT_GT(qz.z, 0.3f);
    EXPECT_LT(qz.y, -0.5f);
}

}  // namespace
}  // namespace tessera
