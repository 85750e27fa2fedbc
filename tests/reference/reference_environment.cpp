// The reference's environment maps: a material's cube map as a GL cube map texture looked up with
// GL_REFLECTION_MAP texgen (per vertex, eye space) turned into world space by the texture matrix,
// as tessera looks it up with the world-space reflection (docs/environment-maps.md). Sphere maps
// and reflectivities below 1 are refused: only a perfect cube-mapped mirror has a fixed-function
// counterpart here.
#include <fmt/format.h>

#include <glm/gtc/type_ptr.hpp>

#include "reference_impl.h"

namespace tessera::reference {

bool reflects_in_gl(const Material& m) {
    return m.environment && m.environment->kind == EnvironmentKind::Cube &&
           m.environment->reflectivity == 1.0f;
}

void ReferenceRenderer::Impl::bind_environment(const Material& m) {
    if (!m.environment) {
        glDisable(GL_TEXTURE_CUBE_MAP);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        return;
    }
    if (!reflects_in_gl(m))
        throw Error(
            fmt::format("reference: material '{}': only cube maps of reflectivity 1 have "
                        "a fixed-function counterpart",
                        m.name));
    const EnvironmentMap& map = *m.environment;
    glDisable(GL_TEXTURE_2D);
    GLuint& id = cube_textures[map.faces[0].get()];
    if (id == 0) {
        glGenTextures(1, &id);
        glBindTexture(GL_TEXTURE_CUBE_MAP, id);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int f = 0; f < 6; ++f) {
            const Texture& t = *map.faces[static_cast<std::size_t>(f)];
            for (int level = 0; level < t.levels(); ++level) {
                const int w = t.level_width(level), h = t.level_height(level);
                level_scratch.resize(static_cast<std::size_t>(w) * h);
                // GL's row 0 is t = 0, a face's top row: tessera's y = h - 1.
                for (int row = 0; row < h; ++row)
                    for (int x = 0; x < w; ++x)
                        level_scratch[static_cast<std::size_t>(row) * w + x] =
                            t.texel(level, x, h - 1 - row);
                glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), level,
                             GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, level_scratch.data());
            }
        }
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, map.faces[0]->levels() - 1);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, id);
    const Sampler& sm = map.sampler;
    set_gl_filters(GL_TEXTURE_CUBE_MAP, sm.filter);
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_LOD_BIAS, sm.lod_bias + lod_shift);
    for (const GLenum c : {GL_S, GL_T, GL_R}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    // Eye space back to world space: the transpose of the modelview's rotation (a rigid map).
    const glm::mat4 world_from_eye(glm::transpose(glm::mat3(cam.eye_from_world)));
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(glm::value_ptr(world_from_eye));
    glMatrixMode(GL_MODELVIEW);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
}

}  // namespace tessera::reference
