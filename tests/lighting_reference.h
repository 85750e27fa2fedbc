// The lighting equation evaluated in double precision from its documents, independently of the
// lighting stage, for the tests of both profiles; and the material and lights they share.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "lighting/light_model.h"
#include "tessera/scene.h"

namespace tessera {

// Profile::Thesis: equation 3.2 with equation 3.1's attenuation min(1 / (c1 + c2 d + c3 d^2), 1)
// and Phong's R.V; Profile::GL: OpenGL 2.1's equation 2.1 (section 2.14.1) with e_cm = 0,
// one-sided (spot lights' effect, GL's, in both): c = a_cm a_cs + sum_i att_i [a_cm a_cli + (n .
// VP) d_cm d_cli + f_i (n . h)^s s_cm s_cli], att_i unclamped, h = unit(VP + VPe), f_i = 1 where n
// . VP > 0. a_cm = ka Od, d_cm = kd Od, s_cm = ks Os, s = n, a_cs = `ambient`; each light's own
// ambient is attenuated with it under both. The result is clamped to [0, 1].
glm::dvec3 reference_light(glm::dvec3 p, glm::dvec3 n, glm::dvec3 od, const Material& m,
                           glm::dvec3 ambient, const std::vector<Light>& lights, glm::dvec3 eye,
                           bool eye_at_infinity, Profile profile);

// A Phong material with every coefficient away from 0 and 1.
Material test_material();
// A point light whose attenuation falls below 1 near it (where the thesis clamps and GL does
// not), a second point light close by, and a directional light, each with its own ambient.
std::vector<Light> test_lights();

// The environment light_point reads, from scene lights (frame_params.h's conversion).
LightingEnvironment test_environment(glm::vec3 ambient, const std::vector<Light>& lights,
                                     glm::vec3 eye, bool eye_at_infinity, Profile profile);

}  // namespace tessera
