// The public Renderer: validates the scene, then runs the pipeline on memory kept between frames.
#include "tessera/renderer.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <optional>

#include "layers.h"
#include "pipeline.h"
#include "tessera/error.h"

namespace tessera {

struct Renderer::Impl {
    FrameMemoryPtr memory = make_frame_memory();
    LayerMemory layers;  // each layer's last rendering, for reuse across frames
    Stats stats;
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

const Stats& Renderer::render(const Scene& scene, FrameBuffer& out) {
    return render(scene, out, RenderOutputs{});
}

const Stats& Renderer::render(const Scene& scene, FrameBuffer& out, const RenderOutputs& outputs) {
    validate(scene, "scene");
    if (scene.options.arithmetic == Arithmetic::Fixed && outputs.any())
        throw Error("scene: options.arithmetic: fixed does not support outputs besides rgb");
    // More threads than cores is the caller's choice (Options::threads allows 1024): without
    // raising TBB's limit for the frame, TBB would run fewer and print a warning of its own.
    std::optional<tbb::global_control> allow;
    if (scene.options.threads > tbb::info::default_concurrency())
        allow.emplace(tbb::global_control::max_allowed_parallelism,
                      static_cast<std::size_t>(scene.options.threads));
    if (!scene.layers.empty()) {
        validate_layers(scene, outputs, "scene");
        impl_->stats = render_layers(scene, *impl_->memory, impl_->layers, out);
    } else {
        impl_->stats = render_frame(scene, outputs, *impl_->memory, out);
    }
    return impl_->stats;
}

void Renderer::reset_layers() { impl_->layers.reset(); }

const Stats& Renderer::stats() const { return impl_->stats; }

}  // namespace tessera
