// The reference renderer: tessera's Scene -> fixed-function OpenGL 1.x state and vertex arrays ->
// llvmpipe (OSMesa) -> RGBA8, row 0 at the top. The GL state mirrors tessera's gl profile
// (docs/testing.md lists where the two still differ and why).
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>

#include "reference_impl.h"

namespace tessera::reference {

namespace {

void set4(GLenum light, GLenum what, glm::vec3 v, float w = 1.0f) {
    const GLfloat f[4] = {v.x, v.y, v.z, w};
    glLightfv(light, what, f);
}

void material4(GLenum what, glm::vec3 v, float a) {
    const GLfloat f[4] = {v.x, v.y, v.z, a};
    glMaterialfv(GL_FRONT_AND_BACK, what, f);
}

GLint gl_wrap(TextureWrap w) {
    switch (w) {
        case TextureWrap::Repeat: return GL_REPEAT;
        case TextureWrap::Clamp: return GL_CLAMP_TO_EDGE;
        case TextureWrap::Mirror: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

}  // namespace

void ReferenceRenderer::Impl::make_current(int w, int h) {
    if (w != width || h != height || buffer.empty()) {
        buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
        width = w;
        height = h;
    }
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
        throw Error("reference: OSMesaMakeCurrent failed");
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
}

ReferenceRenderer::ReferenceRenderer() : impl_(std::make_unique<Impl>()) {
    // 24-bit depth: the most OSMesa gives (asking for 32 gets 24); tessera's is float
    // (docs/testing.md). 8-bit stencil: the transparent layers' coverage.
    impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!impl_->ctx) throw Error("reference: cannot create an OSMesa context");
}

ReferenceRenderer::~ReferenceRenderer() {
    Impl& m = *impl_;
    if (m.ctx) {
        if ((!m.textures.empty() || m.msaa_fbo || !m.gpu.empty()) && m.width > 0 &&
            OSMesaMakeCurrent(m.ctx, m.buffer.data(), GL_UNSIGNED_BYTE, m.width, m.height)) {
            m.release();
            for (auto& [key, entry] : m.textures) glDeleteTextures(1, &entry.second);
            if (m.msaa_fbo) {
                m.fb.delete_framebuffers(1, &m.msaa_fbo);
                m.fb.delete_renderbuffers(1, &m.msaa_colour);
                m.fb.delete_renderbuffers(1, &m.msaa_depth);
            }
        }
        OSMesaDestroyContext(m.ctx);
    }
}

// Uploads tessera's mip chain level by level (not glGenerateMipmap: tessera averages in linear
// light), so that both sides filter the same texels. texel(level, x, y) has y = 0 at v = 0, which
// is GL's first row (t = 0); RGBA8 packed with R in the low byte is GL_RGBA / GL_UNSIGNED_BYTE
// on a little-endian machine.
GLuint ReferenceRenderer::Impl::texture_object(const std::shared_ptr<const Texture>& t) {
    const auto it = textures.find(t.get());
    if (it != textures.end()) return it->second.second;
    static_assert(std::endian::native == std::endian::little);
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    for (int level = 0; level < t->levels(); ++level) {
        const int w = t->level_width(level), h = t->level_height(level);
        level_scratch.resize(static_cast<std::size_t>(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                level_scratch[static_cast<std::size_t>(y) * w + x] = t->texel(level, x, y);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     level_scratch.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t->levels() - 1);
    textures.emplace(t.get(), std::make_pair(t, id));
    return id;
}

std::vector<std::uint32_t> ReferenceRenderer::decode_blocks(
    unsigned gl_format, int w, int h, const std::vector<std::uint8_t>& blocks) {
    impl_->make_current(4, 4);
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, gl_format, w, h, 0,
                           static_cast<GLsizei>(blocks.size()), blocks.data());
    std::vector<std::uint32_t> out(static_cast<std::size_t>(w) * h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    const GLenum err = glGetError();
    glDeleteTextures(1, &id);
    if (err != GL_NO_ERROR)
        throw Error(fmt::format("reference: compressed format {:#x} refused (GL error {:#x})",
                                gl_format, err));
    return out;
}

std::string ReferenceRenderer::renderer_name() const {
    const GLubyte* r = glGetString(GL_RENDERER);
    const GLubyte* v = glGetString(GL_VERSION);
    return fmt::format("{} / {}", r ? reinterpret_cast<const char*>(r) : "?",
                       v ? reinterpret_cast<const char*>(v) : "?");
}

// What fixed-function GL (or this reference) cannot express is refused, never drawn as
// something else.
void ReferenceRenderer::Impl::check(const Scene& scene, const ReferenceOptions& options) const {
    for (const Object& o : scene.objects) {
        const Material& m = scene.materials[o.material];
        if (m.texture && m.sampler.mode != TextureMode::Off &&
            o.mesh->texcoords.size() != o.mesh->positions.size())
            throw Error(
                fmt::format("reference: object '{}': material '{}' is textured but the mesh has no "
                            "texture coordinates",
                            o.name, m.name));
        // Fixed-function GL lights at the vertices with one model: Phong's (Blinn's half vector,
        // which is what tessera's Phong model is under the gl profile).
        const Shading shading = m.shading.value_or(scene.options.shading);
        if (shading != Shading::Flat && shading != Shading::Gouraud && !reflects_in_gl(m))
            throw Error(
                fmt::format("reference: object '{}': {} shading has no fixed-function counterpart",
                            o.name, to_string(shading)));
        if (m.model != LightingModel::Phong)
            throw Error(
                fmt::format("reference: object '{}': material '{}': the {} model has no "
                            "fixed-function counterpart",
                            o.name, m.name, to_string(m.model)));
    }
    check_lines_and_points(scene);
    if (scene.options.interpolation != Interpolation::Perspective)
        throw Error("reference: GL interpolates perspective-correctly; the scene asks for affine");
    if (options.msaa > 0 && options.transparency == Transparency::Layers) {
        bool any = false;
        for (const Object& o : scene.objects) {
            any = any || scene.materials[o.material].alpha < 1.0f;
            for (const glm::vec4& c : o.mesh->colours) any = any || c.a < 1.0f;
        }
        if (any)
            throw Error(
                "reference: transparent layers are read back one sample a pixel; with "
                "multisampling, blend in submission order");
    }
}

// The frame's fixed state: viewport, clear, depth, culling, camera and lights.
void ReferenceRenderer::Impl::begin_frame(const Scene& scene) {
    glViewport(0, 0, width, height);
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    const Options& o = scene.options;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(gl_depth_func(o.depth_func));
    if (o.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glFrontFace(GL_CCW);
        glCullFace(o.cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    // GL's flat shading takes the colour of each triangle's last vertex (the provoking vertex);
    // tessera lights the centroid with the face normal (docs/testing.md).
    glShadeModel(o.shading == Shading::Flat ? GL_FLAT : GL_SMOOTH);
    // Tessera renormalizes normals after the modeling transformation's inverse transpose.
    glEnable(GL_NORMALIZE);
    // Tessera interpolates texture coordinates perspective-correctly (affine is refused).
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    set_fog(scene);

    cam = gl_camera(scene.camera);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(cam.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(cam.eye_from_world));

    // Lights: positions go through the modelview current now (world -> eye).
    ambient_sum = scene_ambient(scene);
    lights.clear();
    for (const Light& l : scene.lights)
        if (l.type != LightType::Ambient) lights.push_back(&l);
    if (static_cast<GLint>(lights.size()) > max_lights)
        throw Error(
            fmt::format("reference: the scene has {} point and directional lights; "
                        "fixed-function GL has {}",
                        lights.size(), max_lights));
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, cam.local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    for (GLint i = 0; i < max_lights; ++i) {
        const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
        if (i >= static_cast<GLint>(lights.size())) {
            glDisable(id);
            continue;
        }
        const Light& l = *lights[i];
        glEnable(id);
        if (l.type == LightType::Point || l.type == LightType::Spot) {
            set4(id, GL_POSITION, l.position, 1.0f);
            glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation.x);
            glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation.y);
            glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation.z);
        } else {
            set4(id, GL_POSITION, -glm::normalize(l.direction), 0.0f);  // towards the light
            glLightf(id, GL_CONSTANT_ATTENUATION, 1.0f);
            glLightf(id, GL_LINEAR_ATTENUATION, 0.0f);
            glLightf(id, GL_QUADRATIC_ATTENUATION, 0.0f);
        }
        if (l.type == LightType::Spot) {
            set4(id, GL_SPOT_DIRECTION, glm::normalize(l.direction), 0.0f);  // by the modelview
            glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
            glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        } else {
            glLightf(id, GL_SPOT_CUTOFF, 180.0f);
        }
        set4(id, GL_SPECULAR, l.specular);
    }
}

glm::vec3 scene_ambient(const Scene& scene) {
    glm::vec3 sum(0.0f);
    for (const Light& l : scene.lights)
        if (l.type == LightType::Ambient) sum += l.colour;
    return sum;
}

// Light colours scaled for one object: ambient by sa, diffuse by sd.
void ReferenceRenderer::Impl::light_colours(float sa, float sd) const {
    const GLfloat model[4] = {sa * ambient_sum.r, sa * ambient_sum.g, sa * ambient_sum.b, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
        set4(id, GL_AMBIENT, sa * lights[i]->ambient);
        set4(id, GL_DIFFUSE, sd * lights[i]->colour);
    }
}

// The colours GL reads per vertex for the object, or nullptr where the material gives them.
const glm::vec4* ReferenceRenderer::Impl::vertex_colours(const Scene& scene, const Object& obj,
                                                         std::vector<glm::vec4>& scratch) const {
    const Mesh& mesh = *obj.mesh;
    const Material& m = scene.materials[obj.material];
    const bool has_colours = !mesh.colours.empty();
    if (mesh.normals.empty()) {
        // Tessera lights a mesh without normals by its ambient term alone, Ia ka Od; one of lines
        // and points alone not at all: Od + emission.
        const bool unlit = mesh.triangles.empty();
        scratch.resize(mesh.positions.size());
        const glm::vec4 od(m.od, 1.0f);
        for (std::size_t i = 0; i < scratch.size(); ++i) {
            const glm::vec4 c = has_colours ? mesh.colours[i] : od;
            const glm::vec3 lit =
                unlit ? glm::vec3(c) + m.emission : ambient_sum * m.ka * glm::vec3(c);
            scratch[i] = glm::vec4(glm::clamp(lit, 0.0f, 1.0f), c.a * m.alpha);
        }
        return scratch.data();
    }
    if (!has_colours) return nullptr;
    if (m.alpha >= 1.0f) return mesh.colours.data();
    // GL's alpha is the diffuse material's, the vertex colour's (bind): tessera's is that times
    // the material's.
    scratch.resize(mesh.colours.size());
    for (std::size_t i = 0; i < scratch.size(); ++i)
        scratch[i] = glm::vec4(glm::vec3(mesh.colours[i]), mesh.colours[i].a * m.alpha);
    return scratch.data();
}

// Object k's vertex arrays, from `from` (reference_vertices.cpp), and its state: modelview,
// lighting and material (or unlit colours), texture.
void ReferenceRenderer::Impl::bind(const Scene& scene, std::size_t k, VertexSource from) {
    const Object& obj = scene.objects[k];
    const Mesh& mesh = *obj.mesh;
    const Material& m = scene.materials[obj.material];
    glLoadMatrixf(glm::value_ptr(cam.eye_from_world * obj.transform));
    bind_arrays(scene, k, from);
    if (glIsEnabled(GL_COLOR_MATERIAL)) glDisable(GL_COLOR_MATERIAL);
    if (mesh.normals.empty()) {
        // The ambient term is in the vertex colours (vertex_colours).
        glDisable(GL_LIGHTING);
    } else {
        glEnable(GL_LIGHTING);
        material4(GL_SPECULAR, m.ks * m.os, 1.0f);
        material4(GL_EMISSION, glm::vec3(0.0f), 1.0f);
        // GL limits the shininess to [0, 128] (docs/testing.md).
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::min(m.n, 128.0f));
        if (!mesh.colours.empty()) {
            // Vertex colours replace Od. glColorMaterial sets the ambient and the diffuse
            // material to the same colour, so ka and kd move onto the lights instead:
            // (ka Od) Ia = Od (ka Ia), (kd Od) Ip = Od (kd Ip).
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            light_colours(m.ka, m.kd);
        } else {
            material4(GL_AMBIENT, m.ka * m.od, m.alpha);
            material4(GL_DIFFUSE, m.kd * m.od, m.alpha);
            light_colours(1.0f, 1.0f);
        }
    }
    bind_texture(m.texture, m.sampler);
    bind_environment(m);
}

// The texture and its sampler as GL texture state, or texturing off.
void ReferenceRenderer::Impl::bind_texture(const std::shared_ptr<const Texture>& texture,
                                           const Sampler& sm) {
    if (!texture || sm.mode == TextureMode::Off) {
        glDisable(GL_TEXTURE_2D);
        return;
    }
    glBindTexture(GL_TEXTURE_2D, texture_object(texture));
    set_gl_filters(GL_TEXTURE_2D, sm.filter);
    // EXT_texture_filter_anisotropic: llvmpipe's probes are its own (docs/testing.md).
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT,
                    sm.filter == TextureFilter::Anisotropic ? float(sm.max_anisotropy) : 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(sm.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(sm.wrap_t));
    // A supersampled pixel is 1/factor of the scene's on a side: lambda is log2(factor) lower,
    // which the bias gives back so that both sides read the same levels. The per-primitive rule
    // sets the level per triangle instead (draw_triangles).
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, sm.lod_bias + lod_shift);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, sm.min_lod);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, sm.max_lod);
    // replace: the texel (colour and alpha); blend (tessera: Cf times the texel colour,
    // alpha Cf's) -> GL_MODULATE, whose alpha is Af At: the same for opaque textures,
    // and alpha is not compared; decal: Cf lerped to Ct by At, alpha Cf's, as GL_DECAL.
    const GLint env = sm.mode == TextureMode::Replace ? GL_REPLACE
                      : sm.mode == TextureMode::Decal ? GL_DECAL
                                                      : GL_MODULATE;
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env);
    glEnable(GL_TEXTURE_2D);
}

