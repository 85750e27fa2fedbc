// The reference renderer's camera: tessera's view volume (VRC camera) as OpenGL's modelview and
// projection matrices, built from the camera's parameters, not from tessera's matrices
// (GLCameraTest checks that the two are the same projective map).
#include <cmath>

#include "reference.h"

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

}  // namespace tessera::reference
