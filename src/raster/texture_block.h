// Block decoding, the first step of texture mapping (section 4.7) for a compressed texture: one
// 4x4 block of BC1, BC3 or BC7 -> its 16 RGBA8 texels; and the chunk's small cache of decoded
// blocks the sampler reads them through (docs/textures.md, Compressed textures).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "raster/texture_storage.h"

namespace tessera {

// Each writes texel[i], i = row * 4 + column with row 0 the block's top row, RGBA8 packed with R
// in the low byte. BC1's and BC3's interpolated colours are (2 c0 + c1) / 3 and (c0 + c1) / 2 of
// the 8-bit endpoints, truncated (the specifications leave the rounding open; this is
// libsquish's; llvmpipe's differs by 1 in some texels); BC7's arithmetic is exact in its
// specification (and Mesa's decoder gives the same bits).
void decode_bc1(const std::uint8_t* block, std::uint32_t texel[16]);
void decode_bc3(const std::uint8_t* block, std::uint32_t texel[16]);
void decode_bc7(const std::uint8_t* block, std::uint32_t texel[16]);
void decode_block(TextureFormat format, const std::uint8_t* block, std::uint32_t texel[16]);

// Texel (x, y) of level l of a compressed texture, decoding its block (for Texture::texel).
std::uint32_t compressed_texel(const Texture::Storage& s, int l, int x, int y);

// TREC's part of a chunk's cache (trec_decode.cpp): its libjpeg decompressor and the 8x8 tiles
// it decoded, made at the cache's first TREC miss.
struct TrecTiles;
void destroy_trec_tiles(TrecTiles*);

// Decoded 8x8 TREC tiles a chunk keeps (256 bytes each: 32 KiB, made at its first TREC miss).
// A 32x32 chunk sampling at about one texel a pixel touches 25 tiles of a level, 34 with
// trilinear's second level; where a chunk spans levels and primitives, more: at most 109 in any
// chunk of bench/textured.json (docs/textures.md, TREC), so that every chunk there decodes each
// of its tiles once. The smallest power of two above that.
inline constexpr int kTrecTiles = 128;

// The decoded-block cache of one chunk's texture mapping: direct-mapped, kEntries blocks of
// 64 bytes (8 KiB, in L1 beside the chunk's buffers), keyed by the texture's storage and the
// block's index. A 32x32 chunk sampling a texture at one texel a pixel touches about 81 blocks
// of a level, 100-odd with trilinear's second level. Hits and misses are counted: a miss reads
// the block (8 or 16 bytes) from texture memory, a hit reads nothing from it. A TREC texture's
// blocks come from the chunk's decoded tiles behind this cache: a block missed here whose tile
// is decoded already is a hit (nothing read), so a miss is a tile decoded and read.
struct DecodedBlockCache {
    static constexpr int kShift = 7;
    static constexpr int kEntries = 1 << kShift;

    const Texture::Storage* owner[kEntries] = {};  // nullptr: the entry is empty
    std::size_t block[kEntries];                   // valid where owner is set
    TexelTile tile[kEntries];
    std::uint64_t hits = 0, misses = 0;
    std::uint64_t bytes_read = 0;  // block bytes read from texture memory (the misses')
    // Decoded TREC tiles kept (1..kTrecTiles; fewer only in tests, to compare with).
    int trec_capacity = kTrecTiles;
    std::unique_ptr<TrecTiles, void (*)(TrecTiles*)> trec{nullptr, &destroy_trec_tiles};

    // Fibonacci hashing: a block and the one below it in the grid (b + tiles_x) fall in
    // different entries whatever the width, which b mod kEntries would not give.
    static int entry(std::size_t b) {
        return static_cast<int>((static_cast<std::uint32_t>(b) * 2654435769u) >> (32 - kShift));
    }

    const TexelTile& get(const Texture::Storage& s, std::size_t b) {
        const int e = entry(b);
        if (owner[e] == &s && block[e] == b) {
            ++hits;
            return tile[e];
        }
        if (s.format == TextureFormat::TREC) return fill_trec(s, b);
        ++misses;
        bytes_read += static_cast<std::uint64_t>(s.block_bytes);
        owner[e] = &s;
        block[e] = b;
        decode_block(s.format, s.blocks.data() + b * static_cast<std::size_t>(s.block_bytes),
                     tile[e].texel);
        return tile[e];
    }

    // A TREC block not in the cache (trec_decode.cpp): finds the 8x8 tile holding block b among
    // the chunk's decoded tiles, or decodes it there (a miss: counts the tile's bytes, its
    // entropy data and its offset, as read), and puts its four blocks in the cache, as a
    // texture cache fills lines from one decompressed tile. Returns block b's entry.
    const TexelTile& fill_trec(const Texture::Storage& s, std::size_t b);
};

}  // namespace tessera