// Draws `count` indices (whole triangles) of the bound object: `cpu` in memory, `gl` what
// glDrawElements reads (the same pointer, or their offset into the bound index buffer). Under the
// per-primitive level of detail (section 4.3.1: lambda = log2 sqrt(texel area / pixel area), one
// value a triangle) each triangle goes alone with GL's lambda clamped to that value (MIN_LOD =
// MAX_LOD), computed here from the triangle's window area under the GL camera and its
// texture-coordinate area.
void ReferenceRenderer::Impl::draw_triangles(const Scene& scene, const Object& obj,
                                             const GLuint* cpu, const void* gl, std::size_t count,
                                             GLenum type) {
    if (count == 0) return;
    const Material& m = scene.materials[obj.material];
    const bool per_primitive =
        m.texture && m.sampler.mode != TextureMode::Off && m.sampler.lod == LodRule::Primitive;
    if (!per_primitive) {
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), type, gl);
        return;
    }
    const Mesh& mesh = *obj.mesh;
    const glm::mat4 clip_from_object = cam.projection * cam.eye_from_world * obj.transform;
    const glm::dvec2 size(m.texture->width(), m.texture->height());
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    for (std::size_t i = 0; i + 2 < count; i += 3) {
        glm::dvec2 win[3], uv[3];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec4 c(clip_from_object * glm::vec4(mesh.positions[cpu[i + k]], 1.0f));
            if (c.w <= 0)
                throw Error(fmt::format(
                    "reference: object '{}': the per-primitive level of detail of a triangle "
                    "crossing the eye plane (tessera takes it per clipped piece)",
                    obj.name));
            win[k] = glm::dvec2((c.x / c.w + 1) * 0.5 * width, (c.y / c.w + 1) * 0.5 * height);
            uv[k] = glm::dvec2(mesh.texcoords[cpu[i + k]]) * size;
        }
        const auto area2 = [](const glm::dvec2* p) {
            return std::abs((p[1].x - p[0].x) * (p[2].y - p[0].y) -
                            (p[2].x - p[0].x) * (p[1].y - p[0].y));
        };
        const double pixels = area2(win), texels = area2(uv);
        if (pixels <= 0) continue;  // no area, no pixel
        const double lambda = 0.5 * std::log2(std::max(texels / pixels, 1e-30)) + lod_shift;
        const float level = std::clamp(static_cast<float>(lambda) + m.sampler.lod_bias,
                                       m.sampler.min_lod, m.sampler.max_lod);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, level);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, level);
        const std::size_t bytes = type == GL_UNSIGNED_SHORT ? 2 : 4;
        glDrawElements(
            GL_TRIANGLES, 3, type,
            reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(gl) + i * bytes));
    }
}

