// The image is a function of the scene alone: bitwise identical for every chunk size and thread
// count (chunks share no mutable state; bins keep submission order).
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "tessera/tessera.h"
#include "test_util.h"

namespace tessera {
namespace {

TEST(Determinism, ChunkSizesAndThreadCountsGiveIdenticalImages) {
    for (const GalleryScene& g : gallery(203, 141)) {  // odd sizes: partial chunks at the edges
        const FrameBuffer ref = render_at(g.scene, 32, 1);
        for (int chunk : {8, 16, 32, 64}) {
            for (int threads : {1, 2, 7}) {
                const FrameBuffer fb = render_at(g.scene, chunk, threads);
                ASSERT_EQ(fb.rgba, ref.rgba)
                    << g.name << " chunk " << chunk << " threads " << threads;
                ASSERT_EQ(fb.depth, ref.depth)
                    << g.name << " chunk " << chunk << " threads " << threads;
            }
        }
    }
}

TEST(Determinism, ReusedRendererGivesTheSameFrame) {
    const GalleryScene g = gallery(160, 120).back();
    Renderer r;
    FrameBuffer a, b;
    r.render(g.scene, a);
    Scene other = gallery(160, 120).front().scene;
    r.render(other, b);  // a different frame in between: nothing may leak into the next one
    r.render(g.scene, b);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.depth, b.depth);
}

// Renderer::prepare only makes memory ready: the frame is the same prepared at its size, at
// another size (the memory is then not taken), prepared twice, or not prepared at all.
TEST(Determinism, PreparedFrameIsTheUnpreparedFrame) {
    const GalleryScene g = gallery(203, 141).back();
    Renderer plain;
    FrameBuffer ref;
    plain.render(g.scene, ref);
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{203, 141}, {64, 48}, {0, 5}}) {
        Renderer r;
        r.prepare(320, 200);  // replaced by the next
        r.prepare(w, h);
        FrameBuffer fb;
        r.render(g.scene, fb);
        ASSERT_EQ(fb.rgba, ref.rgba) << w << "x" << h;
        ASSERT_EQ(fb.depth, ref.depth) << w << "x" << h;
    }
    Renderer unused;
    unused.prepare(640, 480);  // and never rendered with: its destructor waits for the memory
}

}  // namespace
}  // namespace tessera
