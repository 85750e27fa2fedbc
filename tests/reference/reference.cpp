// The reference renderer: tessera's Scene -> fixed-function OpenGL 1.x state and vertex arrays ->
// llvmpipe (OSMesa) -> RGBA8, row 0 at the top. The GL state mirrors tessera's gl profile
// (docs/testing.md lists where the two still differ and why).
#include "reference.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "tessera/error.h"

namespace tessera::reference {

GLCamera gl_camera(const Camera& c) {
    // The VRC axes (Foley et al. section 6.5): n along VPN, u = VUP x n, v = n x u.
    const glm::vec3 n = glm::normalize(c.vpn);
    const glm::vec3 u = glm::normalize(glm::cross(c.vup, n));
    const glm::vec3 v = glm::cross(n, u);
    const glm::vec3 eye = c.vrp + c.prp.x * u + c.prp.y * v + c.prp.z * n;

    GLCamera g;
    glm::mat4 r(1.0f);  // rows u, v, n (glm is column-major: m[col][row])
    for (int i = 0; i < 3; ++i) {
        r[i][0] = u[i];
        r[i][1] = v[i];
        r[i][2] = n[i];
    }
    glm::mat4 t(1.0f);
    t[3] = glm::vec4(-eye, 1.0f);
    g.eye_from_world = r * t;

    glm::mat4 p(0.0f);
    if (c.projection == Projection::Perspective) {
        // Eye coordinates put the PRP at the origin: the view plane (n = 0 in VRC) lies at
        // distance prp.n, the front and back planes at prp.n - front and prp.n - back. glFrustum
        // takes the window scaled onto the near plane, offset by the PRP's u, v.
        const double dz = c.prp.z;
        const double zn = c.prp.z - c.front, zf = c.prp.z - c.back;
        const double l = (c.umin - c.prp.x) * zn / dz, rr = (c.umax - c.prp.x) * zn / dz;
        const double b = (c.vmin - c.prp.y) * zn / dz, tt = (c.vmax - c.prp.y) * zn / dz;
        p[0][0] = float(2 * zn / (rr - l));
        p[1][1] = float(2 * zn / (tt - b));
        p[2][0] = float((rr + l) / (rr - l));
        p[2][1] = float((tt + b) / (tt - b));
        p[2][2] = float(-(zf + zn) / (zf - zn));
        p[2][3] = -1.0f;
        p[3][2] = float(-2 * zf * zn / (zf - zn));
        g.projection = p;
        g.local_viewer = true;
    } else {
        // Back to VRC (undo the PRP translation), shear the direction of projection
        // (window centre - PRP) onto -n, then glOrtho on the window with near = -front,
        // far = -back.
        glm::mat4 to_vrc(1.0f);
        to_vrc[3] = glm::vec4(c.prp, 1.0f);
        glm::mat4 shear(1.0f);
        shear[2][0] = (0.5f * (c.umin + c.umax) - c.prp.x) / c.prp.z;
        shear[2][1] = (0.5f * (c.vmin + c.vmax) - c.prp.y) / c.prp.z;
        const double l = c.umin, rr = c.umax, b = c.vmin, tt = c.vmax;
        const double zn = -c.front, zf = -c.back;
        p[0][0] = float(2 / (rr - l));
        p[1][1] = float(2 / (tt - b));
        p[2][2] = float(-2 / (zf - zn));
        p[3][0] = float(-(rr + l) / (rr - l));
        p[3][1] = float(-(tt + b) / (tt - b));
        p[3][2] = float(-(zf + zn) / (zf - zn));
        p[3][3] = 1.0f;
        g.projection = p * shear * to_vrc;
        g.local_viewer = false;
    }
    return g;
}

namespace {

GLenum gl_depth_func(DepthFunc f) {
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
        case TextureWrap::Repeat:
            return GL_REPEAT;
        case TextureWrap::Clamp:
            return GL_CLAMP_TO_EDGE;
        case TextureWrap::Mirror:
            return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

}  // namespace

struct ReferenceRenderer::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, row 0 at the bottom
    int width = 0, height = 0;
    std::vector<glm::vec4> unlit;  // scratch: colours of meshes without normals
    GLint max_lights = 8;
    // GL texture objects holding tessera's own mip chains, one per texture (the shared_ptr keeps
    // the key alive, so a pointer is never reused for another texture).
    std::map<const Texture*, std::pair<std::shared_ptr<const Texture>, GLuint>> textures;
    std::vector<std::uint32_t> level_scratch;

