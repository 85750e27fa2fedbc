// The reference renderer's inside, shared by its files: reference.cpp (the GL state of a scene and
// the frame), reference_blend.cpp (transparent layers, the multisampled framebuffer),
// reference_vertices.cpp (where GL reads vertices from). Not a public header: the tests use
// reference.h.
#pragma once

// osmesa.h first: glext.h needs gl.h's types.
#include <GL/osmesa.h>
// clang-format off
#include <GL/glext.h>
// clang-format on
#include <fmt/format.h>

#include <map>
#include <memory>
#include <vector>

#include "reference.h"
#include "resolve.h"
#include "tessera/error.h"

namespace tessera::reference {

// A sampler's filter as GL's minification and magnification filters of a mip-mapped texture
// bound to `target`.
inline void set_gl_filters(GLenum target, TextureFilter filter) {
    GLint min_filter = GL_LINEAR_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
    if (filter == TextureFilter::Nearest) {
        min_filter = GL_NEAREST_MIPMAP_NEAREST;
        mag_filter = GL_NEAREST;
    } else if (filter == TextureFilter::Bilinear) {
        min_filter = GL_LINEAR_MIPMAP_NEAREST;
    }
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mag_filter);
}

inline GLenum gl_depth_func(DepthFunc f) {
    switch (f) {
        case DepthFunc::Never: return GL_NEVER;
        case DepthFunc::Less: return GL_LESS;
        case DepthFunc::Equal: return GL_EQUAL;
        case DepthFunc::LessEqual: return GL_LEQUAL;
        case DepthFunc::Greater: return GL_GREATER;
        case DepthFunc::NotEqual: return GL_NOTEQUAL;
        case DepthFunc::GreaterEqual: return GL_GEQUAL;
        case DepthFunc::Always: return GL_ALWAYS;
    }
    return GL_LESS;
}

// The entry points past OpenGL 1.x that the multisampled benchmark variant needs, from OSMesa.
struct FramebufferApi {
    PFNGLGENFRAMEBUFFERSPROC gen_framebuffers = nullptr;
    PFNGLDELETEFRAMEBUFFERSPROC delete_framebuffers = nullptr;
    PFNGLBINDFRAMEBUFFERPROC bind_framebuffer = nullptr;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC check_framebuffer_status = nullptr;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC framebuffer_renderbuffer = nullptr;
    PFNGLGENRENDERBUFFERSPROC gen_renderbuffers = nullptr;
    PFNGLDELETERENDERBUFFERSPROC delete_renderbuffers = nullptr;
    PFNGLBINDRENDERBUFFERPROC bind_renderbuffer = nullptr;
    PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC renderbuffer_storage_multisample = nullptr;
    PFNGLBLITFRAMEBUFFERPROC blit_framebuffer = nullptr;

    template <class F>
    static void get(F& f, const char* name) {
        f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
        if (!f) throw Error(fmt::format("reference: OSMesa has no {}", name));
    }
    void load() {
        if (blit_framebuffer) return;
        get(gen_framebuffers, "glGenFramebuffers");
        get(delete_framebuffers, "glDeleteFramebuffers");
        get(bind_framebuffer, "glBindFramebuffer");
        get(check_framebuffer_status, "glCheckFramebufferStatus");
        get(framebuffer_renderbuffer, "glFramebufferRenderbuffer");
        get(gen_renderbuffers, "glGenRenderbuffers");
        get(delete_renderbuffers, "glDeleteRenderbuffers");
        get(bind_renderbuffer, "glBindRenderbuffer");
        get(renderbuffer_storage_multisample, "glRenderbufferStorageMultisample");
        get(blit_framebuffer, "glBlitFramebuffer");
    }
};

