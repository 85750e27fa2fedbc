// Seeded randomization of a scene for dataset generation (include/tessera/batch.h): the camera on
// a sphere section, the lights' strength and direction, the materials' diffuse colours.
#include <cmath>
#include <random>

#include "scene/unit_vector.h"
#include "tessera/batch.h"

namespace tessera {
namespace {

// Uniform draws made here rather than by <random>'s distributions, whose algorithms the standard
// leaves to each library: the bits of a seed's scene must not depend on the compiler.
class Draw {
  public:
    explicit Draw(std::uint64_t seed) : gen_(seed) {}
    double unit() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }  // [0, 1)
    double in(Range r) { return r.first + (double(r.second) - r.first) * unit(); }

  private:
    std::mt19937_64 gen_;
};

glm::dvec3 unit(glm::vec3 v) { return glm::normalize(glm::dvec3(v)); }

void place_camera(Scene& scene, const CameraDraw& c, Draw& draw, Drawn& out) {
    const double distance = draw.in(c.distance);
    const double azimuth = glm::radians(draw.in(c.azimuth));
    // Elevation uniform in its sine: points spread evenly over the sphere's zone, not crowded
    // at the pole as an angle drawn uniformly would put them.
    const double lo = std::sin(glm::radians(double(c.elevation.first)));
    const double hi = std::sin(glm::radians(double(c.elevation.second)));
    const double sin_el = lo + (hi - lo) * draw.unit();
    const double cos_el = std::sqrt(std::max(0.0, 1.0 - sin_el * sin_el));
    const glm::dvec3 up = unit(c.up);
    const glm::dvec3 front = glm::normalize(unit(c.front) - up * glm::dot(up, unit(c.front)));
    const glm::dvec3 side = glm::cross(up, front);  // azimuth 90 degrees
    const glm::dvec3 dir =
        (front * std::cos(azimuth) + side * std::sin(azimuth)) * cos_el + up * sin_el;
    const glm::vec3 eye = glm::vec3(glm::dvec3(c.target) + dir * distance);
    // Straight down the up axis the up vector is no use: take the front direction as up then.
    const glm::vec3 up_used = cos_el > 1e-6 ? c.up : glm::vec3(-front);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    const float d = static_cast<float>(distance);
    scene.camera = look_at(eye, c.target, up_used, c.fovy, aspect, d * 0.01f, d * 100.0f);
    out.eye = eye;
    out.target = c.target;
}

}  // namespace

Scene randomized(const Scene& scene, const Randomization& r, std::uint64_t seed, Drawn* drawn) {
    Scene s = scene;
    Draw draw(seed);
    Drawn out;
    out.seed = seed;
    if (r.camera) place_camera(s, *r.camera, draw, out);
    if (r.light_scale || r.light_jitter > 0.0f)
        for (Light& l : s.lights) {
            if (r.light_scale) {
                const float k = static_cast<float>(draw.in(*r.light_scale));
                l.colour *= k;
                l.specular *= k;
                l.ambient *= k;
                out.light_scales.push_back(k);
            }
            if (r.light_jitter > 0.0f && l.type == LightType::Directional) {
                // Turned by an angle up to the jitter about an axis across the direction.
                const glm::dvec3 d = unit(l.direction);
                const glm::dvec3 a =
                    std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
                const glm::dvec3 across = glm::normalize(glm::cross(d, a));
                const glm::dvec3 axis = rotated(across, d, 2.0 * M_PI * draw.unit());
                const double angle = glm::radians(double(r.light_jitter)) * draw.unit();
                l.direction = glm::vec3(rotated(d, axis, angle));
                out.light_directions.push_back(l.direction);
            }
        }
    if (r.diffuse)
        for (Material& m : s.materials) {
            for (int i = 0; i < 3; ++i) m.od[i] = static_cast<float>(draw.in(*r.diffuse));
            out.diffuse.push_back(m.od);
        }
    if (drawn) *drawn = out;
    return s;
}

}  // namespace tessera
