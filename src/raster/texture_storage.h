// Texture storage (thesis section 1.16, "the most memory-intensive part of the pipeline"): the
// texels of every mip level in 4x4 tiles of one 64-byte cache line each. Built by texture.cpp,
// read by texture_sample.cpp; docs/textures.md says why this layout.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "tessera/texture.h"

namespace tessera {

// Texels a side of a tile: 4x4 RGBA8 texels = 64 bytes, one cache line on every x86 and most ARM
// cores. A bilinear 2x2 footprint then lies in one line 9 times in 16, in two 6 times, in four
// once.
inline constexpr int kTileShift = 2;
inline constexpr int kTileSide = 1 << kTileShift;
inline constexpr int kTileMask = kTileSide - 1;

// One tile: texel (x, y) of the tile at texel[y * 4 + x], RGBA8 packed with R in the low byte.
struct alignas(64) TexelTile {
    std::uint32_t texel[kTileSide * kTileSide];
};
static_assert(sizeof(TexelTile) == 64 && alignof(TexelTile) == 64);

struct Texture::Storage {
    // RGBA8: the texels are in `tiles`. BC1, BC3, BC7: in `blocks`, one 8- or 16-byte block per
    // tile of the same grid (first_tile and tiles_x index blocks too), but each level's blocks in
    // the order files store them: top row of blocks first, each block's texels top row first, so
    // that a .dds level is copied as it is (texture_compressed.cpp, docs/textures.md).
    TextureFormat format = TextureFormat::RGBA8;
    int block_bytes = 0;               // 8 (BC1) or 16 (BC3, BC7); 0 for RGBA8 and TREC
    std::vector<std::uint8_t> blocks;  // compressed formats only

    // TREC (trec_decode.h): each level is a grid of 8x8-texel tiles, 2x2 of the 4x4 blocks, top
    // row of tiles first. `blocks` holds each tile's entropy-coded JPEG data, one after another;
    // tile t's bytes are [trec_offset[t], trec_offset[t + 1]). The JPEG tables (DQT, DHT) and
    // the frame and scan headers (SOI, SOF0, SOS) are the same for every tile: stored once.
    struct Trec {
        int quality = 0;                             // libjpeg's 1..100
        std::vector<std::uint32_t> offset;           // tiles + 1 entries
        std::vector<std::uint8_t> tables;            // a tables-only JPEG datastream
        std::vector<std::uint8_t> header;            // SOI, SOF0 (8x8, 3 components, 4:4:4), SOS
        std::size_t first_tile[kMaxMipLevels] = {};  // each level's first tile in `offset`
    } trec;

    struct Level {
        int width = 0, height = 0;            // texels
        float fwidth = 0.0f, fheight = 0.0f;  // the same as floats, for u * width in the sampler
        int tiles_x = 0;                      // tiles per row of tiles: ceil(width / 4)
        std::size_t first_tile = 0;           // index of the level's first tile in `tiles`
    };

    int levels = 0;  // 1..kMaxMipLevels; level `levels - 1` is 1x1
    Level level[kMaxMipLevels];
    // The same per level as tables of 16 entries (past the last level: the last's), which the
    // vector sampler looks up per lane; first_texel is first_tile * 16.
    struct alignas(64) LevelTables {
        std::int32_t width[16], height[16], tiles_x[16], first_texel[16];
        float fwidth[16], fheight[16];
    } tables;
    // Every level, level 0 first, each a row-major grid of tiles (bottom row of tiles first),
    // padded to whole tiles; the padding texels are zero and never read.
    std::vector<TexelTile> tiles;

    std::size_t tile_index(int l, int x, int y) const {
        const Level& lv = level[l];
        return lv.first_tile + static_cast<std::size_t>(y >> kTileShift) * lv.tiles_x +
               static_cast<std::size_t>(x >> kTileShift);
    }
    // Texel (x, y) of level l; the caller keeps 0 <= x < width, 0 <= y < height.
    std::uint32_t fetch(int l, int x, int y) const {
        return tiles[tile_index(l, x, y)].texel[(y & kTileMask) * kTileSide + (x & kTileMask)];
    }
    std::uint32_t& at(int l, int x, int y) {
        return tiles[tile_index(l, x, y)].texel[(y & kTileMask) * kTileSide + (x & kTileMask)];
    }
    // Block index and texel slot of texel (x, y) of level l in a compressed texture.
    std::size_t block_index(int l, int x, int y, int& slot) const {
        const Level& lv = level[l];
        const int yf = lv.height - 1 - y;  // blocks are stored top row first
        slot = (yf & kTileMask) * kTileSide + (x & kTileMask);
        return lv.first_tile + static_cast<std::size_t>(yf >> kTileShift) * lv.tiles_x +
               static_cast<std::size_t>(x >> kTileShift);
    }
    // Bytes of texel memory, padding included.
    std::size_t bytes() const {
        return tiles.size() * sizeof(TexelTile) + blocks.size() +
               trec.offset.size() * sizeof(std::uint32_t) + trec.tables.size() + trec.header.size();
    }
};

// Level sizes and tile offsets of the chain of a width x height texture (texture.cpp); with
// `tiles` the zeroed tiles too, else none (a compressed texture fills `blocks` instead).
std::shared_ptr<Texture::Storage> allocate_storage(int width, int height, bool tiles = true);

}  // namespace tessera
