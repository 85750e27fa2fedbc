// gl_spheres: the bench spheres scene (shared/bench-scenes.md) drawn by a minimal OpenGL program
// through Mesa's llvmpipe (OSMesa): one UV sphere mesh in a vertex and an index buffer object,
// drawn 144 times, one frame, written as PNG with libpng. What `tessera render` is held against
// for the whole process (bench/cold_frame.sh); no tessera code, so it costs what an application's
// would.
#include <GL/osmesa.h>
// clang-format off
#include <GL/glext.h>
// clang-format on
#include <png.h>
#include <zlib.h>

#include "core/png_encode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "gl_spheres: %s\n", what);
    std::exit(2);
}

// The buffer-object entry points (OpenGL 1.5), from OSMesa.
PFNGLGENBUFFERSPROC gen_buffers;
PFNGLBINDBUFFERPROC bind_buffer;
PFNGLBUFFERDATAPROC buffer_data;

template <class F>
void get(F& f, const char* name) {
    f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
    if (!f) fail(name);
}

// One vertex as the buffer holds it, interleaved: llvmpipe fetches a vertex's attributes from
// one cache line.
struct Vertex {
    float p[3], n[3];
};

// tessera's make_sphere (src/scene/generators.cpp), the same vertices in the same order: the
// south pole, stacks - 1 rings of slices + 1 vertices (the seam duplicated), the north pole;
// triangles counter-clockwise seen from outside, poles as single triangles.
void make_sphere(float radius, int stacks, int slices, std::vector<Vertex>& v,
                 std::vector<unsigned>& tris) {
    const double pi = std::numbers::pi;
    const auto put = [&](float x, float y, float z) {
        // glm::normalize: v * (1 / sqrt(dot(v, v))).
        const float inv = 1.0f / std::sqrt((x * x + y * y) + z * z);
        v.push_back({{radius * x, radius * y, radius * z}, {x * inv, y * inv, z * inv}});
    };
    put(0, -1, 0);
    for (int i = 1; i < stacks; ++i) {
        const double phi = pi * double(i) / double(stacks);
        const auto y = float(-std::cos(phi));
        const auto ring = float(std::sin(phi));
        for (int j = 0; j <= slices; ++j) {
            const double a = 2.0 * pi * double(j % slices) / double(slices);
            put(ring * float(std::sin(a)), y, ring * float(std::cos(a)));
        }
    }
    put(0, 1, 0);
    const unsigned south = 0, north = unsigned(v.size() - 1), row = unsigned(slices + 1);
    const auto at = [&](int i, int j) { return 1 + unsigned(i - 1) * row + unsigned(j); };
    const auto tri = [&](unsigned a, unsigned b, unsigned c) {
        tris.insert(tris.end(), {a, b, c});
    };
    for (int j = 0; j < slices; ++j) {
        tri(south, at(1, j + 1), at(1, j));
        tri(at(stacks - 1, j), at(stacks - 1, j + 1), north);
    }
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            tri(at(i, j), at(i, j + 1), at(i + 1, j + 1));
            tri(at(i, j), at(i + 1, j + 1), at(i + 1, j));
        }
}

// How the PNG is encoded: by tessera's own encoder (in bands on every core; level 1, Paeth,
// run-length strategy) by default, so that the whole-process comparison encodes alike; by libpng
// when any of the settings below is given.
struct PngSettings {
    bool libpng = false;
    int level = 1;
    std::string filter = "paeth";  // adaptive, none, sub, up or paeth
    bool rle = true;               // zlib's Z_RLE strategy, else its default
};

int png_filter(const std::string& name) {
    if (name == "adaptive") return PNG_ALL_FILTERS;
    if (name == "none") return PNG_FILTER_NONE;
    if (name == "sub") return PNG_FILTER_SUB;
    if (name == "up") return PNG_FILTER_UP;
    if (name == "paeth") return PNG_FILTER_PAETH;
    return -1;
}

void write_png(const char* path, const std::vector<unsigned char>& rgba, int w, int h,
               const PngSettings& settings) {
    std::FILE* f = std::fopen(path, "wb");
    if (!f) fail("cannot open the output");
    if (!settings.libpng) {
        // OSMesa's row 0 is the bottom one: the top row is the last, rows -4 w bytes apart.
        const std::vector<std::uint8_t> file =
            tessera::encode_png(w, h, 8, 4, rgba.data() + std::size_t(h - 1) * std::size_t(w) * 4,
                                -std::ptrdiff_t(w) * 4);
        if (std::fwrite(file.data(), 1, file.size(), f) != file.size() || std::fclose(f) != 0)
            fail("cannot write the output");
        return;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (!png || !info || setjmp(png_jmpbuf(png))) fail("libpng failed");
    png_init_io(png, f);
    png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, settings.level);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, png_filter(settings.filter));
    png_set_compression_strategy(png, settings.rle ? Z_RLE : Z_DEFAULT_STRATEGY);
    png_write_info(png, info);
    // OSMesa's row 0 is the bottom one.
    for (int y = h - 1; y >= 0; --y)
        png_write_row(png, rgba.data() + std::size_t(y) * std::size_t(w) * 4);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(f) != 0) fail("cannot write the output");
}

void light4(GLenum what, float r, float g, float b, float a) {
    const GLfloat v[4] = {r, g, b, a};
    glLightfv(GL_LIGHT0, what, v);
}

