// The reference renderer: a tessera scene drawn by Mesa's llvmpipe through OSMesa with the
// fixed-function OpenGL 1.x state equivalent to the scene's, into an offscreen RGBA8 buffer; and
// the image comparison the differential tests use (docs/testing.md). Not part of the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "tessera/renderer.h"
#include "tessera/scene.h"

namespace tessera::reference {

// The GL projection matrix for tessera's camera, built from the camera's parameters (glFrustum's
// or glOrtho's matrix, with the oblique shear), not from tessera's own matrices, so that the two
// are independent. It applies to eye coordinates: `eye_from_world` is the modelview, a rigid map
// putting the centre of projection (PRP) at the origin with the VRC axes u, v, n as x, y, z.
struct GLCamera {
    glm::mat4 eye_from_world;
    glm::mat4 projection;
    bool local_viewer;  // perspective: the viewer at the eye; parallel: at infinity along +z (VPN)
};
GLCamera gl_camera(const Camera&);

// How the reference draws transparent triangles (alpha below 1 at a vertex).
enum class Transparency {
    // Each alone into a cleared buffer, read back and composited per pixel by depth on the CPU
    // (resolve.h): exact and order-independent, intersections included; what tessera's A-buffer
    // is compared with. One read-back a triangle: for small scenes.
    Layers,
    // Blended by GL (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) after the opaque ones, in the order given,
    // depth writes off: what an OpenGL application does, wrong where surfaces overlap out of
    // order; the benchmark's llvmpipe side.
    Submission,
};

// Where llvmpipe reads the vertices from. The images are the same (the same vertices reach GL);
// the benchmark gives llvmpipe the fastest (tessera_reference --vertices, docs/benchmarks.md).
enum class VertexSource {
    // The mesh's own arrays in application memory (glVertexPointer and friends), read by GL again
    // every frame, with the index lists built per frame: what the differential tests use.
    ClientArrays,
    // Vertex and index buffer objects (GL 1.5, GL_STATIC_DRAW) filled once per scene before the
    // first frame, one vertex buffer and one index buffer per object: what an application does
    // with static geometry.
    BufferObjects,
    // One display list per object and triangle set (opaque, transparent), compiled once per scene
    // from the client arrays: Mesa stores the vertices in its own buffers.
    DisplayLists,
};

struct ReferenceOptions {
    Transparency transparency = Transparency::Layers;
    VertexSource vertices = VertexSource::ClientArrays;
    // 0: the scene's anti-aliasing decides: none draws one sample a pixel; abuffer8 and abuffer16
    // draw the scene 4 times as wide and high (the level of detail biased back by 2) and average
    // each 4x4 block over tessera's samples, which are that block's pixel centres. Above 0:
    // llvmpipe's own multisampling with this many samples a pixel (the benchmark's anti-aliased
    // variant; its sample positions are not tessera's).
    int msaa = 0;
};

// Owns one OSMesa context (llvmpipe). Create one per process and reuse it: llvmpipe compiles its
// shaders per state the first time it sees them. The thread count is llvmpipe's, read from
// LP_NUM_THREADS when the first context is created.
class ReferenceRenderer {
  public:
    ReferenceRenderer();
    ~ReferenceRenderer();
    ReferenceRenderer(const ReferenceRenderer&) = delete;
    ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

    // Draws `scene` and reads it back into `out` (row 0 at the top, as tessera's; depth left
    // empty). Throws tessera::Error for what fixed-function GL cannot express (more than
    // GL_MAX_LIGHTS point and directional lights, per-pixel shading, lighting models other than
    // Phong's, affine interpolation), for the per-primitive level of detail of a triangle
    // crossing the eye plane, and for transparent layers under multisampling.
    void render(const Scene& scene, FrameBuffer& out, const ReferenceOptions& options = {});

    // Draws the scene `frames` times after `warmup` untimed frames, glFinish before each clock
    // stop, and returns each timed frame's milliseconds. Buffer objects and display lists
    // (options.vertices) are made before the first frame and deleted after the last, untimed.
    std::vector<double> bench(const Scene& scene, int frames, int warmup,
                              const ReferenceOptions& options = {});

    // bench for several vertex sources at once: frame by frame in turn (each round starting at
    // the next source), so that a drift in the machine's speed hits each alike; `warmup` untimed
    // rounds first. Returns each source's frame milliseconds, in the order of `sources`.
    std::vector<std::vector<double>> bench_sources(const Scene& scene, int frames, int warmup,
                                                   const ReferenceOptions& options,
                                                   const std::vector<VertexSource>& sources);

    std::string renderer_name() const;

    // Mesa's own decoding of compressed texels: `blocks` (w/4 x h/4 blocks, w and h multiples of
    // 4, rows of blocks in order) uploaded with glCompressedTexImage2D as `gl_format`
    // (GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, ..._DXT5_EXT, GL_COMPRESSED_RGBA_BPTC_UNORM) and read
    // back with glGetTexImage: texel (x, y) at [y * w + x], y = 0 the first row of blocks' top
    // row, RGBA8 packed with R in the low byte.
    std::vector<std::uint32_t> decode_blocks(unsigned gl_format, int w, int h,
                                             const std::vector<std::uint8_t>& blocks);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The scene with every triangle one unlit colour, colour(i) for the frame's i-th triangle (one
// ambient light of 1, ka 1, nothing else): a pixel then shows only which triangle won it, or with
// anti-aliasing how many of its samples each won.
Scene unlit_triangles(const Scene& in, const std::function<glm::vec4(std::uint32_t)>& colour);

// One-shot form for tests: renders with a process-wide ReferenceRenderer.
FrameBuffer render_reference(const Scene& scene, const ReferenceOptions& options = {});

// Two RGBA8 images compared over their RGB channels (alpha is not compared: the opaque path's
// alpha is the material's, which GL does not write the same way without blending).
struct Comparison {
    double psnr = 0;         // dB over R, G, B; infinity for identical images
    std::size_t pixels = 0;  // width * height
    std::size_t over = 0;    // pixels with a channel differing by more than `tolerance`
    int max_difference = 0;  // the largest channel difference, 0..255
    double over_fraction() const { return pixels ? double(over) / double(pixels) : 0.0; }
};
Comparison compare(const FrameBuffer& a, const FrameBuffer& b, int tolerance = 2);

// An image showing where a and b differ: black where equal, grey to white with the largest
// channel difference (scaled by `gain`), red where it exceeds `tolerance`.
FrameBuffer difference_image(const FrameBuffer& a, const FrameBuffer& b, int tolerance = 2,
                             int gain = 16);

}  // namespace tessera::reference
