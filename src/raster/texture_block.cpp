// Block decoding (section 4.7, compressed textures): BC1 (DXT1), BC3 (DXT5) and BC7 blocks ->
// RGBA8 texels. BC1 and BC3 as in the S3TC extension (EXT_texture_compression_s3tc), BC7 as in
// the Khronos Data Format Specification 1.3, section 21 (BPTC).
#include "raster/texture_block.h"

#include <utility>

#include "raster/bc7_tables.h"
#include "raster/trec_decode.h"

namespace tessera {
namespace {

inline std::uint32_t pack(std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a) {
    return r | g << 8 | b << 16 | a << 24;
}

inline std::uint32_t load16(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8;
}

// BC1's colour half: two RGB565 endpoints and 2-bit indices. `four` forces the four-colour
// interpretation (BC3's colour block); BC1 takes three colours and transparent black where
// c0 <= c1.
void decode_colour(const std::uint8_t* p, bool four, std::uint32_t texel[16]) {
    const std::uint32_t c0 = load16(p), c1 = load16(p + 2);
    std::uint32_t rgb[2][3];
    for (int k = 0; k < 2; ++k) {
        const std::uint32_t c = k ? c1 : c0;
        const std::uint32_t r = c >> 11, g = (c >> 5) & 63, b = c & 31;
        rgb[k][0] = r << 3 | r >> 2;
        rgb[k][1] = g << 2 | g >> 4;
        rgb[k][2] = b << 3 | b >> 2;
    }
    std::uint32_t colour[4];
    colour[0] = pack(rgb[0][0], rgb[0][1], rgb[0][2], 255);
    colour[1] = pack(rgb[1][0], rgb[1][1], rgb[1][2], 255);
    std::uint32_t mix[2][3];
    if (four || c0 > c1) {
        for (int k = 0; k < 3; ++k) {
            mix[0][k] = (2 * rgb[0][k] + rgb[1][k]) / 3;
            mix[1][k] = (rgb[0][k] + 2 * rgb[1][k]) / 3;
        }
        colour[2] = pack(mix[0][0], mix[0][1], mix[0][2], 255);
        colour[3] = pack(mix[1][0], mix[1][1], mix[1][2], 255);
    } else {
        for (int k = 0; k < 3; ++k) mix[0][k] = (rgb[0][k] + rgb[1][k]) / 2;
        colour[2] = pack(mix[0][0], mix[0][1], mix[0][2], 255);
        colour[3] = 0;
    }
    const std::uint32_t indices = load16(p + 4) | load16(p + 6) << 16;
    for (int i = 0; i < 16; ++i) texel[i] = colour[(indices >> (2 * i)) & 3];
}

// A little-endian bit stream over one 128-bit BC7 block.
struct Bits {
    std::uint64_t lo, hi;
    int pos = 0;
    explicit Bits(const std::uint8_t* p) : lo(0), hi(0) {
        for (int i = 7; i >= 0; --i) {
            lo = lo << 8 | p[i];
            hi = hi << 8 | p[i + 8];
        }
    }
    std::uint32_t take(int n) {
        if (n == 0) return 0;
        std::uint64_t v;
        if (pos >= 64)
            v = hi >> (pos - 64);
        else if (pos + n <= 64)
            v = lo >> pos;
        else
            v = lo >> pos | hi << (64 - pos);
        pos += n;
        return static_cast<std::uint32_t>(v & ((std::uint64_t{1} << n) - 1));
    }
};

// BC7's eight modes (specification table 110).
struct Bc7Mode {
    int subsets, partition_bits, rotation_bits, selector_bits, colour_bits, alpha_bits;
    int endpoint_pbits, shared_pbits, index_bits, index2_bits;
};
constexpr Bc7Mode kModes[8] = {
    {3, 4, 0, 0, 4, 0, 1, 0, 3, 0}, {2, 6, 0, 0, 6, 0, 0, 1, 3, 0}, {3, 6, 0, 0, 5, 0, 0, 0, 2, 0},
    {2, 6, 0, 0, 7, 0, 1, 0, 2, 0}, {1, 0, 2, 1, 5, 6, 0, 0, 2, 3}, {1, 0, 2, 0, 7, 8, 0, 0, 2, 2},
    {1, 0, 0, 0, 7, 7, 1, 0, 4, 0}, {2, 6, 0, 0, 5, 5, 1, 0, 2, 0},
};

inline const std::uint8_t* weights(int bits) {
    return bits == 2 ? bc7::kWeights2 : bits == 3 ? bc7::kWeights3 : bc7::kWeights4;
}

inline std::uint32_t interpolate(std::uint32_t e0, std::uint32_t e1, std::uint32_t w) {
    return ((64 - w) * e0 + w * e1 + 32) >> 6;
}

}  // namespace

void decode_bc1(const std::uint8_t* block, std::uint32_t texel[16]) {
    decode_colour(block, false, texel);
}

void decode_bc3(const std::uint8_t* block, std::uint32_t texel[16]) {
    decode_colour(block + 8, true, texel);
    const std::uint32_t a0 = block[0], a1 = block[1];
    std::uint32_t alpha[8] = {a0, a1};
    if (a0 > a1) {
        for (std::uint32_t k = 1; k < 7; ++k) alpha[k + 1] = ((7 - k) * a0 + k * a1) / 7;
    } else {
        for (std::uint32_t k = 1; k < 5; ++k) alpha[k + 1] = ((5 - k) * a0 + k * a1) / 5;
        alpha[6] = 0;
        alpha[7] = 255;
    }
    std::uint64_t indices = 0;
    for (int i = 7; i >= 2; --i) indices = indices << 8 | block[i];
    for (int i = 0; i < 16; ++i)
        texel[i] = (texel[i] & 0x00FFFFFFu) | alpha[(indices >> (3 * i)) & 7] << 24;
}

void decode_bc7(const std::uint8_t* block, std::uint32_t texel[16]) {
    Bits bits(block);
    int mode = 0;
    while (mode < 8 && bits.take(1) == 0) ++mode;
    if (mode == 8) {  // no mode bit set: reserved, decodes to transparent black
        for (int i = 0; i < 16; ++i) texel[i] = 0;
        return;
    }
    const Bc7Mode& m = kModes[mode];
    const std::uint32_t partition = bits.take(m.partition_bits);
    const std::uint32_t rotation = bits.take(m.rotation_bits);
    const std::uint32_t selector = bits.take(m.selector_bits);
    // Endpoints: all reds, then greens, blues, alphas; subset s has endpoints 2s and 2s + 1.
    const int endpoints = 2 * m.subsets;
    std::uint32_t e[6][4];
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < endpoints; ++k) e[k][c] = bits.take(m.colour_bits);
    for (int k = 0; k < endpoints; ++k) e[k][3] = m.alpha_bits ? bits.take(m.alpha_bits) : 255;
    int cbits = m.colour_bits, abits = m.alpha_bits;
    if (m.endpoint_pbits || m.shared_pbits) {
        std::uint32_t p[6];
        if (m.endpoint_pbits) {
            for (int k = 0; k < endpoints; ++k) p[k] = bits.take(1);
        } else {
            for (int s = 0; s < m.subsets; ++s) p[2 * s] = p[2 * s + 1] = bits.take(1);
        }
        for (int k = 0; k < endpoints; ++k) {
            for (int c = 0; c < 3; ++c) e[k][c] = e[k][c] << 1 | p[k];
            if (abits) e[k][3] = e[k][3] << 1 | p[k];
        }
        ++cbits;
        if (abits) ++abits;
    }
    // Widen to 8 bits by repeating the high bits into the low ones.
    for (int k = 0; k < endpoints; ++k) {
        for (int c = 0; c < 3; ++c) {
            e[k][c] <<= 8 - cbits;
            e[k][c] |= e[k][c] >> cbits;
        }
        if (abits) {
            e[k][3] <<= 8 - abits;
            e[k][3] |= e[k][3] >> abits;
        }
    }
    // Subset of each texel, and the anchors (their index has one bit less).
    int subset[16];
    int anchor1 = -1, anchor2 = -1;
    for (int i = 0; i < 16; ++i)
        subset[i] = m.subsets == 2   ? (bc7::kPartition2[partition] >> i) & 1
                    : m.subsets == 3 ? (bc7::kPartition3[partition] >> (2 * i)) & 3
                                     : 0;
    if (m.subsets == 2) anchor1 = bc7::kAnchor2[partition];
    if (m.subsets == 3) {
        anchor1 = bc7::kAnchor3[partition][0];
        anchor2 = bc7::kAnchor3[partition][1];
    }
    std::uint32_t index[16], index2[16] = {};
    for (int i = 0; i < 16; ++i) {
        const bool anchor = i == 0 || i == anchor1 || i == anchor2;
        index[i] = bits.take(m.index_bits - (anchor ? 1 : 0));
    }
    if (m.index2_bits)
        for (int i = 0; i < 16; ++i) index2[i] = bits.take(m.index2_bits - (i == 0 ? 1 : 0));
    // Modes 4 and 5: colour from the first index set and alpha from the second, swapped in
    // mode 4 when the selector bit is set.
    const std::uint8_t* wc = weights(m.index_bits);
    const std::uint8_t* wa = m.index2_bits ? weights(m.index2_bits) : wc;
    for (int i = 0; i < 16; ++i) {
        const std::uint32_t* e0 = e[2 * subset[i]];
        const std::uint32_t* e1 = e[2 * subset[i] + 1];
        std::uint32_t ic = index[i], ia = m.index2_bits ? index2[i] : index[i];
        const std::uint8_t* w_c = wc;
        const std::uint8_t* w_a = wa;
        if (selector) {
            std::swap(ic, ia);
            std::swap(w_c, w_a);
        }
        std::uint32_t c[4];
        for (int k = 0; k < 3; ++k) c[k] = interpolate(e0[k], e1[k], w_c[ic]);
        c[3] = interpolate(e0[3], e1[3], w_a[ia]);
        if (rotation) std::swap(c[3], c[rotation - 1]);
        texel[i] = pack(c[0], c[1], c[2], c[3]);
    }
}

