// Rendering a frame: the scene in, an RGBA8 image and a depth buffer out. A Renderer keeps the
// frame's memory (bins, primitives, chunk buffers) and reuses it for the next frame, so a
// steady-state frame allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/image_memory.h"
#include "tessera/scene.h"
#include "tessera/stats.h"

namespace tessera {

// The per-pixel outputs besides colour that a frame may also produce (docs/outputs.md). Each
// costs only when asked for: a frame without them runs the colour path alone.
struct RenderOutputs {
    bool depth = false;         // FrameBuffer::eye_depth
    bool object_id = false;     // FrameBuffer::object_id
    bool primitive_id = false;  // FrameBuffer::primitive_id
    bool normal = false;        // FrameBuffer::normal
    bool coverage = false;      // FrameBuffer::coverage and coverage_object
    // FrameBuffer::pixel_figures, with Options::counters: the instrumented model's per-pixel
    // figures (docs/architecture-model.md). Not an output of the scene, so not in any().
    bool pixel_figures = false;
    bool any() const { return depth || object_id || primitive_id || normal || coverage; }
};

// Images are row-major, row 0 at the top. The outputs not asked for are left empty. With
// anti-aliasing each output pixel describes the opaque surface most of its samples show
// (docs/outputs.md); transparent surfaces appear in colour only.
struct FrameBuffer {
    int width = 0;
    int height = 0;
    ImageVector<std::uint8_t> rgba;  // width*height*4, sRGB-encoded as given
    ImageVector<float> depth;        // width*height, window depth in [0,1], 1 = far / cleared
    // width*height: linear eye depth in scene units, the distance along the viewing direction
    // (-VPN) from the plane of the projection reference point (the eye); +inf where nothing
    ImageVector<float> eye_depth;
    ImageVector<std::uint32_t> object_id;     // width*height: 1 + index into Scene::objects, 0 none
    ImageVector<std::uint32_t> primitive_id;  // width*height: 1 + index into the object's
                                              // Mesh::triangles, 0 none
    // Asked for (RenderOutputs::pixel_figures) with Options::counters and tessera's
    // organisation: the instrumented model's per-pixel figures; empty otherwise.
    PixelFigures pixel_figures;
    ImageVector<float> normal;  // width*height*3: world-space unit face normal (by the triangle's
                                // winding, counter-clockwise = front); 0 where nothing
    // width*height*2: the two objects (1 + index into Scene::objects) whose opaque surfaces
    // cover most of the pixel's samples, most first, and the fraction of samples each covers
    // (0 and 0 for a place nobody takes): a soft mask of every object at its edges under
    // anti-aliasing, 1 or 0 without it.
    ImageVector<std::uint32_t> coverage_object;
    ImageVector<float> coverage;
};

class Renderer {
  public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders one frame of `scene` into `out` (resized as needed). Throws tessera::Error for an
    // invalid scene. The returned stats are also kept in stats().
    const Stats& render(const Scene& scene, FrameBuffer& out);
    // The same, and the outputs asked for in `outputs`; the colour is bit for bit the same.
    const Stats& render(const Scene& scene, FrameBuffer& out, const RenderOutputs& outputs);
    // Makes a width x height frame's colour and depth memory ready on another thread, its pages
    // faulted in (which a fresh process's first frame would otherwise wait for), and returns at
    // once. The next render() of a frame that size into a FrameBuffer without colour takes it.
    // For a caller that knows the size before its scene is ready, as the CLI does from the
    // viewport (LoadOptions::on_viewport): the page faults then overlap the loading.
    void prepare(int width, int height);
    const Stats& stats() const;
    // Forgets the layers' last renderings (docs/layers.md), so that the next frame renders every
    // layer: for a caller that changed what the reuse test cannot see (materials, lights).
    void reset_layers();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Writes the frame's colour as an 8-bit RGBA PNG. Writes a new file with a unique hidden name
// beside `path` (".NAME.tmp-XXXXXX", created exclusively), flushes it to disk and renames it
// over `path`, so a reader sees the old file or the whole new image, never a part. Replaces only
// a regular file or nothing: a directory, symbolic link, device, pipe or socket at `path` is an
// error, as is an empty path. On any failure the temporary file is removed. Throws
// tessera::Error.
void write_png(const FrameBuffer&, const std::string& path);

// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE (those not ignored) that
// remove write_png's temporary files, then end the process as the signal would have. For
// programs (the CLI) that want no temporary file left by an interrupted write; SIGKILL cannot be
// caught, and leaves at most the hidden temporary file.
void remove_partial_output_on_signals();

}  // namespace tessera
