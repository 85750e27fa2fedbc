// TREC encoding (section 1.2.2): an RGBA8 mip chain -> per level, 8x8-texel tiles, each an
// abbreviated baseline JPEG datastream written by libjpeg-turbo without its tables; the tables
// and the headers, the same for every tile, are kept once per texture.
#include "scene/trec_encode.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE first
#include <jpeglib.h>
// clang-format on

#include <fmt/format.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/jpeg_error.h"
#include "raster/texture_storage.h"
#include "raster/trec_decode.h"
#include "tessera/error.h"

namespace tessera {
namespace {

// A destination that appends to a vector: the datastream of one jpeg_write_tables or one tile.
struct VectorDest {
    jpeg_destination_mgr mgr;  // first, as above
    std::vector<std::uint8_t>* out;
    std::uint8_t buffer[4096];
};
void init_destination(j_compress_ptr ci) {
    auto* d = reinterpret_cast<VectorDest*>(ci->dest);
    d->out->clear();
    d->mgr.next_output_byte = d->buffer;
    d->mgr.free_in_buffer = sizeof d->buffer;
}
boolean empty_output_buffer(j_compress_ptr ci) {
    auto* d = reinterpret_cast<VectorDest*>(ci->dest);
    d->out->insert(d->out->end(), d->buffer, d->buffer + sizeof d->buffer);
    d->mgr.next_output_byte = d->buffer;
    d->mgr.free_in_buffer = sizeof d->buffer;
    return TRUE;
}
void term_destination(j_compress_ptr ci) {
    auto* d = reinterpret_cast<VectorDest*>(ci->dest);
    d->out->insert(d->out->end(), d->buffer,
                   d->buffer + (sizeof d->buffer - d->mgr.free_in_buffer));
}

// One tile's texels, top row first, as 8 rows of RGB.
using TileRgb = std::uint8_t[kTrecTileSide][kTrecTileSide * 3];

// The encoder's settings, the same for every tile: 8x8 RGB in, YCbCr 4:4:4 (one MCU of three
// 8x8 blocks), the IJG tables scaled to `quality` (forced to baseline, 8-bit entries), the
// standard Huffman tables (one set for every tile, so they can be written once), islow DCT, no
// JFIF marker (the tile is never a file).
bool setup(jpeg_compress_struct* ci, JpegError* err, VectorDest* dest, int quality, bool* created) {
    if (setjmp(err->jump)) return false;
    ci->err = jpeg_errors_to(*err, false);
    jpeg_create_compress(ci);
    *created = true;
    dest->mgr.init_destination = init_destination;
    dest->mgr.empty_output_buffer = empty_output_buffer;
    dest->mgr.term_destination = term_destination;
    ci->dest = &dest->mgr;
    ci->image_width = kTrecTileSide;
    ci->image_height = kTrecTileSide;
    ci->input_components = 3;
    ci->in_color_space = JCS_RGB;
    jpeg_set_defaults(ci);
    jpeg_set_quality(ci, quality, TRUE);
    for (int c = 0; c < ci->num_components; ++c) {
        ci->comp_info[c].h_samp_factor = 1;
        ci->comp_info[c].v_samp_factor = 1;
    }
    ci->dct_method = JDCT_ISLOW;
    ci->optimize_coding = FALSE;
    ci->write_JFIF_header = FALSE;
    jpeg_write_tables(ci);  // marks the tables sent: the tiles that follow leave them out
    return true;
}

bool write_tile(jpeg_compress_struct* ci, JpegError* err, TileRgb* rgb) {
    if (setjmp(err->jump)) return false;
    jpeg_start_compress(ci, FALSE);
    for (int y = 0; y < kTrecTileSide; ++y) {
        JSAMPROW row = (*rgb)[y];
        jpeg_write_scanlines(ci, &row, 1);
    }
    jpeg_finish_compress(ci);
    return true;
}

// Where the entropy-coded data of an abbreviated datastream starts: after the SOS segment.
std::size_t after_sos(const std::vector<std::uint8_t>& j) {
    for (std::size_t i = 0; i + 3 < j.size(); ++i)
        if (j[i] == 0xFF && j[i + 1] == 0xDA)  // SOS
            return i + 2 + (static_cast<std::size_t>(j[i + 2]) << 8 | j[i + 3]);
    return j.size();
}

}  // namespace

std::shared_ptr<const Texture> encode_trec(const Texture& source, int quality) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot encode as trec: {}", source.name(), why));
    };
    if (quality < kMinTrecQuality || quality > kMaxTrecQuality)
        throw fail(
            fmt::format("quality {} is outside {}..{}", quality, kMinTrecQuality, kMaxTrecQuality));
    for (int l = 0; l < source.levels(); ++l)
        for (int y = 0; y < source.level_height(l); ++y)
            for (int x = 0; x < source.level_width(l); ++x)
                if ((source.texel(l, x, y) >> 24) != 255)
                    throw fail(
                        fmt::format("texel ({}, {}) of level {} has alpha {}; trec stores no alpha "
                                    "(use bc3 or bc7)",
                                    x, y, l, source.texel(l, x, y) >> 24));

    std::shared_ptr<Texture::Storage> s = allocate_storage(source.width(), source.height(), false);
    s->format = TextureFormat::TREC;
    s->trec.quality = quality;
    std::size_t tiles = 0;
    for (int l = 0; l < s->levels; ++l) {
        s->trec.first_tile[l] = tiles;
        tiles += static_cast<std::size_t>(trec_tiles_x(s->level[l])) * trec_tiles_y(s->level[l]);
    }
    s->trec.offset.reserve(tiles + 1);
    s->trec.offset.push_back(0);

    jpeg_compress_struct ci{};
    JpegError err{};
    VectorDest dest{};
    std::vector<std::uint8_t> stream;
    dest.out = &stream;
    bool created = false;
    struct Destroy {
        jpeg_compress_struct& ci;
        bool& created;
        ~Destroy() {
            if (created) jpeg_destroy_compress(&ci);
        }
    } destroy{ci, created};
    if (!setup(&ci, &err, &dest, quality, &created)) throw fail(err.message);
    s->trec.tables = stream;

    for (int l = 0; l < s->levels; ++l) {
        const Texture::Storage::Level& lv = s->level[l];
        for (int ty = 0; ty < trec_tiles_y(lv); ++ty)
            for (int tx = 0; tx < trec_tiles_x(lv); ++tx) {
                // Texels past the level's edge repeat its last column and row: never sampled,
                // and no step for the DCT to spend bits on.
                TileRgb rgb;
                for (int r = 0; r < kTrecTileSide; ++r)
                    for (int c = 0; c < kTrecTileSide; ++c) {
                        const int x = std::min(tx * kTrecTileSide + c, lv.width - 1);
                        const int yf = std::min(ty * kTrecTileSide + r, lv.height - 1);
                        const std::uint32_t t = source.texel(l, x, lv.height - 1 - yf);
                        for (int k = 0; k < 3; ++k)
                            rgb[r][3 * c + k] = static_cast<std::uint8_t>(t >> (8 * k));
                    }
                if (!write_tile(&ci, &err, &rgb)) throw fail(err.message);
                const std::size_t start = after_sos(stream);
                // The stream ends with EOI, which the decoder's source supplies again.
                if (stream.size() < start + 2) throw fail("libjpeg wrote no scan data");
                if (s->trec.header.empty())
                    s->trec.header.assign(stream.begin(), stream.begin() + start);
                else if (!std::equal(s->trec.header.begin(), s->trec.header.end(), stream.begin(),
                                     stream.begin() + start))
                    throw fail("libjpeg wrote tiles with different headers");
                s->blocks.insert(s->blocks.end(), stream.begin() + start, stream.end() - 2);
                // Offsets are 32-bit: 4 GiB of scan data, far past what the largest texture
                // (16384^2, about 5.6 million tiles of some 10-300 bytes) needs.
                if (s->blocks.size() > UINT32_MAX) throw fail("more than 4 GiB of tiles");
                s->trec.offset.push_back(static_cast<std::uint32_t>(s->blocks.size()));
            }
    }
    return std::make_shared<const Texture>(source.name(), source.width(), source.height(),
                                           std::move(s));
}

}  // namespace tessera
