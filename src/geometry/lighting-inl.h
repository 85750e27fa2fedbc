// Lighting at vertices (section 3.3), the vector kernel for the common case: Phong's or Blinn's
// model, point and directional lights without cones or shadow maps. Compiled once per SIMD target
// (tessera/simd.h). Lanes are vertices; each lane does light_point's operations in its order
// (glm's dot as (x + y) + z, normalize as v * (1 / sqrt(v . v)), the clamps as glm's min and max
// take them) and the specular power is std::pow's, lane by lane, so every target gives the
// reference's bits.
#if defined(TESSERA_GEOMETRY_LIGHTING_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_GEOMETRY_LIGHTING_INL_H_
#undef TESSERA_GEOMETRY_LIGHTING_INL_H_
#else
#define TESSERA_GEOMETRY_LIGHTING_INL_H_
#endif

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include "geometry/lighting.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::CappedTag<float, 16>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

struct V3 {
    VF x, y, z;
};

HWY_INLINE V3 Splat(const glm::vec3& v) {
    const DF df;
    return {hn::Set(df, v.x), hn::Set(df, v.y), hn::Set(df, v.z)};
}
HWY_INLINE V3 Sub(const V3& a, const V3& b) {
    return {hn::Sub(a.x, b.x), hn::Sub(a.y, b.y), hn::Sub(a.z, b.z)};
}
HWY_INLINE V3 Add(const V3& a, const V3& b) {
    return {hn::Add(a.x, b.x), hn::Add(a.y, b.y), hn::Add(a.z, b.z)};
}
HWY_INLINE V3 Scale(const V3& a, VF s) {
    return {hn::Mul(a.x, s), hn::Mul(a.y, s), hn::Mul(a.z, s)};
}
HWY_INLINE V3 Divide(const V3& a, VF s) {
    return {hn::Div(a.x, s), hn::Div(a.y, s), hn::Div(a.z, s)};
}
HWY_INLINE V3 Select(MF m, const V3& a, const V3& b) {
    return {hn::IfThenElse(m, a.x, b.x), hn::IfThenElse(m, a.y, b.y), hn::IfThenElse(m, a.z, b.z)};
}
// glm::dot: the products, then (x + y) + z.
HWY_INLINE VF Dot(const V3& a, const V3& b) {
    return hn::Add(hn::Add(hn::Mul(a.x, b.x), hn::Mul(a.y, b.y)), hn::Mul(a.z, b.z));
}
// glm::clamp(x, 0, 1): min(max(x, 0), 1) with glm's (x < y) ? y : x and (y < x) ? y : x.
HWY_INLINE VF Clamp01(VF x) {
    const DF df;
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    const VF lo = hn::IfThenElse(hn::Lt(x, zero), zero, x);
    return hn::IfThenElse(hn::Lt(one, lo), one, lo);
}

