// Fuzz target: the whole pipeline through the public Renderer API. The input bytes choose a small
// frame, the pipeline options, a camera, lights, a material (textured or not) and triangles whose
// coordinates include huge (up to the largest float), tiny, denormal, degenerate and
// (for validate() to refuse) NaN and infinite values. A render must either refuse the scene with a
// one-line tessera::Error or give an image of the frame's size whose depths lie in [0, 1], the same
// bits for chunk sizes 8 and 32.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz_util.h"
#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/renderer.h"

namespace {

using namespace tessera;

// Reads the input as a stream of choices; past its end every choice is 0.
class Bytes {
  public:
    Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
    int below(int n) { return byte() % n; }
    bool flag() { return byte() & 1; }
    // Mostly ordinary coordinates, sometimes the values that break float arithmetic.
    float coordinate() {
        const std::uint8_t kind = byte();
        if (kind < 160) return (static_cast<float>(byte()) - 128.0f) / 32.0f;
        switch (kind % 12) {
            case 0: return 0.0f;
            case 1: return 1e6f * (flag() ? 1 : -1);
            case 2: return 3e38f * (flag() ? 1 : -1);
            case 3: return 1e-30f;
            case 4: return std::numeric_limits<float>::denorm_min();
            case 5: return 1e12f * (flag() ? 1 : -1);
            case 6: return std::numeric_limits<float>::quiet_NaN();
            case 7: return std::numeric_limits<float>::infinity() * (flag() ? 1 : -1);
            default: {
                std::uint32_t bits = 0;
                for (int k = 0; k < 4; ++k) bits = bits << 8 | byte();
                float f;
                std::memcpy(&f, &bits, 4);
                return f;
            }
        }
    }
    float unit() { return static_cast<float>(byte()) / 255.0f; }
    glm::vec3 vec3() { return {coordinate(), coordinate(), coordinate()}; }

  private:
    const std::uint8_t* d_;
    std::size_t n_, i_ = 0;
};

Scene make_scene(Bytes& in) {
    Scene s;
    s.width = 1 + in.below(48);
    s.height = 1 + in.below(48);
    Options& o = s.options;
    o.clip = in.flag() ? ClipMode::Clip : ClipMode::Scissor;
    o.shading = static_cast<Shading>(in.below(4));
    o.depth_func = static_cast<DepthFunc>(in.below(8));
    o.cull = static_cast<CullMode>(in.below(3));
    o.interpolation = in.flag() ? Interpolation::Perspective : Interpolation::Affine;
    o.antialias = static_cast<Antialias>(in.below(3));
    o.profile = in.flag() ? Profile::Thesis : Profile::GL;
    o.threads = 1;
    if (in.flag()) {
        s.camera = look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 20.0f + 100.0f * in.unit(),
                           static_cast<float>(s.width) / static_cast<float>(s.height),
                           0.01f + in.unit(), 50.0f);
    } else {
        s.camera.vrp = in.vec3();
        s.camera.prp = {0.0f, 0.0f, 1.0f + 4.0f * in.unit()};
        s.camera.projection = in.flag() ? Projection::Perspective : Projection::Parallel;
    }
    const int lights = in.below(4);
    for (int i = 0; i < lights; ++i) {
        Light l;
        l.type = static_cast<LightType>(in.below(3));
        l.colour = glm::vec3(in.unit());
        l.position = in.vec3();
        l.direction = in.vec3();
        s.lights.push_back(l);
    }
    Material& m = s.materials[0];
    m.ks = in.unit();
    m.n = 100.0f * in.unit();
    m.alpha = in.flag() ? 1.0f : in.unit();
    m.model = static_cast<LightingModel>(in.below(4));
    if (in.flag()) {
        m.texture = make_procedural_texture(in.flag() ? "checker" : "rings", 1 + in.below(16));
        m.sampler.filter = static_cast<TextureFilter>(in.below(4));
        m.sampler.mode = static_cast<TextureMode>(in.below(4));
        m.sampler.lod = in.flag() ? LodRule::Pixel : LodRule::Primitive;
    }
    auto mesh = std::make_shared<Mesh>();
    const int vertices = 3 + in.below(9);
    for (int i = 0; i < vertices; ++i) mesh->positions.push_back(in.vec3());
    const bool normals = in.flag(), colours = in.flag(), texcoords = in.flag();
    for (int i = 0; i < vertices; ++i) {
        if (normals) mesh->normals.push_back(in.vec3());
        if (colours) mesh->colours.emplace_back(in.unit(), in.unit(), in.unit(), in.unit());
        if (texcoords) mesh->texcoords.emplace_back(in.coordinate(), in.coordinate());
    }
    const int triangles = 1 + in.below(12);
    for (int t = 0; t < triangles; ++t)
        mesh->triangles.push_back(Triangle{{static_cast<std::uint32_t>(in.below(vertices)),
                                            static_cast<std::uint32_t>(in.below(vertices)),
                                            static_cast<std::uint32_t>(in.below(vertices))}});
    glm::mat4 transform(1.0f);
    if (in.flag())
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) transform[c][r] = in.coordinate();
    s.objects.push_back({"fuzz", mesh, transform, 0});
    return s;
}

// A property broken: says which, for the crash report, and stops.
[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_raster: %s\n", what);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    Scene scene = make_scene(in);
    // One renderer for every input, as an application keeps one: its frame memory is reused, so
    // what one frame leaves behind meets the next.
    static Renderer renderer;
    FrameBuffer a, b;
    try {
        scene.options.chunk_size = 32;
        renderer.render(scene, a);
    } catch (const Error& e) {
        tessera::fuzz::check_message(e.what(), "scene: ");
        return 0;
    }
    if (a.width != scene.width || a.height != scene.height ||
        a.rgba.size() != static_cast<std::size_t>(a.width) * a.height * 4 ||
        a.depth.size() != static_cast<std::size_t>(a.width) * a.height)
        broken("the image is not of the frame's size");
    for (const float d : a.depth)
        if (!(d >= 0.0f && d <= 1.0f)) broken("a depth outside [0, 1]");
    scene.options.chunk_size = 8;
    renderer.render(scene, b);
    if (a.rgba != b.rgba) broken("the image differs between chunk sizes 32 and 8");
    return 0;
}
