// TREC tile decoding, the first step of texture mapping (section 4.7) for a texture stored as
// Talisman's JPEG-like codec (section 1.2.2): one 8x8-texel tile's entropy-coded data ->
// its 64 RGBA8 texels, by libjpeg-turbo (docs/textures.md, Compressed textures: TREC).
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/texture_block.h"
#include "raster/texture_storage.h"

namespace tessera {

inline constexpr int kTrecTileSide = 8;  // texels; one JPEG MCU at 4:4:4
inline constexpr int kTrecTexels = kTrecTileSide * kTrecTileSide;

// Tile grid of a level: tiles per row and rows of tiles.
inline int trec_tiles_x(const Texture::Storage::Level& lv) {
    return (lv.width + kTrecTileSide - 1) / kTrecTileSide;
}
inline int trec_tiles_y(const Texture::Storage::Level& lv) {
    return (lv.height + kTrecTileSide - 1) / kTrecTileSide;
}

// A libjpeg decompressor that keeps the tables of the texture it last decoded (one a chunk, in
// its TrecTiles).
struct TrecDecoder;
void destroy_trec_decoder(TrecDecoder*);

// Tile `t` of `s` (an index into s.trec.offset) -> texel[i], i = row * 8 + column, row 0 the
// tile's top row, RGBA8 packed with R in the low byte and alpha 255. libjpeg's baseline decoder
// with its defaults (islow IDCT, which is exact in its specification's integer arithmetic) reads
// the texture's tables, then the tile's headers and data as one abbreviated datastream.
// Throws tessera::Error if libjpeg refuses the data (never for data trec_encode wrote).
void decode_trec_tile(const Texture::Storage& s, std::size_t t, std::uint32_t texel[kTrecTexels]);
// The same with a decoder kept by the caller (a chunk's, in its decoded tiles), which
// reads a texture's tables once instead of once a tile.
void decode_trec_tile(TrecDecoder& d, const Texture::Storage& s, std::size_t t,
                      std::uint32_t texel[kTrecTexels]);

// The tile holding block b (an index of the 4x4 block grid, as Storage::block_index gives it)
// and the block's place in the tile: column and row of 4x4 blocks (0 or 1), row 0 at the top.
std::size_t trec_tile_of_block(const Texture::Storage& s, std::size_t b, int& sub_x, int& sub_y);

}  // namespace tessera