// light_point for a vector's lanes of vertices into `out` as RGBA; the lanes from `live` on are
// stand-ins whose results are dropped (their specular power is not worked out).
void LightBlock(const glm::vec3* positions, const glm::vec3* normals, const glm::vec4* colours,
                const LightingMaterial& m, const LightingEnvironment& env, std::size_t live,
                float* out) {
    const DF df;
    const std::size_t lanes = hn::Lanes(df);
    V3 p, n;
    hn::LoadInterleaved3(df, &positions->x, p.x, p.y, p.z);
    hn::LoadInterleaved3(df, &normals->x, n.x, n.y, n.z);
    V3 base;
    VF alpha;
    if (colours) {
        hn::LoadInterleaved4(df, &colours->x, base.x, base.y, base.z, alpha);
    } else {
        base = Splat(m.od);
        alpha = hn::Set(df, 1.0f);
    }
    // Emission plus the ambient light: (Ia ka) Od, a channel at a time.
    const auto ambient = [&](const glm::vec3& ia) {
        return V3{hn::Mul(hn::Set(df, ia.x * m.ka), base.x),
                  hn::Mul(hn::Set(df, ia.y * m.ka), base.y),
                  hn::Mul(hn::Set(df, ia.z * m.ka), base.z)};
    };
    V3 sum = Add(Splat(m.emission), ambient(env.ambient));
    V3 v;
    if (env.eye_at_infinity) {
        v = Splat(env.eye);
    } else {
        const V3 to_eye = Sub(Splat(env.eye), p);
        v = Scale(to_eye, hn::Div(hn::Set(df, 1.0f), hn::Sqrt(Dot(to_eye, to_eye))));
    }
    const bool gl = env.profile == Profile::GL;
    const bool blinn = m.model == LightingModel::Blinn || gl;
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    HWY_ALIGN float cos_alpha[16], power[16];
    for (const LightSource& light : env.lights) {
        V3 l;
        VF f_att = one;
        if (!light.directional) {
            const V3 to_light = Sub(Splat(light.position), p);
            const VF d = hn::Sqrt(Dot(to_light, to_light));
            l = Select(hn::Gt(d, zero), Divide(to_light, d), n);
            const glm::vec3 c = light.attenuation;
            const VF denominator = hn::Add(hn::Add(hn::Set(df, c.x), hn::Mul(hn::Set(df, c.y), d)),
                                           hn::Mul(hn::Mul(hn::Set(df, c.z), d), d));
            f_att = hn::Div(one, denominator);
            if (!gl) f_att = hn::IfThenElse(hn::Lt(one, f_att), one, f_att);  // std::min(x, 1)
        } else {
            l = Splat(-light.direction);
        }
        V3 term = ambient(light.ambient);
        // reflect_light: nothing where the light is behind the surface (or N.L is not a number).
        const VF cos_theta = Dot(n, l);
        const MF lit = hn::Gt(cos_theta, zero);
        const glm::vec3 ip = light.colour, is = light.specular;
        const V3 diffuse{hn::Mul(hn::Mul(hn::Set(df, ip.x * m.kd), base.x), cos_theta),
                         hn::Mul(hn::Mul(hn::Set(df, ip.y * m.kd), base.y), cos_theta),
                         hn::Mul(hn::Mul(hn::Set(df, ip.z * m.kd), base.z), cos_theta)};
        VF ca;
        if (blinn) {
            const V3 h = Add(l, v);
            const VF len = hn::Sqrt(Dot(h, h));
            ca = hn::IfThenElse(hn::Gt(len, zero), hn::Div(Dot(n, h), len), zero);
        } else {
            const VF twice = hn::Mul(hn::Set(df, 2.0f), cos_theta);
            ca = Dot(Sub(Scale(n, twice), l), v);
        }
        const MF shiny = hn::And(lit, hn::Gt(ca, zero));
        hn::Store(ca, df, cos_alpha);
        const bool has_specular = m.ks > 0.0f;
        VF pw = zero;
        if (has_specular && !hn::AllFalse(df, shiny)) {
            HWY_ALIGN float flag[16];
            hn::Store(hn::IfThenElseZero(shiny, one), df, flag);
            for (std::size_t k = 0; k < lanes; ++k)
                power[k] = k < live && flag[k] != 0.0f ? std::pow(cos_alpha[k], m.n) : 0.0f;
            pw = hn::Load(df, power);
        }
        const MF specular_lit = has_specular ? shiny : hn::FirstN(df, 0);
        const V3 specular{
            hn::IfThenElseZero(specular_lit, hn::Mul(hn::Set(df, (is.x * m.ks) * m.os.x), pw)),
            hn::IfThenElseZero(specular_lit, hn::Mul(hn::Set(df, (is.y * m.ks) * m.os.y), pw)),
            hn::IfThenElseZero(specular_lit, hn::Mul(hn::Set(df, (is.z * m.ks) * m.os.z), pw))};
        term = Add(term, Select(lit, diffuse, V3{zero, zero, zero}));
        term = Add(term, specular);
        sum = Add(sum, Scale(term, f_att));
    }
    // std::clamp(od.a * alpha, 0, 1).
    const VF a = hn::Mul(alpha, hn::Set(df, m.alpha));
    const VF a_clamped =
        hn::IfThenElse(hn::Lt(a, zero), zero, hn::IfThenElse(hn::Lt(one, a), one, a));
    hn::StoreInterleaved4(Clamp01(sum.x), Clamp01(sum.y), Clamp01(sum.z), a_clamped, df, out);
}

std::size_t LightBlockLanes() { return hn::Lanes(DF()); }

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // include guard
