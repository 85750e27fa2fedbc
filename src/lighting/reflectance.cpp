// Reflection models at one point (section 1.8): Phong, Blinn, Cook-Torrance, Strauss.
#include "lighting/reflectance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Strauss's highlight exponent 3 / (1 - s) is infinite at s = 1 (a mirror, whose highlight is a
// point): smoothness is held below 1 so the exponent stays finite (3000).
constexpr float kMaxStraussSmoothness = 0.999f;

// cos^n of the angle between N and Blinn's half vector; 0 when L and V are opposite.
float half_vector_cosine(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
    const glm::vec3 h = l + v;
    const float len = glm::length(h);
    return len > 0.0f ? glm::dot(n, h) / len : 0.0f;
}

Reflected phong_blinn(const LightingMaterial& m, const glm::vec3& base, const glm::vec3& n,
                      const glm::vec3& l, const glm::vec3& v, float cos_theta, const glm::vec3& ip,
                      const glm::vec3& is, bool blinn) {
    Reflected r;
    r.diffuse = ip * m.kd * base * cos_theta;
    // Phong: R = 2 (N.L) N - L, the mirror direction of L about N (figure 1.5); Blinn: H.
    const float cos_alpha =
        blinn ? half_vector_cosine(n, l, v) : glm::dot(2.0f * cos_theta * n - l, v);
    if (cos_alpha > 0.0f && m.ks > 0.0f) r.specular = is * m.ks * m.os * std::pow(cos_alpha, m.n);
    return r;
}

// Cook and Torrance (1982) as section 1.8.2 writes it: Rs = F D G / (pi (N.L)(N.V)), with
// Beckmann's D = exp(-(tan(beta)/m)^2) / (4 m^2 cos^4(beta)); the light reflected is
// Ip (N.L) (kd Od + ks Os Rs).
Reflected cook_torrance(const LightingMaterial& m, const glm::vec3& base, const glm::vec3& n,
                        const glm::vec3& l, const glm::vec3& v, float nl, const glm::vec3& ip,
                        const glm::vec3& is) {
    Reflected r;
    r.diffuse = ip * m.kd * base * nl;
    const float nv = glm::dot(n, v);
    const glm::vec3 hs = l + v;
    const float len = glm::length(hs);
    if (nv <= 0.0f || len <= 0.0f || m.ks <= 0.0f) return r;
    const glm::vec3 h = hs / len;
    const float nh = glm::dot(n, h);
    const float vh = glm::dot(v, h);
    if (nh <= 0.0f || vh <= 0.0f) return r;
    const float m2 = m.roughness * m.roughness;
    const float nh2 = nh * nh;
    const float d = std::exp((nh2 - 1.0f) / (nh2 * m2)) / (4.0f * m2 * nh2 * nh2);
    const float g = std::min({1.0f, 2.0f * nh * nv / vh, 2.0f * nh * nl / vh});
    const float f = fresnel(vh, m.ior);
    r.specular = is * m.ks * m.os * (f * d * g / (kPi * nv));
    return r;
}

// Strauss (1990), equations 1.15-1.25: Ir = I (Qd + Qs).
Reflected strauss(const LightingMaterial& m, const glm::vec3& c, const glm::vec3& n,
                  const glm::vec3& l, const glm::vec3& v, float nl, const glm::vec3& ip,
                  const glm::vec3& is) {
    Reflected r;
    const float s = std::min(m.smoothness, kMaxStraussSmoothness);
    const float t = m.transparency;
    const float d = 1.0f - m.metalness * s;
    const float rd = (1.0f - s * s * s) * (1.0f - t);
    r.diffuse = ip * (nl * d * rd) * c;
    const float nv = glm::dot(n, v);
    if (nv <= 0.0f) return r;
    const float rn = (1.0f - t) - rd;
    const float x_in = std::acos(std::min(nl, 1.0f)) / (0.5f * kPi);
    const float x_view = std::acos(std::min(nv, 1.0f)) / (0.5f * kPi);
    const float j = strauss_fresnel(x_in) * strauss_shadow(x_in) * strauss_shadow(x_view);
    const float rj = std::min(1.0f, rn + (rn + kStraussKj) * j);
    // -(H.V) of equation 1.20, H the mirror direction of the incident ray: R.V with R pointing
    // away from the surface.
    const float rv = glm::dot(2.0f * nl * n - l, v);
    if (rv <= 0.0f || rj <= 0.0f) return r;
    const float rs = std::pow(rv, 3.0f / (1.0f - s)) * rj;
    const glm::vec3 white(1.0f);
    const glm::vec3 cs = white + m.metalness * (1.0f - strauss_fresnel(x_in)) * (c - white);
    r.specular = is * rs * cs;
    return r;
}

}  // namespace

float fresnel(float c, float eta) {
    const float g = std::sqrt(std::max(eta * eta + c * c - 1.0f, 0.0f));
    const float a = (g - c) / (g + c);
    const float b = (c * (g + c) - 1.0f) / (c * (g - c) + 1.0f);
    return 0.5f * a * a * (1.0f + b * b);
}

float ior_from_f0(float f0) {
    const float r = std::sqrt(std::clamp(f0, 0.0f, 0.9999f));
    return (1.0f + r) / (1.0f - r);
}

float strauss_fresnel(float x) {
    const float kf = kStraussKf;
    const auto term = [kf](float u) { return 1.0f / ((u - kf) * (u - kf)); };
    return (term(x) - 1.0f / (kf * kf)) / (term(1.0f) - 1.0f / (kf * kf));
}

float strauss_shadow(float x) {
    const float kg = kStraussKg;
    const float top = 1.0f / ((1.0f - kg) * (1.0f - kg));
    return (top - 1.0f / ((x - kg) * (x - kg))) / (top - 1.0f / (kg * kg));
}

Reflected reflect_light(const LightingMaterial& m, const glm::vec3& od, const glm::vec3& n,
                        const glm::vec3& l, const glm::vec3& v, const glm::vec3& ip,
                        const glm::vec3& is, Profile profile) {
    const float cos_theta = glm::dot(n, l);
    if (!(cos_theta > 0.0f)) return {};
    switch (m.model) {
        case LightingModel::Phong:
            return phong_blinn(m, od, n, l, v, cos_theta, ip, is, profile == Profile::GL);
        case LightingModel::Blinn: return phong_blinn(m, od, n, l, v, cos_theta, ip, is, true);
        case LightingModel::CookTorrance: return cook_torrance(m, od, n, l, v, cos_theta, ip, is);
        case LightingModel::Strauss: return strauss(m, od, n, l, v, cos_theta, ip, is);
    }
    return {};
}

glm::vec3 ambient_light(const glm::vec3& ia, const LightingMaterial& m, const glm::vec3& od) {
    if (m.model != LightingModel::Strauss) return ia * m.ka * od;
    const float s = std::min(m.smoothness, kMaxStraussSmoothness);
    const float d = 1.0f - m.metalness * s;
    const float rd = (1.0f - s * s * s) * (1.0f - m.transparency);
    return ia * (d * rd) * od;
}

}  // namespace tessera