// The frame's size, supersampling and framebuffer, before anything is drawn (and before the
// geometry is uploaded, whose per-primitive display lists depend on the size).
void ReferenceRenderer::Impl::setup_frame(const Scene& scene, const ReferenceOptions& options) {
    check(scene, options);
    factor = options.msaa == 0 && scene.options.antialias != Antialias::None ? kSupersample : 1;
    antialias = factor > 1 ? scene.options.antialias : Antialias::None;
    lod_shift = std::log2(static_cast<float>(factor));
    make_current(scene.width * factor, scene.height * factor);
    if (options.msaa > 0) bind_msaa(options.msaa);
}

void ReferenceRenderer::Impl::draw(const Scene& scene, const ReferenceOptions& options) {
    setup_frame(scene, options);
    source = options.vertices;
    if (source != VertexSource::ClientArrays) upload(scene, source);  // once per scene
    begin_frame(scene);
    if (options.msaa > 0) glEnable(GL_MULTISAMPLE);

    // Opaque triangles first, in submission order, as an application would draw them; the
    // transparent ones after (a triangle is transparent where a vertex's alpha is below 1, as in
    // tessera's set-up).
    // Each object with its material's stencil state; with passes, pass by pass (transparent
    // objects are refused there), from the client arrays.
    bool any_transparent = false;
    const auto draw_opaque = [&](const Scene& s, const std::optional<Stencil>& pass_stencil) {
        for (std::size_t k = 0; k < s.objects.size(); ++k) {
            any_transparent = any_transparent || has_transparent(s, k);
            set_stencil(pass_stencil ? pass_stencil : s.materials[s.objects[k].material].stencil);
            const TriangleSet opaque = triangle_set(s, k, false);
            if (opaque.count != 0) {
                bind(s, k, source);
                draw_set(s, s.objects[k], opaque);
            }
            draw_lines_and_points(s, k);
        }
    };
    if (scene.passes.empty()) {
        draw_opaque(scene, std::nullopt);
    } else {
        if (source != VertexSource::ClientArrays)
            throw Error("reference: passes are drawn from client arrays only");
        for (const Pass& p : scene.passes) {
            begin_pass(p, scene.options.depth_func);
            draw_opaque(pass_scene(scene, p), p.stencil);
        }
    }
    end_passes(scene.options.depth_func);
    bind_environment(Material{});
    draw_rects(scene);
    if (any_transparent) {
        if (options.transparency == Transparency::Layers) {
            draw_layers(scene);
        } else {
            // What an OpenGL application does: blend the transparent triangles over what is
            // drawn, in the order given, without writing depth. Wrong wherever they overlap out
            // of order; the benchmark's llvmpipe side.
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            for (std::size_t k = 0; k < scene.objects.size(); ++k) {
                const TriangleSet transparent = triangle_set(scene, k, true);
                if (transparent.count == 0) continue;
                bind(scene, k, source);
                draw_set(scene, scene.objects[k], transparent);
            }
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
        }
    }
    if (glIsEnabled(GL_COLOR_MATERIAL)) glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_TEXTURE_2D);
    bind_environment(Material{});
    unbind_buffers();
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    if (options.msaa > 0) {
        // The resolve: llvmpipe averages each pixel's samples into OSMesa's buffer.
        glDisable(GL_MULTISAMPLE);
        fb.bind_framebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
        fb.bind_framebuffer(GL_DRAW_FRAMEBUFFER, 0);
        fb.blit_framebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                            GL_NEAREST);
        fb.bind_framebuffer(GL_FRAMEBUFFER, 0);
    }
    glFinish();
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw Error(fmt::format("reference: GL error 0x{:x}", err));
}

