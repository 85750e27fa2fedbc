// The public Renderer: validates the scene, then runs the pipeline on memory kept between frames.
#include "tessera/renderer.h"

#include "pipeline.h"

namespace tessera {

struct Renderer::Impl {
    FrameMemoryPtr memory = make_frame_memory();
    Stats stats;
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

const Stats& Renderer::render(const Scene& scene, FrameBuffer& out) {
    validate(scene, "scene");
    impl_->stats = render_frame(scene, *impl_->memory, out);
    return impl_->stats;
}

const Stats& Renderer::stats() const { return impl_->stats; }

}  // namespace tessera
