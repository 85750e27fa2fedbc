// TREC tile decoding (section 1.2.2, Talisman's texture compression; section 4.7, texture
// mapping): a tile's entropy-coded JPEG data, read with the texture's tables and headers ->
// 8x8 RGBA8 texels; a chunk's decoded tiles, and the decoded-block cache's fill from them.
#include "raster/trec_decode.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE first
#include <jpeglib.h>
// clang-format on

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <csetjmp>
#include <memory>
#include <vector>

#include "core/jpeg_error.h"
#include "raster/texture_block.h"
#include "tessera/error.h"

namespace tessera {
namespace {

// A source that hands libjpeg up to three pieces of memory in turn (tables; or headers, the
// tile's data, EOI), so that a tile is decoded without copying it next to its headers.
struct Pieces {
    jpeg_source_mgr mgr;  // first, as above
    const std::uint8_t* data[3];
    std::size_t size[3];
    int count, next;
};

void init_source(j_decompress_ptr) {}
void term_source(j_decompress_ptr) {}
boolean fill_input_buffer(j_decompress_ptr ci) {
    auto* p = reinterpret_cast<Pieces*>(ci->src);
    // Past the last piece: an end-of-image marker, as jpeg_mem_src gives a truncated stream.
    static const JOCTET kEoi[2] = {0xFF, JPEG_EOI};
    if (p->next < p->count) {
        p->mgr.next_input_byte = p->data[p->next];
        p->mgr.bytes_in_buffer = p->size[p->next];
        ++p->next;
    } else {
        p->mgr.next_input_byte = kEoi;
        p->mgr.bytes_in_buffer = 2;
    }
    return TRUE;
}
void skip_input_data(j_decompress_ptr ci, long n) {
    while (n > 0) {
        if (ci->src->bytes_in_buffer == 0) fill_input_buffer(ci);
        const auto k = std::min<std::size_t>(static_cast<std::size_t>(n), ci->src->bytes_in_buffer);
        ci->src->next_input_byte += k;
        ci->src->bytes_in_buffer -= k;
        n -= static_cast<long>(k);
    }
}

void set_pieces(Pieces& p, int count) {
    p.count = count;
    p.next = 0;
    p.mgr.bytes_in_buffer = 0;
    p.mgr.next_input_byte = nullptr;
}

}  // namespace

// A libjpeg decompressor with its error and source managers, and the texture whose tables it
// holds; libjpeg keeps tables from one datastream to the next, so a chunk's decoder reads a
// texture's tables once, not once a tile.
struct TrecDecoder {
    jpeg_decompress_struct ci{};
    JpegError err{};
    Pieces src{};
    bool created = false;
    const Texture::Storage* tables_of = nullptr;
};

void destroy_trec_decoder(TrecDecoder* d) {
    if (d && d->created) jpeg_destroy_decompress(&d->ci);
    delete d;
}

namespace {

// Plain data across the setjmp: the decoder and the output live in the caller.
bool decode(TrecDecoder* d, const Texture::Storage* s, std::size_t t, std::uint32_t* texel) {
    jpeg_decompress_struct* ci = &d->ci;
    Pieces* src = &d->src;
    if (setjmp(d->err.jump)) return false;
    if (!d->created) {
        ci->err = jpeg_errors_to(d->err, true);
        jpeg_create_decompress(ci);
        d->created = true;
        src->mgr.init_source = init_source;
        src->mgr.fill_input_buffer = fill_input_buffer;
        src->mgr.skip_input_data = skip_input_data;
        src->mgr.resync_to_restart = jpeg_resync_to_restart;
        src->mgr.term_source = term_source;
        ci->src = &src->mgr;
    }
    if (d->tables_of != s) {
        // The tables, kept by the decompressor for the abbreviated images that follow.
        d->tables_of = nullptr;
        src->data[0] = s->trec.tables.data();
        src->size[0] = s->trec.tables.size();
        set_pieces(*src, 1);
        if (jpeg_read_header(ci, FALSE) != JPEG_HEADER_TABLES_ONLY) return false;
        d->tables_of = s;
    }
    static const JOCTET kEoi[2] = {0xFF, JPEG_EOI};
    src->data[0] = s->trec.header.data();
    src->size[0] = s->trec.header.size();
    src->data[1] = s->blocks.data() + s->trec.offset[t];
    src->size[1] = s->trec.offset[t + 1] - s->trec.offset[t];
    src->data[2] = kEoi;
    src->size[2] = 2;
    set_pieces(*src, 3);
    jpeg_read_header(ci, TRUE);
    ci->out_color_space = JCS_EXT_RGBA;  // alpha 255; R in the first byte
    ci->dct_method = JDCT_ISLOW;
    jpeg_start_decompress(ci);
    while (ci->output_scanline < ci->output_height) {
        JSAMPROW row = reinterpret_cast<JSAMPROW>(texel + ci->output_scanline * kTrecTileSide);
        jpeg_read_scanlines(ci, &row, 1);
    }
    jpeg_finish_decompress(ci);
    return true;
}

// The level block b of the 4x4 grid lies in.
int level_of_block(const Texture::Storage& s, std::size_t b) {
    int l = 0;
    while (l + 1 < s.levels && s.level[l + 1].first_tile <= b) ++l;
    return l;
}

}  // namespace

void decode_trec_tile(TrecDecoder& d, const Texture::Storage& s, std::size_t t,
                      std::uint32_t texel[kTrecTexels]) {
    static_assert(sizeof(std::uint32_t) == 4, "RGBA8 texels are written as 4 bytes each");
    if (decode(&d, &s, t, texel)) return;
    // After an error libjpeg's state is undefined until it is reset: start from no tables.
    if (d.created) jpeg_abort_decompress(&d.ci);
    d.tables_of = nullptr;
    throw Error(fmt::format("TREC tile {}: libjpeg: {}", t, d.err.message));
}

void decode_trec_tile(const Texture::Storage& s, std::size_t t, std::uint32_t texel[kTrecTexels]) {
    const std::unique_ptr<TrecDecoder, void (*)(TrecDecoder*)> d(new TrecDecoder,
                                                                 &destroy_trec_decoder);
    decode_trec_tile(*d, s, t, texel);
}

std::size_t trec_tile_of_block(const Texture::Storage& s, std::size_t b, int& sub_x, int& sub_y) {
    const int l = level_of_block(s, b);
    const Texture::Storage::Level& lv = s.level[l];
    const std::size_t local = b - lv.first_tile;
    const std::size_t by = local / static_cast<std::size_t>(lv.tiles_x);
    const std::size_t bx = local % static_cast<std::size_t>(lv.tiles_x);
    sub_x = static_cast<int>(bx & 1);
    sub_y = static_cast<int>(by & 1);
    return s.trec.first_tile[l] + (by >> 1) * static_cast<std::size_t>(trec_tiles_x(lv)) +
           (bx >> 1);
}

// The tiles a chunk's TREC textures decoded, keyed by texture and tile: an open-addressed table
// (linear probing, at most half full) over `capacity` decoded tiles. When all are in use the
// table starts over empty: a chunk that needs more tiles than it holds decodes some of them
// again, which costs time and counted bytes, never a wrong texel.
struct TrecTiles {
    struct Key {
        const Texture::Storage* owner = nullptr;  // nullptr: the slot is empty
        std::size_t tile = 0;
        int data = 0;  // index into `texels`
    };

