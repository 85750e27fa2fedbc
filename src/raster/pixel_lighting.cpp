// Phong and Fast Phong shading at visible pixels (sections 1.15.2, 1.15.3, 4.5).
#include "raster/pixel_lighting.h"

#include <algorithm>
#include <cmath>

#include "geometry/lighting.h"

namespace tessera {

namespace {

// The expansion in double: f(u, v) = c0 + cu u + cv v + cuu u^2 + cuv u v + cvv v^2.
struct Poly {
    double c0 = 0, cu = 0, cv = 0, cuu = 0, cuv = 0, cvv = 0;
};

Quadratic to_float(const Poly& q) {
    return {static_cast<float>(q.c0),  static_cast<float>(q.cu),  static_cast<float>(q.cv),
            static_cast<float>(q.cuu), static_cast<float>(q.cuv), static_cast<float>(q.cvv)};
}

// Second-order Taylor expansion of d.N/|N| about the centre, N = P0 + Px u + Py v the normal/w
// planes (affine in screen space; the division by w cancels in the normalization, so this is
// the perspective-correct normal). With s = N.N and g = s^(-1/2): f = (d.N) g, differentiated
// twice (Bishop and Weimer's T0..T5, equation 1.29, for any unit direction d).
Poly expand_cosine(const glm::dvec3& d, const glm::dvec3& p0, const glm::dvec3& px,
                   const glm::dvec3& py) {
    const double s0 = glm::dot(p0, p0);
    const double sx = 2 * glm::dot(p0, px), sy = 2 * glm::dot(p0, py);
    const double sxx = 2 * glm::dot(px, px), sxy = 2 * glm::dot(px, py), syy = 2 * glm::dot(py, py);
    const double g0 = 1 / std::sqrt(s0), g3 = g0 / s0, g5 = g3 / s0;
    const double gx = -0.5 * g3 * sx, gy = -0.5 * g3 * sy;
    const double gxx = 0.75 * g5 * sx * sx - 0.5 * g3 * sxx;
    const double gxy = 0.75 * g5 * sx * sy - 0.5 * g3 * sxy;
    const double gyy = 0.75 * g5 * sy * sy - 0.5 * g3 * syy;
    const double a0 = glm::dot(d, p0), ax = glm::dot(d, px), ay = glm::dot(d, py);
    Poly f;
    f.c0 = a0 * g0;
    f.cu = ax * g0 + a0 * gx;
    f.cv = ay * g0 + a0 * gy;
    f.cuu = (2 * ax * gx + a0 * gxx) / 2;
    f.cuv = ax * gy + ay * gx + a0 * gxy;
    f.cvv = (2 * ay * gy + a0 * gyy) / 2;
    return f;
}

// a * b truncated at second order.
Poly product(const Poly& a, const Poly& b) {
    Poly r;
    r.c0 = a.c0 * b.c0;
    r.cu = a.c0 * b.cu + a.cu * b.c0;
    r.cv = a.c0 * b.cv + a.cv * b.c0;
    r.cuu = a.c0 * b.cuu + a.cu * b.cu + a.cuu * b.c0;
    r.cuv = a.c0 * b.cuv + a.cu * b.cv + a.cv * b.cu + a.cuv * b.c0;
    r.cvv = a.c0 * b.cvv + a.cv * b.cv + a.cvv * b.c0;
    return r;
}

// One forward-difference step along the row: two additions per polynomial.
inline void step(FastPhongState& s, int lights) {
    for (int i = 0; i < lights; ++i) {
        s.nl[i] += s.d_nl[i];
        s.d_nl[i] += s.dd_nl[i];
        s.sc[i] += s.d_sc[i];
        s.d_sc[i] += s.dd_sc[i];
    }
    ++s.x;
}

// f, its first forward difference and its second at u on the row v, evaluated directly.
inline void start_row(const Quadratic& q, float u, float v, float& f, float& d, float& dd) {
    const float a = q.cuu;
    const float b = q.cuv * v + q.cu;
    const float c = (q.cvv * v + q.cv) * v + q.c0;
    f = (a * u + b) * u + c;
    d = a * (2.0f * u + 1.0f) + b;
    dd = 2.0f * a;
}

}  // namespace

float SpecularTable::lookup(float c) const {
    if (!(c > 0.0f)) return 0.0f;
    if (c >= 1.0f) return value.back();
    const float x = c * static_cast<float>(kSpecularTableSize);
    const int i = std::min(static_cast<int>(x), kSpecularTableSize - 1);
    const float f = x - static_cast<float>(i);
    return value[i] + f * (value[i + 1] - value[i]);
}

SpecularTable make_specular_table(float n) {
    SpecularTable t;
    t.n = n;
    t.value.resize(kSpecularTableSize + 1);
    for (int i = 0; i <= kSpecularTableSize; ++i)
        t.value[i] = static_cast<float>(std::pow(static_cast<double>(i) / kSpecularTableSize, n));
    return t;
}

bool fast_phong_setup(const ScreenVertex v[3], const VertexAttributes a[3], const Primitive& p,
                      const LitPlanes& planes, const LightingMaterial& m,
                      const LightingEnvironment& env, FastPhongTerms& out) {
    if (m.model != LightingModel::Phong && m.model != LightingModel::Blinn) return false;
    // Emission is a constant term; Phong adds it, the expansion's terms have no place for it.
    if (m.emission != glm::vec3(0.0f)) return false;
    if (env.lights.size() > static_cast<std::size_t>(kFastPhongMaxLights)) return false;
    // A spot light's cone edge is no low-order polynomial across a triangle: Phong instead.
    // Nor is a shadow's edge: a shadowing light is Phong shaded as well.
    for (const LightSource& light : env.lights)
        if (light.spot || light.shadow >= 0) return false;
    const double cx = (static_cast<double>(v[0].x) + v[1].x + v[2].x) / 3;
    const double cy = (static_cast<double>(v[0].y) + v[1].y + v[2].y) / 3;
    const double fx = cx - 0.5 - p.ox, fy = cy - 0.5 - p.oy;
    const auto at = [&](const PlaneEquation& e) { return e.c + e.a * fx + e.b * fy; };
    glm::dvec3 p0, px, py, pos;
    const double q = at(p.inv_w);
    for (int k = 0; k < 3; ++k) {
        p0[k] = at(planes.normal_w[k]);
        px[k] = planes.normal_w[k].a;
        py[k] = planes.normal_w[k].b;
        pos[k] = at(planes.position_w[k]) / q;
    }
    if (!(glm::dot(p0, p0) > 0.0) || !(q > 0.0)) return false;
    out.cx = static_cast<float>(cx);
    out.cy = static_cast<float>(cy);
    out.lights = static_cast<int>(env.lights.size());
    out.constant_od = a[0].colour == a[1].colour && a[1].colour == a[2].colour;
    out.od = a[0].colour;
    // Light and view directions and attenuation are taken at the centre: exact for directional
    // lights and a parallel projection, an approximation for point lights and a local viewer.
    const glm::dvec3 view =
        env.eye_at_infinity ? glm::dvec3(env.eye) : glm::normalize(glm::dvec3(env.eye) - pos);
    const Poly n_dot_v = expand_cosine(view, p0, px, py);
    const bool blinn = m.model == LightingModel::Blinn || env.profile == Profile::GL;
    glm::vec3 ambient = env.ambient;
    for (int i = 0; i < out.lights; ++i) {
        const LightSource& light = env.lights[static_cast<std::size_t>(i)];
        glm::dvec3 l;
        float f_att = 1.0f;
        if (!light.directional) {
            const glm::dvec3 to_light = glm::dvec3(light.position) - pos;
            const double d = glm::length(to_light);
            l = d > 0 ? to_light / d : p0 / std::sqrt(glm::dot(p0, p0));
            const float df = static_cast<float>(d);
            f_att = env.profile == Profile::GL ? attenuation_gl(light.attenuation, df)
                                               : attenuation(light.attenuation, df);
        } else {
            l = -glm::dvec3(light.direction);
        }
        ambient += f_att * light.ambient;
        out.diffuse[i] = f_att * light.colour * m.kd;
        out.specular[i] = f_att * light.specular * m.ks * m.os;
        const Poly n_dot_l = expand_cosine(l, p0, px, py);
        out.n_dot_l[i] = to_float(n_dot_l);
        Poly spec;
        if (blinn) {
            const glm::dvec3 h = l + view;
            const double len = glm::length(h);
            if (len > 0)
                spec = expand_cosine(h / len, p0, px, py);
            else
                out.specular[i] = glm::vec3(0.0f);
        } else {
            // R.V = 2 (N.L)(N.V) - L.V, the product truncated at second order.
            spec = product(n_dot_l, n_dot_v);
            spec.c0 *= 2, spec.cu *= 2, spec.cv *= 2, spec.cuu *= 2, spec.cuv *= 2, spec.cvv *= 2;
            spec.c0 -= glm::dot(l, view);
        }
        out.spec_cos[i] = to_float(spec);
    }
    out.ambient = ambient * m.ka;
    return true;
}

namespace {

// What Phong shading lights at a pixel: the interpolated position, the unit normal and Od (alpha
// 1: the pixel's own alpha is kept apart, `alpha`).
struct PhongInputs {
    glm::vec3 position, normal;
    glm::vec4 od;
    float alpha;
};

PhongInputs phong_inputs(const Primitive& p, const LitPlanes& planes, int px, int py) {
    const float w = 1.0f / p.eval(p.inv_w, px, py);
    glm::vec3 normal, position;
    for (int k = 0; k < 3; ++k) {
        normal[k] = p.eval(planes.normal_w[k], px, py);
        position[k] = p.eval(planes.position_w[k], px, py) * w;
    }
    const glm::vec4 od = p.colour_at(px, py);
    // The normal/w is renormalized directly: w > 0, so it points where the normal does.
    const float len = glm::length(normal);
    const glm::vec3 n = len > 0.0f ? normal / len : glm::vec3(0.0f);
    return {position, n, glm::vec4(glm::vec3(od), 1.0f), od.a};
}

}  // namespace

glm::vec4 phong_pixel(const Primitive& p, const LitPlanes& planes, int px, int py,
                      const LightingMaterial& m, const LightingEnvironment& env) {
    const PhongInputs in = phong_inputs(p, planes, px, py);
    glm::vec4 c = light_point(in.position, in.normal, in.od, m, env);
    c.a = std::clamp(in.alpha, 0.0f, 1.0f);
    return c;
}

void phong_run(const Primitive& p, const LitPlanes& planes, int px0, int py, int n,
               const LightingMaterial& m, const LightingEnvironment& env, glm::vec4* out) {
    if (!lit_in_lanes(m, env)) {
        for (int j = 0; j < n; ++j) out[j] = phong_pixel(p, planes, px0 + j, py, m, env);
        return;
    }
    constexpr int kPiece = 64;
    glm::vec3 positions[kPiece], normals[kPiece];
    glm::vec4 od[kPiece];
    float alpha[kPiece];
    for (int j0 = 0; j0 < n; j0 += kPiece) {
        const int k = std::min(kPiece, n - j0);
        for (int j = 0; j < k; ++j) {
            const PhongInputs in = phong_inputs(p, planes, px0 + j0 + j, py);
            positions[j] = in.position;
            normals[j] = in.normal;
            od[j] = in.od;
            alpha[j] = in.alpha;
        }
        light_points(positions, normals, od, static_cast<std::size_t>(k), m, env, out + j0);
        for (int j = 0; j < k; ++j) out[j0 + j].a = std::clamp(alpha[j], 0.0f, 1.0f);
    }
}

void fast_phong_advance(const FastPhongTerms& t, int px, int py, FastPhongState& s) {
    if (s.y == py && s.x + 1 == px && (px & 7) != 0) {
        step(s, t.lights);
        return;
    }
    const int x0 = px & ~7;
    const float u = (static_cast<float>(x0) + 0.5f) - t.cx;
    const float v = (static_cast<float>(py) + 0.5f) - t.cy;
    for (int i = 0; i < t.lights; ++i) {
        start_row(t.n_dot_l[i], u, v, s.nl[i], s.d_nl[i], s.dd_nl[i]);
        start_row(t.spec_cos[i], u, v, s.sc[i], s.d_sc[i], s.dd_sc[i]);
    }
    s.x = x0;
    s.y = py;
    while (s.x < px) step(s, t.lights);
}

glm::vec4 fast_phong_colour(const Primitive& p, const FastPhongTerms& t, const SpecularTable& table,
                            const FastPhongState& s) {
    const glm::vec4 od = t.constant_od ? t.od : p.colour_at(s.x, s.y);
    const glm::vec3 base(od);
    glm::vec3 c = t.ambient * base;
    for (int i = 0; i < t.lights; ++i) {
        if (!(s.nl[i] > 0.0f)) continue;
        c += t.diffuse[i] * base * s.nl[i];
        c += t.specular[i] * table.lookup(s.sc[i]);
    }
    return glm::vec4(glm::clamp(c, 0.0f, 1.0f), std::clamp(od.a, 0.0f, 1.0f));
}

glm::vec4 fast_phong_pixel(const Primitive& p, const FastPhongTerms& t, const SpecularTable& table,
                           int px, int py) {
    FastPhongState s;
    fast_phong_advance(t, px, py, s);
    return fast_phong_colour(p, t, table, s);
}

glm::vec4 lit_pixel(const Primitive& p, std::uint32_t id, int px, int py,
                    const ShadingContext& ctx) {
    if (p.lit == PixelLit::FastPhong)
        return fast_phong_pixel(p, ctx.fast[id], ctx.tables[p.material], px, py);
    return phong_pixel(p, ctx.planes[id], px, py, ctx.materials[p.material].lighting,
                       *ctx.lighting);
}

}  // namespace tessera
