// The reference renderer's fog: the scene's fog as fixed-function glFog state, evaluated per
// fragment (GL_FOG_HINT nicest), its coordinate |z| in eye coordinates (GL's default) or, through
// NV_fog_distance, the radial distance.
#include <cstring>
#include <string>

#include "reference_impl.h"

namespace tessera::reference {

void set_fog(const Scene& scene) {
    if (!scene.fog) {
        glDisable(GL_FOG);
        return;
    }
    const Fog& f = *scene.fog;
    if (is_ground_fog(f.mode))
        throw Error("reference: fixed-function GL has no ground fog (mode " +
                    std::string(to_string(f.mode)) + ")");
    glEnable(GL_FOG);
    glHint(GL_FOG_HINT, GL_NICEST);
    const GLint mode = f.mode == FogMode::Linear ? GL_LINEAR
                       : f.mode == FogMode::Exp  ? GL_EXP
                                                 : GL_EXP2;
    glFogi(GL_FOG_MODE, mode);
    glFogf(GL_FOG_START, f.start);
    glFogf(GL_FOG_END, f.end);
    glFogf(GL_FOG_DENSITY, f.density);
    const GLfloat colour[4] = {f.colour.r, f.colour.g, f.colour.b, 1.0f};
    glFogfv(GL_FOG_COLOR, colour);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    const bool nv_distance = extensions && std::strstr(extensions, "GL_NV_fog_distance");
    if (f.coordinate == FogCoordinate::Distance && !nv_distance)
        throw Error("reference: fog coordinate distance needs GL_NV_fog_distance");
    if (nv_distance)
        glFogi(GL_FOG_DISTANCE_MODE_NV, f.coordinate == FogCoordinate::Distance
                                            ? GL_EYE_RADIAL_NV
                                            : GL_EYE_PLANE_ABSOLUTE_NV);
}

}  // namespace tessera::reference
