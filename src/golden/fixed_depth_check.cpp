// Golden model, depth check (section 4.2): the primitive's depth at one sample, from its plane in
// raw units (2^-40) rounded to the depth format (2^-24, 1.0 = 2^24), and the depth test against
// the stored depth with the frame's depth function, in integers.
#include "golden/fixed_stages.h"

namespace tessera::golden {

DepthResult fixed_depth_check(const FixedPrimitive& p, const SamplePattern& s, DepthFunc func,
                              bool depth_clip, int px, int py, int sample, std::int64_t stored) {
    const std::int64_t raw = p.z.at(px - p.ox, py - p.oy, s.dx[sample], s.dy[sample]);
    std::int64_t z = round_shift(raw, kPlaneExtraBits);
    // Scissor mode does not clip against the back plane: a depth outside [0, 1] is discarded,
    // as the float pipeline does. Clipped geometry lies in [0, 1] up to rounding: clamped.
    if (depth_clip && (z < 0 || z > kDepthOne)) return {z, false};
    z = z < 0 ? 0 : (z > kDepthOne ? kDepthOne : z);
    bool pass = false;
    switch (func) {
        case DepthFunc::Never: pass = false; break;
        case DepthFunc::Less: pass = z < stored; break;
        case DepthFunc::Equal: pass = z == stored; break;
        case DepthFunc::LessEqual: pass = z <= stored; break;
        case DepthFunc::Greater: pass = z > stored; break;
        case DepthFunc::NotEqual: pass = z != stored; break;
        case DepthFunc::GreaterEqual: pass = z >= stored; break;
        case DepthFunc::Always: pass = true; break;
    }
    return {z, pass};
}

}  // namespace tessera::golden