    std::unique_ptr<TrecDecoder, void (*)(TrecDecoder*)> decoder{new TrecDecoder,
                                                                 &destroy_trec_decoder};
    int capacity, used = 0;
    std::vector<Key> slot;  // a power of two, at least 2 capacity
    // `capacity` tiles, left uninitialized (32 KiB a chunk not to clear): each is written by
    // its decode before a slot names it.
    std::unique_ptr<std::array<std::uint32_t, kTrecTexels>[]> texels;

    explicit TrecTiles(int tiles)
        : capacity(std::max(1, tiles)),
          texels(new std::array<std::uint32_t, kTrecTexels>[static_cast<std::size_t>(capacity)]) {
        std::size_t n = 2;
        while (n < 2 * static_cast<std::size_t>(capacity)) n *= 2;
        slot.resize(n);
    }

    // Tile t of s's texels, row 0 at the top; `decoded` says whether it was decoded now.
    const std::uint32_t* find_or_decode(const Texture::Storage& s, std::size_t t, bool& decoded) {
        const std::size_t mask = slot.size() - 1;
        const std::uint64_t key =
            static_cast<std::uint64_t>(t) ^
            (static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(&s)) << 20);
        std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask;
        for (; slot[i].owner; i = (i + 1) & mask)
            if (slot[i].owner == &s && slot[i].tile == t) {
                decoded = false;
                return texels[static_cast<std::size_t>(slot[i].data)].data();
            }
        if (used == capacity) {
            std::fill(slot.begin(), slot.end(), Key{});
            used = 0;
            return find_or_decode(s, t, decoded);
        }
        // Decoded before the slot is taken, so that a tile libjpeg refuses leaves no entry.
        decode_trec_tile(*decoder, s, t, texels[static_cast<std::size_t>(used)].data());
        slot[i] = {&s, t, used++};
        decoded = true;
        return texels[static_cast<std::size_t>(slot[i].data)].data();
    }
};

void destroy_trec_tiles(TrecTiles* t) { delete t; }

const TexelTile& DecodedBlockCache::fill_trec(const Texture::Storage& s, std::size_t b) {
    int sub_x = 0, sub_y = 0;
    const std::size_t t = trec_tile_of_block(s, b, sub_x, sub_y);
    if (!trec) trec.reset(new TrecTiles(trec_capacity));
    bool decoded = false;
    const std::uint32_t* texel = trec->find_or_decode(s, t, decoded);
    if (decoded) {
        ++misses;
        bytes_read += s.trec.offset[t + 1] - s.trec.offset[t] + sizeof(std::uint32_t);
    } else {
        ++hits;
    }
    // The tile's blocks that exist in the grid, block b last so that a sibling sharing its entry
    // cannot evict it.
    const Texture::Storage::Level& lv = s.level[level_of_block(s, b)];
    const std::size_t rows = static_cast<std::size_t>((lv.height + kTileMask) >> kTileShift);
    const std::size_t local = b - lv.first_tile;
    const std::size_t by0 = local / static_cast<std::size_t>(lv.tiles_x) - sub_y;
    const std::size_t bx0 = local % static_cast<std::size_t>(lv.tiles_x) - sub_x;
    for (int k = 3; k >= 0; --k) {
        const int sx = (k & 1) ^ sub_x, sy = (k >> 1) ^ sub_y;  // k = 0: block b
        const std::size_t bx = bx0 + sx, by = by0 + sy;
        if (bx >= static_cast<std::size_t>(lv.tiles_x) || by >= rows) continue;
        const std::size_t nb = lv.first_tile + by * lv.tiles_x + bx;
        const int e = entry(nb);
        owner[e] = &s;
        block[e] = nb;
        for (int i = 0; i < 16; ++i)
            tile[e].texel[i] =
                texel[(4 * sy + (i >> kTileShift)) * kTrecTileSide + 4 * sx + (i & kTileMask)];
    }
    return tile[entry(b)];
}

}  // namespace tessera