    GLuint texture_object(const std::shared_ptr<const Texture>& t);

    void make_current(int w, int h) {
        if (w != width || h != height || buffer.empty()) {
            buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
            width = w;
            height = h;
        }
        if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
            throw Error("reference: OSMesaMakeCurrent failed");
        glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    }

    void draw(const Scene& scene);
    void read_back(FrameBuffer& out) const;
};

ReferenceRenderer::ReferenceRenderer() : impl_(std::make_unique<Impl>()) {
    // 24-bit depth: the most OSMesa gives (asking for 32 gets 24); tessera's is float
    // (docs/testing.md).
    impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!impl_->ctx) throw Error("reference: cannot create an OSMesa context");
}

ReferenceRenderer::~ReferenceRenderer() {
    if (impl_->ctx) {
        if (!impl_->textures.empty() && impl_->width > 0 &&
            OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                              impl_->height))
            for (auto& [key, entry] : impl_->textures) glDeleteTextures(1, &entry.second);
        OSMesaDestroyContext(impl_->ctx);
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

std::string ReferenceRenderer::renderer_name() const {
    const GLubyte* r = glGetString(GL_RENDERER);
    const GLubyte* v = glGetString(GL_VERSION);
    return fmt::format("{} / {}", r ? reinterpret_cast<const char*>(r) : "?",
                       v ? reinterpret_cast<const char*>(v) : "?");
}

void ReferenceRenderer::Impl::draw(const Scene& scene) {
    // TODO(#6): transparency, blended in submission order as GL does (tessera's A-buffer is
    // order-independent, so only scenes given back to front would compare).
    for (const Object& o : scene.objects) {
        const Material& m = scene.materials[o.material];
        if (m.texture && m.sampler.mode != TextureMode::Off) {
            // Anisotropic filtering: llvmpipe's GL_EXT_texture_filter_anisotropic takes its
            // probes along a different footprint than tessera's (docs/testing.md); refused
            // rather than compared against something else.
            if (m.sampler.filter == TextureFilter::Anisotropic)
                throw Error(fmt::format(
                    "reference: object '{}': material '{}': anisotropic filtering is not "
                    "compared (no fixed-function counterpart that samples alike)",
                    o.name, m.name));
            if (m.sampler.lod == LodRule::Primitive)
                throw Error(fmt::format(
                    "reference: object '{}': material '{}': the per-primitive level of detail "
                    "has no GL counterpart",
                    o.name, m.name));
            if (o.mesh->texcoords.size() != o.mesh->positions.size())
                throw Error(fmt::format(
                    "reference: object '{}': material '{}' is textured but the mesh has no "
                    "texture coordinates",
                    o.name, m.name));
        }
        if (m.alpha < 1.0f)
            throw Error(
                fmt::format("reference: object '{}': material '{}' is transparent; the reference "
                            "does not blend yet",
                            o.name, m.name));
        // Fixed-function GL lights at the vertices with one model: Phong's (Blinn's half vector,
        // which is what tessera's Phong model is under the gl profile).
        const Shading shading = m.shading.value_or(scene.options.shading);
        if (shading != Shading::Flat && shading != Shading::Gouraud)
            throw Error(
                fmt::format("reference: object '{}': {} shading has no fixed-function counterpart",
                            o.name, to_string(shading)));
        if (m.model != LightingModel::Phong)
            throw Error(
                fmt::format("reference: object '{}': material '{}': the {} model has no "
                            "fixed-function counterpart",
                            o.name, m.name, to_string(m.model)));
    }
    // TODO(#4): anti-aliasing against llvmpipe's multisampling.
    if (scene.options.antialias != Antialias::None)
        throw Error(
            "reference: the scene is anti-aliased; the reference draws one sample per pixel");
    if (scene.options.interpolation != Interpolation::Perspective)
        throw Error("reference: GL interpolates perspective-correctly; the scene asks for affine");
    glViewport(0, 0, scene.width, scene.height);
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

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
    // Tessera interpolates texture coordinates perspective-correctly (affine is refused above).
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

    const GLCamera cam = gl_camera(scene.camera);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(cam.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(cam.eye_from_world));

    // Lights: positions go through the modelview current now (world -> eye).
    glm::vec3 ambient_sum(0.0f);
    std::vector<const Light*> lights;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Ambient)
            ambient_sum += l.colour;
        else
            lights.push_back(&l);
    }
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
        if (l.type == LightType::Point) {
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
        glLightf(id, GL_SPOT_CUTOFF, 180.0f);
        set4(id, GL_SPECULAR, l.specular);
    }
    // Light colours scaled per object (see below): ambient by sa, diffuse by sd.
    const auto light_colours = [&](float sa, float sd) {
        const GLfloat model[4] = {sa * ambient_sum.r, sa * ambient_sum.g, sa * ambient_sum.b, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
            set4(id, GL_AMBIENT, sa * lights[i]->ambient);
            set4(id, GL_DIFFUSE, sd * lights[i]->colour);
        }
    };

    glEnableClientState(GL_VERTEX_ARRAY);
    for (const Object& obj : scene.objects) {
        const Mesh& mesh = *obj.mesh;
        const Material& m = scene.materials[obj.material];
        glLoadMatrixf(glm::value_ptr(cam.eye_from_world * obj.transform));
        glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
        const bool has_colours = !mesh.colours.empty();
        if (mesh.normals.empty()) {
            // Tessera lights a mesh without normals by its ambient term alone, Ia ka Od.
            glDisable(GL_LIGHTING);
            glDisableClientState(GL_NORMAL_ARRAY);
            unlit.resize(mesh.positions.size());
            const glm::vec4 od(m.od, 1.0f);
            for (std::size_t i = 0; i < unlit.size(); ++i) {
                const glm::vec4 c = has_colours ? mesh.colours[i] : od;
                unlit[i] = glm::vec4(glm::clamp(ambient_sum * m.ka * glm::vec3(c), 0.0f, 1.0f),
                                     c.a * m.alpha);
            }
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(4, GL_FLOAT, 0, unlit.data());
        } else {
            glEnable(GL_LIGHTING);
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
            material4(GL_SPECULAR, m.ks * m.os, 1.0f);
            material4(GL_EMISSION, glm::vec3(0.0f), 1.0f);
            // GL limits the shininess to [0, 128] (docs/testing.md).
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::min(m.n, 128.0f));
            if (has_colours) {
                // Vertex colours replace Od. glColorMaterial sets the ambient and the diffuse
                // material to the same colour, so ka and kd move onto the lights instead:
                // (ka Od) Ia = Od (ka Ia), (kd Od) Ip = Od (kd Ip).
                glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
                glEnable(GL_COLOR_MATERIAL);
                glEnableClientState(GL_COLOR_ARRAY);
                glColorPointer(4, GL_FLOAT, 0, mesh.colours.data());
                light_colours(m.ka, m.kd);
            } else {
                glDisable(GL_COLOR_MATERIAL);
                glDisableClientState(GL_COLOR_ARRAY);
                material4(GL_AMBIENT, m.ka * m.od, m.alpha);
                material4(GL_DIFFUSE, m.kd * m.od, m.alpha);
                light_colours(1.0f, 1.0f);
            }
        }
        const bool textured = m.texture && m.sampler.mode != TextureMode::Off;
        if (textured) {
            const Sampler& sm = m.sampler;
            glBindTexture(GL_TEXTURE_2D, texture_object(m.texture));
            GLint min_filter = GL_LINEAR_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
            if (sm.filter == TextureFilter::Nearest) {
                min_filter = GL_NEAREST_MIPMAP_NEAREST;
                mag_filter = GL_NEAREST;
            } else if (sm.filter == TextureFilter::Bilinear) {
                min_filter = GL_LINEAR_MIPMAP_NEAREST;
            }
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(sm.wrap_s));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(sm.wrap_t));
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, sm.lod_bias);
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
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, mesh.texcoords.data());
        } else {
            glDisable(GL_TEXTURE_2D);
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        static_assert(sizeof(Triangle) == 3 * sizeof(GLuint));
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.triangles.size() * 3),
                       GL_UNSIGNED_INT, mesh.triangles.data());
        if (glIsEnabled(GL_COLOR_MATERIAL)) glDisable(GL_COLOR_MATERIAL);
    }
    glDisable(GL_TEXTURE_2D);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw Error(fmt::format("reference: GL error 0x{:x}", err));
}