void ReferenceRenderer::Impl::read_back(FrameBuffer& out) const {
    out.width = width / factor;
    out.height = height / factor;
    out.depth.clear();
    if (factor > 1) {
        const std::vector<std::uint8_t> small =
            downsample(buffer, out.width, out.height, factor, antialias);
        out.rgba.assign(small.begin(), small.end());
        return;
    }
    out.rgba.resize(buffer.size());
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(buffer.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                    out.rgba.data() + static_cast<std::size_t>(y) * row);
}

void ReferenceRenderer::render(const Scene& scene, FrameBuffer& out,
                               const ReferenceOptions& options) {
    validate(scene, "reference");
    // One frame: its buffers go with it, so that no later scene (at the same address) finds them.
    try {
        impl_->draw(scene, options);
    } catch (...) {
        impl_->release();
        throw;
    }
    impl_->read_back(out);
    impl_->release();
}

std::vector<double> ReferenceRenderer::bench(const Scene& scene, int frames, int warmup,
                                             const ReferenceOptions& options) {
    return bench_sources(scene, frames, warmup, options, {options.vertices}).front();
}

std::vector<std::vector<double>> ReferenceRenderer::bench_sources(
    const Scene& scene, int frames, int warmup, const ReferenceOptions& options,
    const std::vector<VertexSource>& sources) {
    validate(scene, "reference");
    std::vector<std::vector<double>> ms(sources.size());
    try {
        // The geometry goes into GL before the clock runs, as an application loads its models.
        impl_->setup_frame(scene, options);
        for (VertexSource v : sources) impl_->upload(scene, v);
        ReferenceOptions o = options;
        const std::size_t n = sources.size();
        for (int round = 0; round < warmup + frames; ++round)
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t s = (static_cast<std::size_t>(round) + i) % n;
                o.vertices = sources[s];
                const auto t0 = std::chrono::steady_clock::now();
                impl_->draw(scene, o);  // ends with glFinish
                const auto t1 = std::chrono::steady_clock::now();
                if (round >= warmup)
                    ms[s].push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            }
    } catch (...) {
        impl_->release();
        throw;
    }
    impl_->release();
    return ms;
}

FrameBuffer render_reference(const Scene& scene, const ReferenceOptions& options) {
    // Never destroyed: llvmpipe's threads and JIT are torn down with the process.
    static ReferenceRenderer* renderer = new ReferenceRenderer;
    FrameBuffer out;
    renderer->render(scene, out, options);
    return out;
}

}  // namespace tessera::reference
