// The reference renderer's stencil buffer, passes and rectangles: a material's or pass's stencil
// state as glStencilFunc, glStencilOp and glStencilMask; a pass as glColorMask, glDepthMask,
// glDepthFunc and a depth clear, then its objects drawn again with the pass's transformation
// after their own; a rectangle as a GL_QUADS in glOrtho's window coordinates, unlit, at its
// window depth (or on top: depth test always, no depth write). The OSMesa context has 8 stencil
// bits, cleared to 0 with the frame.
#include "reference_impl.h"

namespace tessera::reference {
namespace {

GLenum gl_stencil_func(StencilFunc f) {
    switch (f) {
        case StencilFunc::Never: return GL_NEVER;
        case StencilFunc::Less: return GL_LESS;
        case StencilFunc::LessEqual: return GL_LEQUAL;
        case StencilFunc::Greater: return GL_GREATER;
        case StencilFunc::GreaterEqual: return GL_GEQUAL;
        case StencilFunc::Equal: return GL_EQUAL;
        case StencilFunc::NotEqual: return GL_NOTEQUAL;
        case StencilFunc::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum gl_stencil_op(StencilOp o) {
    switch (o) {
        case StencilOp::Keep: return GL_KEEP;
        case StencilOp::Zero: return GL_ZERO;
        case StencilOp::Replace: return GL_REPLACE;
        case StencilOp::Incr: return GL_INCR;
        case StencilOp::IncrWrap: return GL_INCR_WRAP;
        case StencilOp::Decr: return GL_DECR;
        case StencilOp::DecrWrap: return GL_DECR_WRAP;
        case StencilOp::Invert: return GL_INVERT;
    }
    return GL_KEEP;
}

}  // namespace

void set_stencil(const std::optional<Stencil>& s) {
    if (!s) {
        glDisable(GL_STENCIL_TEST);
        return;
    }
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(gl_stencil_func(s->func), s->ref, s->read_mask);
    glStencilMask(s->write_mask);
    glStencilOp(gl_stencil_op(s->fail), gl_stencil_op(s->depth_fail), gl_stencil_op(s->pass));
}

void begin_pass(const Pass& p, DepthFunc scene_depth_func) {
    const GLboolean c = p.colour_write ? GL_TRUE : GL_FALSE;
    glColorMask(c, c, c, c);
    glDepthMask(p.depth_write ? GL_TRUE : GL_FALSE);
    glDepthFunc(gl_depth_func(p.depth_func.value_or(scene_depth_func)));
    if (p.clear_depth) {
        glDepthMask(GL_TRUE);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthMask(p.depth_write ? GL_TRUE : GL_FALSE);
    }
}

void end_passes(DepthFunc scene_depth_func) {
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthFunc(gl_depth_func(scene_depth_func));
    glStencilMask(0xff);
    glDisable(GL_STENCIL_TEST);
}

void ReferenceRenderer::Impl::draw_rects(const Scene& scene) {
    if (scene.rects.empty()) return;
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    // x right, y down in pixels; eye z = 1 - 2 d is window depth d.
    glOrtho(0, scene.width, scene.height, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    for (const ScreenRect& r : scene.rects) {
        if (r.depth) {
            glDepthFunc(gl_depth_func(scene.options.depth_func));
            glDepthMask(GL_TRUE);
        } else {
            glDepthFunc(GL_ALWAYS);
            glDepthMask(GL_FALSE);
        }
        bind_texture(r.texture, r.sampler);
        const float z = 1.0f - 2.0f * r.depth.value_or(0.5f);
        const float x0 = r.position.x, y0 = r.position.y;
        const float x1 = x0 + r.size.x, y1 = y0 + r.size.y;
        glColor3f(r.colour.r, r.colour.g, r.colour.b);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex3f(x0, y1, z);
        glTexCoord2f(1, 0);
        glVertex3f(x1, y1, z);
        glTexCoord2f(1, 1);
        glVertex3f(x1, y0, z);
        glTexCoord2f(0, 1);
        glVertex3f(x0, y0, z);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    glDepthFunc(gl_depth_func(scene.options.depth_func));
    glDepthMask(GL_TRUE);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
}

Scene pass_scene(const Scene& scene, const Pass& p) {
    Scene s = scene;
    s.objects.clear();
    for (const Object& o : scene.objects) {
        bool drawn = p.objects.empty();
        for (const std::string& name : p.objects) drawn = drawn || name == o.name;
        if (!drawn) continue;
        Object d = o;
        d.transform = p.transform * o.transform;
        s.objects.push_back(d);
    }
    return s;
}

}  // namespace tessera::reference
