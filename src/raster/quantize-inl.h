// The frame buffer's quantization (section 4.9) as vector operations, for the kernels that write
// RGBA8: the frame buffer's own and shading's, where shading is the chunk's last stage. Each is
// quantize()'s clamp, scale and rounding, so every target gives its bits.
#if defined(TESSERA_RASTER_QUANTIZE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_QUANTIZE_INL_H_
#undef TESSERA_RASTER_QUANTIZE_INL_H_
#else
#define TESSERA_RASTER_QUANTIZE_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Channels to their 8-bit values as int32 lanes: clamped to [0, 1] (NaN to 0), then c * 255 + 1/2
// truncated, quantize()'s steps. That lies in [0.5, 255.5], so its truncation is a small whole
// number: added to 2^23 it is exact, and the sum's low mantissa bits are the number, read
// without the general conversion's handling of lanes out of range.
template <class DF, class V>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> Quantize(DF df, V c) {
    const hn::RebindToSigned<DF> di;
    c = hn::IfThenElse(hn::Gt(c, hn::Zero(df)), c, hn::Zero(df));  // NaN too
    c = hn::IfThenElse(hn::Lt(hn::Set(df, 1.0f), c), hn::Set(df, 1.0f), c);
    const V whole = hn::Trunc(hn::Add(hn::Mul(c, hn::Set(df, 255.0f)), hn::Set(df, 0.5f)));
    return hn::And(hn::BitCast(di, hn::Add(whole, hn::Set(df, 8388608.0f))), hn::Set(di, 0xFF));
}

// Four channels' lanes to pack_rgba8's words: R in the low byte.
template <class DF, class V>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> PackRgba8(DF df, V r, V g, V b, V a) {
    const hn::RebindToUnsigned<DF> du;
    const auto q0 = hn::BitCast(du, Quantize(df, r)), q1 = hn::BitCast(du, Quantize(df, g)),
               q2 = hn::BitCast(du, Quantize(df, b)), q3 = hn::BitCast(du, Quantize(df, a));
    return hn::Or(hn::Or(q0, hn::ShiftLeft<8>(q1)),
                  hn::Or(hn::ShiftLeft<16>(q2), hn::ShiftLeft<24>(q3)));
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_QUANTIZE_INL_H_