void decode_block(TextureFormat format, const std::uint8_t* block, std::uint32_t texel[16]) {
    switch (format) {
        case TextureFormat::BC1: decode_bc1(block, texel); return;
        case TextureFormat::BC3: decode_bc3(block, texel); return;
        case TextureFormat::BC7: decode_bc7(block, texel); return;
        case TextureFormat::RGBA8:
        case TextureFormat::TREC: break;  // TREC decodes whole tiles (trec_decode.h)
    }
    for (int i = 0; i < 16; ++i) texel[i] = 0;
}

std::uint32_t compressed_texel(const Texture::Storage& s, int l, int x, int y) {
    int slot = 0;
    const std::size_t b = s.block_index(l, x, y, slot);
    if (s.format == TextureFormat::TREC) {
        int sub_x = 0, sub_y = 0;
        std::uint32_t tile[kTrecTexels];
        decode_trec_tile(s, trec_tile_of_block(s, b, sub_x, sub_y), tile);
        return tile[(4 * sub_y + (slot >> kTileShift)) * kTrecTileSide + 4 * sub_x +
                    (slot & kTileMask)];
    }
    std::uint32_t texel[16];
    decode_block(s.format, s.blocks.data() + b * static_cast<std::size_t>(s.block_bytes), texel);
    return texel[slot];
}

}  // namespace tessera
