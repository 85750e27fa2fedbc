// The stencil test (OpenGL 1.x section 4.1.5) inside the depth check (section 4.2): for the
// primitives of a material or pass with a stencil or write-mask state, each covered sample is
// stencil-tested, then depth-tested, and the stencil operation for the outcome is applied, in
// primitive order per sample, as the chunk's depth check already serialises them. What survives
// is still only an ID per sample: shading stays lazy (docs/stencil.md).
#pragma once

#include <cstdint>

#include "raster/coverage.h"
#include "raster/depth_check.h"
#include "raster/types.h"
#include "tessera/stencil.h"

namespace tessera {

// glStencilFunc: (ref & mask) compared with (stored & mask).
inline bool stencil_passes(StencilFunc f, std::uint8_t ref, std::uint8_t stored,
                           std::uint8_t mask) {
    const unsigned r = ref & mask, s = stored & mask;
    switch (f) {
        case StencilFunc::Never: return false;
        case StencilFunc::Less: return r < s;
        case StencilFunc::LessEqual: return r <= s;
        case StencilFunc::Greater: return r > s;
        case StencilFunc::GreaterEqual: return r >= s;
        case StencilFunc::Equal: return r == s;
        case StencilFunc::NotEqual: return r != s;
        case StencilFunc::Always: break;
    }
    return true;
}

// glStencilOp's operation on `stored`, then glStencilMask's: only write_mask's bits change.
inline std::uint8_t stencil_apply(StencilOp op, std::uint8_t stored, std::uint8_t ref,
                                  std::uint8_t write_mask) {
    unsigned v = stored;
    switch (op) {
        case StencilOp::Keep: return stored;
        case StencilOp::Zero: v = 0; break;
        case StencilOp::Replace: v = ref; break;
        case StencilOp::Incr: v = stored == 0xff ? 0xff : stored + 1u; break;
        case StencilOp::IncrWrap: v = (stored + 1u) & 0xffu; break;
        case StencilOp::Decr: v = stored == 0 ? 0 : stored - 1u; break;
        case StencilOp::DecrWrap: v = (stored + 0xffu) & 0xffu; break;
        case StencilOp::Invert: v = ~unsigned{stored} & 0xffu; break;
    }
    return static_cast<std::uint8_t>((stored & ~write_mask) | (v & write_mask));
}

struct StencilCounters {
    std::uint64_t tested = 0;  // samples stencil-tested
    std::uint64_t failed = 0;  // of those, that failed the stencil test
};

// Primitive `id` over the chunk, sample by sample (one sample at the pixel centre without
// anti-aliasing): samples outside [0,1] in depth with `depth_clip` are discarded; then with
// state.stencil_test the stencil test and, on failure, the `fail` operation; then the depth test
// with state.depth_func, the `depth_fail` or `pass` operation, and where both pass the depth
// (with depth_write) and the ID (with colour_write) written. `stencil` is the chunk's, laid out
// as dc.depth is.
// `stipple`, when not null and p is a stippled segment's (axis >= 0 and state.stipple_factor),
// drops the pixels line stipple leaves out before any test (OpenGL's stipple comes before the
// fragment operations).
void depth_stencil_check(const Primitive& p, std::uint32_t id, const DrawState& state,
                         bool depth_clip, const SamplePattern& pattern, DepthChunk& dc,
                         std::uint8_t* stencil, const LineStippleStart* stipple,
                         DepthCheckCounters& counters, StencilCounters& stencil_counters);

}  // namespace tessera
