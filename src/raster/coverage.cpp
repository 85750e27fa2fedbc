// Sample patterns of the anti-aliasing modes (section 4.6).
#include "raster/coverage.h"

#include <algorithm>
#include <cstdlib>

namespace tessera {
namespace {

SamplePattern make_pattern(int count) {
    SamplePattern p{};
    if (count == 1) {  // the pixel centre alone
        p.count = 1;
        return p;
    }
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) {
            if (count == 8 && (row + col) % 2 != 0) continue;
            // Sample (col, row) of the 4x4 grid sits at ((col + 0.5) / 4, (row + 0.5) / 4) of
            // the pixel: offsets -96, -32, 32, 96 in 1/256 pixel from the centre.
            const std::int32_t ox = 64 * col - 96, oy = 64 * row - 96;
            p.dx[p.count] = ox;
            p.dy[p.count] = oy;
            p.fx[p.count] = static_cast<float>(ox) / 256.0f;
            p.fy[p.count] = static_cast<float>(oy) / 256.0f;
            p.margin = std::max({p.margin, std::abs(ox), std::abs(oy)});
            ++p.count;
        }
    }
    return p;
}

}  // namespace

const SamplePattern& sample_pattern(Antialias mode) {
    static const SamplePattern one = make_pattern(1), eight = make_pattern(8),
                               sixteen = make_pattern(16);
    switch (mode) {
        case Antialias::None: return one;
        case Antialias::ABuffer8: return eight;
        case Antialias::ABuffer16: return sixteen;
    }
    return one;
}

int sample_margin(Antialias mode) { return sample_pattern(mode).margin; }

}  // namespace tessera
