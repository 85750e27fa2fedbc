// The reference renderer's inside, shared by its files: reference.cpp (the GL state of a scene and
// the frame), reference_blend.cpp (transparent layers, the multisampled framebuffer). Not a
// public header: the tests use reference.h.
#pragma once

#include <GL/osmesa.h>
#include <GL/glext.h>

#include <map>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "reference.h"
#include "resolve.h"
#include "tessera/error.h"

namespace tessera::reference {

inline GLenum gl_depth_func(DepthFunc f) {
    switch (f) {
        case DepthFunc::Never:
            return GL_NEVER;
        case DepthFunc::Less:
            return GL_LESS;
        case DepthFunc::Equal:
            return GL_EQUAL;
        case DepthFunc::LessEqual:
            return GL_LEQUAL;
        case DepthFunc::Greater:
            return GL_GREATER;
        case DepthFunc::NotEqual:
            return GL_NOTEQUAL;
        case DepthFunc::GreaterEqual:
            return GL_GEQUAL;
        case DepthFunc::Always:
            return GL_ALWAYS;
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
    std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, row 0 at the bottom
    int width = 0, height = 0;         // of the drawing buffer: the scene's times `factor`
    int factor = 1;                    // this frame's supersampling factor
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

    // Scratch, kept between frames.
    std::vector<glm::vec4> colours;  // per-vertex colours the mesh does not hold as GL wants them
    std::vector<GLuint> opaque_indices, transparent_indices;
    std::vector<Layer> layers;
    std::vector<std::uint8_t> triangle_colour, triangle_stencil;
    std::vector<float> opaque_depth, triangle_depth;

    GLuint texture_object(const std::shared_ptr<const Texture>& t);
    void make_current(int w, int h);
    void bind_msaa(int samples);
    void check(const Scene& scene, const ReferenceOptions& options) const;
    void begin_frame(const Scene& scene);
    void light_colours(float sa, float sd) const;
    void bind(const Scene& scene, const Object& obj);
    void draw_triangles(const Scene& scene, const Object& obj, const GLuint* indices,
                        std::size_t count);
    void draw_layers(const Scene& scene);
    void draw(const Scene& scene, const ReferenceOptions& options);
    void read_back(FrameBuffer& out) const;
};

}  // namespace tessera::reference
