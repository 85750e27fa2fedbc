// The public Renderer: validates the scene, then runs the pipeline on memory kept between frames.
#include "tessera/renderer.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <new>
#include <optional>
#include <thread>

#include "layers.h"
#include "pipeline.h"
#include "tessera/error.h"

namespace tessera {

struct Renderer::Impl {
    FrameMemoryPtr memory = make_frame_memory();
    LayerMemory layers;  // each layer's last rendering, for reuse across frames
    Stats stats;
    FrameBuffer prepared;  // prepare()'s colour and depth, made by `preparing`
    std::thread preparing;
    ~Impl() { finish_preparing(); }
    void finish_preparing() {
        if (preparing.joinable()) preparing.join();
    }
};

namespace {

// One write a page: the kernel maps (and zeroes) each page at its first write. The values are
// left for the frame, which writes every pixel.
template <typename T>
void touch_pages(ImageVector<T>& v) {
    auto* bytes = reinterpret_cast<unsigned char*>(v.data());
    const std::size_t n = v.size() * sizeof(T);
    for (std::size_t i = 0; i < n; i += 4096) bytes[i] = 0;
}

}  // namespace

void Renderer::prepare(int width, int height) {
    impl_->finish_preparing();
    impl_->prepared = FrameBuffer{};
    if (width < 1 || height < 1 || width > kMaxViewport || height > kMaxViewport) return;
    impl_->preparing = std::thread([fb = &impl_->prepared, width, height] {
        try {
            const std::size_t pixels = static_cast<std::size_t>(width) * height;
            fb->rgba.resize(pixels * 4);
            fb->depth.resize(pixels);
            touch_pages(fb->rgba);
            touch_pages(fb->depth);
            fb->width = width;
            fb->height = height;
        } catch (const std::bad_alloc&) {
            // Nothing prepared: the frame allocates its own memory, and says so if it cannot.
            *fb = FrameBuffer{};
        }
    });
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

const Stats& Renderer::render(const Scene& scene, FrameBuffer& out) {
    return render(scene, out, RenderOutputs{});
}

const Stats& Renderer::render(const Scene& scene, FrameBuffer& out, const RenderOutputs& outputs) {
    validate(scene, "scene");
    impl_->finish_preparing();
    if (FrameBuffer& p = impl_->prepared; p.width > 0) {  // prepare()'s, taken or given up
        if (out.rgba.empty() && p.width == scene.width && p.height == scene.height) {
            out.rgba = std::move(p.rgba);
            out.depth = std::move(p.depth);
        }
        p = FrameBuffer{};
    }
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