// One frame in the state of bench-scenes.md, as tessera_reference sets it
// (tests/reference/reference.cpp); its milliseconds up to glFinish, when the image is in the
// colour buffer.
double draw_frame(int width, int height, GLsizei count, bool short_indices) {
    const auto t0 = Clock::now();
    glViewport(0, 0, width, height);
    glDisable(GL_DITHER);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double near = 0.5, far = 500.0, top = near * std::tan(std::numbers::pi / 8);  // fovy 45
    const double right = top * width / height;
    glFrustum(-right, right, -top, top, near, far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -11.11f);  // eye (0, 0, 11.11) looking at the origin, up +Y
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat model_ambient[4] = {0.15f, 0.15f, 0.18f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    light4(GL_POSITION, -3.0f, 4.0f, 6.0f, 1.0f);  // world space: through the view matrix
    light4(GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_DIFFUSE, 1.0f, 0.95f, 0.9f, 1.0f);
    light4(GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.02f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.002f);
    const GLfloat specular[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 16; ++c) {
            const GLfloat colour[4] = {0.3f + 0.7f * float(c) / 15, 0.3f + 0.6f * float(r) / 8,
                                       0.9f - 0.6f * float(c) / 15, 1.0f};
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
            glPushMatrix();
            glTranslatef(float(c) - 7.5f, float(r) - 4.0f, (r + c) % 2 ? 0.3f : -0.3f);
            glDrawElements(GL_TRIANGLES, count, short_indices ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                           nullptr);
            glPopMatrix();
        }
    glFinish();
    return ms_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
    int stacks = 14, width = 1920, height = 1080;
    int frames = 0;
    PngSettings png;
    const char* out = "gl_spheres.png";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--stacks" && more)
            stacks = std::atoi(argv[++i]);
        else if (a == "--width" && more)
            width = std::atoi(argv[++i]);
        else if (a == "--height" && more)
            height = std::atoi(argv[++i]);
        else if (a == "--png-level" && more)
            png.level = std::atoi(argv[++i]), png.libpng = true;
        else if (a == "--png-filter" && more)
            png.filter = argv[++i], png.libpng = true;
        else if (a == "--png-zlib-default")
            png.rle = false, png.libpng = true;
        else if (a == "--png-libpng")
            png.libpng = true;
        else if (a == "--frames" && more)
            frames = std::atoi(argv[++i]);
        else if (a == "-o" && more)
            out = argv[++i];
        else {
            std::fprintf(stderr,
                         "usage: gl_spheres [--stacks S (14)] [--width W] [--height H] [-o PNG] "
                         "[--png-level 0-9 (1)] [--png-filter adaptive|none|sub|up|paeth (paeth)] "
                         "[--png-zlib-default] [--png-libpng] [--frames N]\n"
                         "The PNG is tessera's encoder's by default; any --png option encodes "
                         "with libpng (level 1, Paeth, run-length unless given otherwise); "
                         "--png-zlib-default: zlib's default strategy instead of run-length.\n"
                         "--frames: N warm frames after the first, their median printed too.\n"
                         "LP_NUM_THREADS sets llvmpipe's rasterizer threads.\n");
            return 2;
        }
    }
    if (stacks < 2 || width < 1 || height < 1 || png.level < 0 || png.level > 9 || frames < 0 ||
        png_filter(png.filter) < 0)
        fail("bad argument");

    const auto t0 = Clock::now();
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) fail("no OSMesa context");
    std::vector<unsigned char> rgba(std::size_t(width) * std::size_t(height) * 4);
    if (!OSMesaMakeCurrent(ctx, rgba.data(), GL_UNSIGNED_BYTE, width, height))
        fail("OSMesaMakeCurrent failed");
    get(gen_buffers, "glGenBuffers");
    get(bind_buffer, "glBindBuffer");
    get(buffer_data, "glBufferData");
    const double context_ms = ms_since(t0);

    const auto t1 = Clock::now();
    std::vector<Vertex> vertices;
    std::vector<unsigned> indices;
    make_sphere(0.62f, stacks, 2 * stacks, vertices, indices);
    GLuint buffers[2];
    gen_buffers(2, buffers);
    bind_buffer(GL_ARRAY_BUFFER, buffers[0]);
    buffer_data(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                GL_STATIC_DRAW);
    bind_buffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    // 16-bit indices where they fit, as an application would (half the index bytes).
    const bool short_indices = vertices.size() <= 65536;
    if (short_indices) {
        std::vector<unsigned short> s(indices.begin(), indices.end());
        buffer_data(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.size() * 2), s.data(), GL_STATIC_DRAW);
    } else {
        buffer_data(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 4), indices.data(),
                    GL_STATIC_DRAW);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(0));
    glNormalPointer(GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(3 * sizeof(float)));
    const double upload_ms = ms_since(t1);

    const auto count = GLsizei(indices.size());
    const double first_ms = draw_frame(width, height, count, short_indices);
    if (glGetError() != GL_NO_ERROR) fail("GL error");
    // Warm frames (--frames): the shaders are compiled, the buffers made; their median.
    double median_ms = 0;
    if (frames > 0) {
        std::vector<double> ms;
        for (int i = 0; i < frames; ++i)
            ms.push_back(draw_frame(width, height, count, short_indices));
        std::sort(ms.begin(), ms.end());
        median_ms = ms[ms.size() / 2];
    }

    const auto t3 = Clock::now();
    write_png(out, rgba, width, height, png);
    const double png_ms = ms_since(t3);
    std::printf(
        "wrote %s: %dx%d, %zu triangles; context %.1f ms, mesh and upload %.1f ms, first frame "
        "%.1f ms, png %.1f ms\n",
        out, width, height, 144 * indices.size() / 3, context_ms, upload_ms, first_ms, png_ms);
    if (frames > 0) std::printf("median frame %.3f ms of %d warm frames\n", median_ms, frames);
    OSMesaDestroyContext(ctx);
    return 0;
}
