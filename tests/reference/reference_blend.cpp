// The reference renderer's transparency and multisampling: transparent triangles drawn one by one
// and composited per pixel by depth (the tests' exact mode), and the 4-sample framebuffer of the
// benchmark's anti-aliased variant.
#include "reference_impl.h"

#include <algorithm>

namespace tessera::reference {

// The indices of the object's transparent (or opaque) triangles into `out`: a triangle is
// transparent where a vertex's alpha times the material's is below 1, as in tessera's set-up.
void select_triangles(const Scene& scene, const Object& obj, bool transparent,
                      std::vector<GLuint>& out) {
    out.clear();
    const Mesh& mesh = *obj.mesh;
    const float material_alpha = scene.materials[obj.material].alpha;
    for (const Triangle& t : mesh.triangles) {
        float a = material_alpha;
        if (!mesh.colours.empty())
            for (std::uint32_t v : t.v) a = std::min(a, mesh.colours[v].a * material_alpha);
        if ((a < 1.0f) == transparent) out.insert(out.end(), t.v, t.v + 3);
    }
}

// Binds (making it first if the size or count changed) a framebuffer of `samples` samples a
// pixel, colour RGBA8 and depth 24 + stencil 8, the size of the drawing buffer.
void ReferenceRenderer::Impl::bind_msaa(int samples) {
    fb.load();
    if (msaa_fbo == 0 || msaa_width != width || msaa_height != height || msaa_samples != samples) {
        if (msaa_fbo) {
            fb.delete_framebuffers(1, &msaa_fbo);
            fb.delete_renderbuffers(1, &msaa_colour);
            fb.delete_renderbuffers(1, &msaa_depth);
        }
        GLint max_samples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        if (samples > max_samples)
            throw Error(fmt::format("reference: llvmpipe has at most {} samples a pixel, not {}",
                                    max_samples, samples));
        fb.gen_framebuffers(1, &msaa_fbo);
        fb.gen_renderbuffers(1, &msaa_colour);
        fb.gen_renderbuffers(1, &msaa_depth);
        fb.bind_renderbuffer(GL_RENDERBUFFER, msaa_colour);
        fb.renderbuffer_storage_multisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
        fb.bind_renderbuffer(GL_RENDERBUFFER, msaa_depth);
        fb.renderbuffer_storage_multisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width,
                                            height);
        fb.bind_framebuffer(GL_FRAMEBUFFER, msaa_fbo);
        fb.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                    msaa_colour);
        fb.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                    msaa_depth);
        if (fb.check_framebuffer_status(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error(fmt::format("reference: a {}-sample framebuffer is not complete", samples));
        msaa_width = width;
        msaa_height = height;
        msaa_samples = samples;
    }
    fb.bind_framebuffer(GL_FRAMEBUFFER, msaa_fbo);
}

// Transparency, exactly: the opaque image and depth are kept; then each transparent triangle is
// drawn alone into a cleared buffer (stencil marks what it covers, depth what it is at), read
// back, and kept at each pixel where it passes the depth function against the opaque depth. The
// layers are then composited by depth on the CPU (resolve.cpp), as tessera's A-buffer resolves
// its fragments, whatever order they came in, and through each other where they intersect.
void ReferenceRenderer::Impl::draw_layers(const Scene& scene) {
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    glFinish();
    opaque_depth.resize(pixels);
    triangle_depth.resize(pixels);
    triangle_stencil.resize(pixels);
    triangle_colour.resize(pixels * 4);
    std::vector<std::uint8_t> opaque_colour = buffer;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, opaque_depth.data());
    layers.clear();

    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glDepthFunc(GL_ALWAYS);  // one triangle does not hide itself; its depth is written
    glDepthMask(GL_TRUE);
    for (const Object& obj : scene.objects) {
        select_triangles(scene, obj, true, transparent_indices);
        if (transparent_indices.empty()) continue;
        bind(scene, obj);
        for (std::size_t i = 0; i < transparent_indices.size(); i += 3) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            draw_triangles(scene, obj, transparent_indices.data() + i, 3);
            glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE,
                         triangle_stencil.data());
            glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT,
                         triangle_depth.data());
            glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, triangle_colour.data());
            for (std::size_t p = 0; p < pixels; ++p) {
                if (!triangle_stencil[p] ||
                    !depth_passes(scene.options.depth_func, triangle_depth[p], opaque_depth[p]))
                    continue;
                Layer l{static_cast<std::uint32_t>(p), triangle_depth[p], {}};
                std::copy_n(triangle_colour.data() + p * 4, 4, l.rgba);
                layers.push_back(l);
            }
        }
    }
    glDisable(GL_STENCIL_TEST);
    glDepthFunc(gl_depth_func(scene.options.depth_func));
    glFinish();
    // Back into OSMesa's own buffer (the same memory it draws into).
    std::copy(opaque_colour.begin(), opaque_colour.end(), buffer.begin());
    composite_layers(layers, buffer);
}

}  // namespace tessera::reference