// The buffer-object entry points (OpenGL 1.5), from OSMesa as the framebuffer ones are.
struct BufferApi {
    PFNGLGENBUFFERSPROC gen_buffers = nullptr;
    PFNGLDELETEBUFFERSPROC delete_buffers = nullptr;
    PFNGLBINDBUFFERPROC bind_buffer = nullptr;
    PFNGLBUFFERDATAPROC buffer_data = nullptr;
    PFNGLBUFFERSUBDATAPROC buffer_sub_data = nullptr;
    void load() {
        if (buffer_sub_data) return;
        FramebufferApi::get(gen_buffers, "glGenBuffers");
        FramebufferApi::get(delete_buffers, "glDeleteBuffers");
        FramebufferApi::get(bind_buffer, "glBindBuffer");
        FramebufferApi::get(buffer_data, "glBufferData");
        FramebufferApi::get(buffer_sub_data, "glBufferSubData");
    }
};

// One object's geometry held by GL (VertexSource::BufferObjects or DisplayLists), made once per
// scene. The vertex buffer interleaves each vertex's attributes (position, normal, the colour GL
// is given, texture coordinates; absent ones left out), so that a vertex is fetched from one
// place; the index buffer holds the opaque triangles' indices, then the transparent ones', in
// 16 bits where the vertices allow it (half the bytes), else 32.
struct GpuObject {
    GLuint vertex_buffer = 0, index_buffer = 0;
    GLsizei stride = 0;                                            // bytes a vertex
    std::size_t normals_at = 0, colours_at = 0, texcoords_at = 0;  // bytes into a vertex
    bool has_normals = false, has_colours = false, has_texcoords = false;
    GLenum index_type = GL_UNSIGNED_INT;
    std::vector<GLuint> indices;   // opaque then transparent: the per-primitive level of detail
    std::size_t opaque_count = 0;  // indices of opaque triangles, the first ones in `indices`
    GLuint opaque_list = 0, transparent_list = 0;  // display lists, 0 where there is none
};

// Throws for lines and points the reference cannot draw as tessera does (reference_lines.cpp).
void check_lines_and_points(const Scene& scene);
// A perfect cube-mapped mirror, which the reference draws with GL_REFLECTION_MAP
// (reference_environment.cpp): per-pixel shading is then allowed, the lighting not showing.
bool reflects_in_gl(const Material& m);

// The scene's fog as glFog state, or fog disabled (reference_fog.cpp).
void set_fog(const Scene& scene);

// reference_stencil.cpp: a stencil state (none: the test disabled); a pass's masks, depth
// function and depth clear, and their reset after the last pass; the objects a pass draws, with
// its transformation after their own.
void set_stencil(const std::optional<Stencil>& s);
void begin_pass(const Pass& p, DepthFunc scene_depth_func);
void end_passes(DepthFunc scene_depth_func);
Scene pass_scene(const Scene& scene, const Pass& p);

// One object's triangles of one kind (opaque or transparent) as the frame draws them.
struct TriangleSet {
    const GLuint* cpu = nullptr;    // the indices in memory (the per-primitive level of detail)
    const void* gl = nullptr;       // glDrawElements' argument: `cpu`, or a byte offset into the
                                    // bound index buffer
    std::size_t count = 0;          // indices: three a triangle
    GLenum type = GL_UNSIGNED_INT;  // of the indices GL reads (`cpu` is 32-bit always)
    GLuint list = 0;                // the display list drawing them instead, or 0
};

// The sum of the scene's ambient lights (GL's light-model ambient).
glm::vec3 scene_ambient(const Scene& scene);

// The indices of the object's transparent (or opaque) triangles into `out`: a triangle is
// transparent where a vertex's alpha times the material's is below 1, as in tessera's set-up.
void select_triangles(const Scene& scene, const Object& obj, bool transparent,
                      std::vector<GLuint>& out);

// The factor the reference supersamples an anti-aliased scene by: tessera's samples are the
// 4x4 grid's (or its checkerboard), which are the pixel centres of an image 4 times as wide and
// as high.
inline constexpr int kSupersample = 4;

