// The reference renderer's lines and points: GL_LINES and GL_POINTS with glLineWidth and
// glPointSize as the material's, aliased (llvmpipe's diamond-exit rule is the oracle tessera's line
// setup is checked against), read from the mesh's client arrays after the object's opaque
// triangles.
#include <algorithm>
#include <vector>

#include "reference_impl.h"

namespace tessera::reference {

void check_lines_and_points(const Scene& scene) {
    for (const Object& o : scene.objects) {
        const Mesh& mesh = *o.mesh;
        if (mesh.lines.empty() && mesh.points.empty()) continue;
        if (scene.options.antialias != Antialias::None)
            throw Error(fmt::format(
                "reference: object '{}': anti-aliased lines and points are tessera's exact "
                "coverage, which supersampling GL's aliased ones does not reproduce",
                o.name));
        bool transparent = scene.materials[o.material].alpha < 1.0f;
        for (const glm::vec4& c : mesh.colours) transparent = transparent || c.a < 1.0f;
        if (transparent)
            throw Error(fmt::format(
                "reference: object '{}': transparent lines and points are not drawn", o.name));
    }
}

void ReferenceRenderer::Impl::draw_lines_and_points(const Scene& scene, std::size_t k) {
    const Object& obj = scene.objects[k];
    const Mesh& mesh = *obj.mesh;
    if (mesh.lines.empty() && mesh.points.empty()) return;
    bind(scene, k, VertexSource::ClientArrays);
    const Material& m = scene.materials[obj.material];
    if (!mesh.lines.empty()) {
        glLineWidth(m.line_width);
        if (m.line_stipple) {
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(m.line_stipple->factor, m.line_stipple->pattern);
        }
        static_assert(sizeof(Line) == 2 * sizeof(GLuint));
        if (m.line_stipple && !mesh.line_continues.empty()) {
            // Each strip as a GL_LINE_STRIP, whose stipple count runs on along it (GL_LINES
            // restarts it at every segment).
            std::vector<GLuint> strip;
            const auto draw = [&] {
                if (!strip.empty())
                    glDrawElements(GL_LINE_STRIP, static_cast<GLsizei>(strip.size()),
                                   GL_UNSIGNED_INT, strip.data());
                strip.clear();
            };
            for (std::size_t i = 0; i < mesh.lines.size(); ++i) {
                const Line& l = mesh.lines[i];
                if (!mesh.line_continues[i] || strip.empty() || strip.back() != l.v[0]) {
                    draw();
                    strip.push_back(l.v[0]);
                }
                strip.push_back(l.v[1]);
            }
            draw();
        } else {
            glDrawElements(GL_LINES, static_cast<GLsizei>(mesh.lines.size() * 2), GL_UNSIGNED_INT,
                           mesh.lines.data());
        }
        glLineWidth(1.0f);
        glDisable(GL_LINE_STIPPLE);
    }
    if (!mesh.points.empty()) {
        glPointSize(m.point_size);
        glDrawElements(GL_POINTS, static_cast<GLsizei>(mesh.points.size()), GL_UNSIGNED_INT,
                       mesh.points.data());
        glPointSize(1.0f);
    }
}

}  // namespace tessera::reference
