// Load-time encoding of BC7 blocks (docs/textures.md, Compressed textures): 16 RGBA8 texels ->
// one 16-byte block, for Texture::compress. Debian has no BC7 encoder library; this one uses
// mode 6 alone (one subset, RGBA endpoints of 7 bits plus a p-bit each, 4-bit indices).
#pragma once

#include <cstdint>

namespace tessera {

// texel[i] (i = row * 4 + column, row 0 the block's top), RGBA8 packed with R in the low byte;
// bit i of `mask` set where texel i counts (padding texels past a level's edge do not).
void encode_bc7(const std::uint32_t texel[16], std::uint32_t mask, std::uint8_t block[16]);

}  // namespace tessera