struct ReferenceRenderer::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<std::uint8_t> buffer;       // OSMesa's colour buffer, row 0 at the bottom
    int width = 0, height = 0;              // of the drawing buffer: the scene's times `factor`
    int factor = 1;                         // this frame's supersampling factor
    Antialias antialias = Antialias::None;  // this frame's: which of a block's samples count
    GLint max_lights = 8;
    // GL texture objects holding tessera's own mip chains, one per texture (the shared_ptr keeps
    // the key alive, so a pointer is never reused for another texture).
    std::map<const Texture*, std::pair<std::shared_ptr<const Texture>, GLuint>> textures;
    std::vector<std::uint32_t> level_scratch;

    // The multisampled framebuffer of ReferenceOptions::msaa, for one size and sample count.
    FramebufferApi fb;
    GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
    int msaa_width = 0, msaa_height = 0, msaa_samples = 0;

    // This frame's camera and lights.
    GLCamera cam;
    glm::vec3 ambient_sum{0.0f};
    std::vector<const Light*> lights;
    float lod_shift = 0;  // log2(factor): the level of detail the supersampled pixels lose

    // The frame's vertex source and, for the two that live in GL, the objects' geometry (of the
    // scene at `uploaded`, objects in order).
    VertexSource source = VertexSource::ClientArrays;
    BufferApi buffers;
    std::vector<GpuObject> gpu;
    const Scene* uploaded = nullptr;
    bool buffers_made = false, lists_made = false;  // for `uploaded`
    bool buffers_bound = false;  // a buffer object is bound to GL_ARRAY_BUFFER or the index one

    // Scratch, kept between frames.
    std::vector<glm::vec4> colours;  // per-vertex colours the mesh does not hold as GL wants them
    std::vector<GLuint> opaque_indices, transparent_indices;
    std::vector<float> interleaved;       // upload's vertices
    std::vector<GLushort> short_indices;  // upload's 16-bit indices
    std::vector<Layer> layers;
    std::vector<std::uint8_t> triangle_colour, triangle_stencil;
    std::vector<float> opaque_depth, triangle_depth;

    GLuint texture_object(const std::shared_ptr<const Texture>& t);
    void make_current(int w, int h);
    void bind_msaa(int samples);
    void check(const Scene& scene, const ReferenceOptions& options) const;
    void setup_frame(const Scene& scene, const ReferenceOptions& options);
    void begin_frame(const Scene& scene);
    void light_colours(float sa, float sd) const;
    // Object k's state (modelview, lighting, material, texture) and its vertex arrays from `from`.
    void bind(const Scene& scene, std::size_t k, VertexSource from);
    void bind_texture(const std::shared_ptr<const Texture>& texture, const Sampler& sampler);
    // The material's cube map and texgen, or none (reference_environment.cpp).
    void bind_environment(const Material& m);
    std::map<const Texture*, GLuint> cube_textures;  // by the first face
    // The scene's rectangles after everything else (reference_stencil.cpp).
    void draw_rects(const Scene& scene);
    const glm::vec4* vertex_colours(const Scene& scene, const Object& obj,
                                    std::vector<glm::vec4>& scratch) const;
    void bind_arrays(const Scene& scene, std::size_t k, VertexSource from);
    void unbind_buffers();
    void upload(const Scene& scene, VertexSource from);
    void release();
    bool has_transparent(const Scene& scene, std::size_t k) const;
    TriangleSet triangle_set(const Scene& scene, std::size_t k, bool transparent);
    void draw_set(const Scene& scene, const Object& obj, const TriangleSet& set);
    void draw_triangles(const Scene& scene, const Object& obj, const GLuint* cpu, const void* gl,
                        std::size_t count, GLenum type = GL_UNSIGNED_INT);
    void draw_layers(const Scene& scene);
    // Object k's lines and points (reference_lines.cpp), from client arrays, after its opaque
    // triangles as tessera sets them up.
    void draw_lines_and_points(const Scene& scene, std::size_t k);
    void draw(const Scene& scene, const ReferenceOptions& options);
    void read_back(FrameBuffer& out) const;
};

}  // namespace tessera::reference
