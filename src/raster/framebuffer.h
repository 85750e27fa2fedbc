// Frame buffer (section 4.9): finished chunks -> the image. Colours are quantized to 8 bits with
// rounding and written as computed (no gamma), as fixed-function OpenGL writes them; depth is
// copied.
#pragma once

#include <cstdint>

#include "raster/types.h"
#include "tessera/renderer.h"

namespace tessera {

std::uint8_t quantize(float c);

void write_chunk(const ColourChunk& colour, const DepthChunk& depth, FrameBuffer& fb);

}  // namespace tessera
