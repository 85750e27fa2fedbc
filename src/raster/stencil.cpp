// The stencil test and its operations, per sample, inside the depth check (OpenGL 1.x section
// 4.1.5, thesis section 4.2).
#include "raster/stencil.h"

#include "core/enum_names.h"
#include "raster/edge_span.h"

namespace tessera {
namespace {

// The scene format's names: the depth function's for the comparisons, GL's for the operations.
constexpr NameTable<StencilFunc, 8> kFuncNames{{{StencilFunc::Never, "never"},
                                                {StencilFunc::Less, "less"},
                                                {StencilFunc::LessEqual, "lequal"},
                                                {StencilFunc::Greater, "greater"},
                                                {StencilFunc::GreaterEqual, "gequal"},
                                                {StencilFunc::Equal, "equal"},
                                                {StencilFunc::NotEqual, "notequal"},
                                                {StencilFunc::Always, "always"}}};
constexpr NameTable<StencilOp, 8> kOpNames{{{StencilOp::Keep, "keep"},
                                            {StencilOp::Zero, "zero"},
                                            {StencilOp::Replace, "replace"},
                                            {StencilOp::Incr, "incr"},
                                            {StencilOp::IncrWrap, "incr_wrap"},
                                            {StencilOp::Decr, "decr"},
                                            {StencilOp::DecrWrap, "decr_wrap"},
                                            {StencilOp::Invert, "invert"}}};

}  // namespace

std::string_view to_string(StencilFunc f) { return name_of(kFuncNames, f); }
std::string_view to_string(StencilOp o) { return name_of(kOpNames, o); }
std::optional<StencilFunc> parse_stencil_func(std::string_view s) {
    return value_of(kFuncNames, s);
}
std::optional<StencilOp> parse_stencil_op(std::string_view s) { return value_of(kOpNames, s); }

void depth_stencil_check(const Primitive& p, std::uint32_t id, const DrawState& state,
                         bool depth_clip, const SamplePattern& pattern, DepthChunk& dc,
                         std::uint8_t* stencil, const LineStippleStart* stipple,
                         DepthCheckCounters& counters, StencilCounters& stencil_counters) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    const Stencil& st = state.stencil;
    const bool stippled = stipple && stipple->axis >= 0 && state.stipple_factor > 0;
    float z_rows[16];
    const auto row = [&](int y) {
        const float fy = static_cast<float>(y - p.oy);
        for (int s = 0; s < n; ++s) z_rows[s] = p.z.row(fy + pattern.fy[s]);
    };
    with_depth_func(state.depth_func, [&](auto f) {
        constexpr DepthFunc F = decltype(f)::value;
        for_each_covered(p, pattern, overlap(p, r), row, [&](int x, int y, CoverageMask mask) {
            if (stippled &&
                !stipple_draws(*stipple, state.stipple_factor, state.stipple_pattern, x, y))
                return true;
            ++counters.rasterized;
            const int base = ((y - r.y0) * r.w + (x - r.x0)) * n;
            const float fx = static_cast<float>(x - p.ox);
            bool any = false;
            for (int s = 0; s < n; ++s) {
                if (!(mask & (1u << s))) continue;
                // The same operations as depth_check's, so the same depths.
                const float z = p.z.at(z_rows[s], fx + pattern.fx[s]);
                if (depth_clip && !(z >= 0.0f && z <= 1.0f)) continue;
                std::uint8_t& sv = stencil[base + s];
                if (state.stencil_test) {
                    ++stencil_counters.tested;
                    if (!stencil_passes(st.func, st.ref, sv, st.read_mask)) {
                        ++stencil_counters.failed;
                        sv = stencil_apply(st.fail, sv, st.ref, st.write_mask);
                        continue;
                    }
                }
                float& stored = dc.depth[base + s];
                const bool pass = depth_passes<F>(z, stored);
                if (state.stencil_test)
                    sv = stencil_apply(pass ? st.pass : st.depth_fail, sv, st.ref, st.write_mask);
                if (!pass) continue;
                any = true;
                if (state.depth_write) stored = z;
                if (state.colour_write) dc.id[base + s] = id;
            }
            counters.passed += any;
            return true;
        });
    });
}

}  // namespace tessera