void ReferenceRenderer::Impl::read_back(FrameBuffer& out) const {
    out.width = width;
    out.height = height;
    out.rgba.resize(buffer.size());
    out.depth.clear();
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(buffer.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                    out.rgba.data() + static_cast<std::size_t>(y) * row);
}

void ReferenceRenderer::render(const Scene& scene, FrameBuffer& out) {
    validate(scene, "reference");
    impl_->make_current(scene.width, scene.height);
    impl_->draw(scene);
    impl_->read_back(out);
}

std::vector<double> ReferenceRenderer::bench(const Scene& scene, int frames, int warmup) {
    validate(scene, "reference");
    impl_->make_current(scene.width, scene.height);
    for (int i = 0; i < warmup; ++i) impl_->draw(scene);
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        impl_->draw(scene);  // ends with glFinish
        const auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    return ms;
}

FrameBuffer render_reference(const Scene& scene) {
    // Never destroyed: llvmpipe's threads and JIT are torn down with the process.
    static ReferenceRenderer* renderer = new ReferenceRenderer;
    FrameBuffer out;
    renderer->render(scene, out);
    return out;
}

Comparison compare(const FrameBuffer& a, const FrameBuffer& b, int tolerance) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
        throw Error(fmt::format("compare: images differ in size ({}x{} and {}x{})", a.width,
                                a.height, b.width, b.height));
    Comparison c;
    c.pixels = static_cast<std::size_t>(a.width) * a.height;
    double squared = 0;
    for (std::size_t i = 0; i < c.pixels; ++i) {
        int worst = 0;
        for (int k = 0; k < 3; ++k) {
            const int d = std::abs(int(a.rgba[i * 4 + k]) - int(b.rgba[i * 4 + k]));
            squared += double(d) * d;
            worst = std::max(worst, d);
        }
        if (worst > tolerance) ++c.over;
        c.max_difference = std::max(c.max_difference, worst);
    }
    const double mse = squared / (3.0 * double(c.pixels));
    c.psnr =
        mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return c;
}

FrameBuffer difference_image(const FrameBuffer& a, const FrameBuffer& b, int tolerance, int gain) {
    FrameBuffer d;
    d.width = a.width;
    d.height = a.height;
    d.rgba.assign(a.rgba.size(), 0);
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < pixels && i * 4 < b.rgba.size(); ++i) {
        int worst = 0;
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(int(a.rgba[i * 4 + k]) - int(b.rgba[i * 4 + k])));
        const auto grey = static_cast<std::uint8_t>(std::min(255, worst * gain));
        d.rgba[i * 4 + 0] = grey;
        d.rgba[i * 4 + 1] = worst > tolerance ? 0 : grey;
        d.rgba[i * 4 + 2] = worst > tolerance ? 0 : grey;
        if (worst > tolerance) d.rgba[i * 4 + 0] = 255;
        d.rgba[i * 4 + 3] = 255;
    }
    return d;
}

}  // namespace tessera::reference
