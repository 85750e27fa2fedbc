// PNG encoding in bands (PNG specification, ISO/IEC 15948): the signature, IHDR, one IDAT a band,
// IEND. The zlib stream is one stream made of independently compressed bands: each band is raw
// deflate ending at a byte boundary (a sync flush; the last band finishes the stream), so that
// the bands can be compressed at once and simply concatenated, with the zlib header before them
// and the Adler-32 of all the filtered bytes (combined from the bands') after. A band starts with
// an empty dictionary; under the run-length strategy a match only ever reaches one pixel back, so
// that costs a few bytes a band.
#include "core/png_encode.h"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <new>
#include <utility>

namespace tessera {
namespace {

constexpr std::size_t kBandBytes = std::size_t{1} << 18;

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

// A chunk whose data is `parts` one after the other.
void chunk(std::vector<std::uint8_t>& out, const char type[4],
           std::initializer_list<std::pair<const std::uint8_t*, std::size_t>> parts) {
    std::size_t size = 0;
    for (const auto& p : parts) size += p.second;
    put32(out, static_cast<std::uint32_t>(size));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    for (const auto& p : parts) out.insert(out.end(), p.first, p.first + p.second);
    put32(out, static_cast<std::uint32_t>(
                   crc32(0, out.data() + start, static_cast<uInt>(out.size() - start))));
}

// Row y as PNG stores it: samples big-endian.
void raw_row(const std::uint8_t* pixels, std::ptrdiff_t stride, int bit_depth, int y,
             std::size_t size, std::uint8_t* out) {
    const std::uint8_t* src = pixels + y * stride;
    if (bit_depth == 8) {
        std::memcpy(out, src, size);
        return;
    }
    for (std::size_t i = 0; i < size; i += 2) {
        std::uint16_t v;
        std::memcpy(&v, src + i, 2);
        out[i] = static_cast<std::uint8_t>(v >> 8);
        out[i + 1] = static_cast<std::uint8_t>(v & 0xff);
    }
}

// The Paeth filter (filter type 4) of `cur` given the row above, `bpp` bytes a pixel.
void paeth(const std::uint8_t* cur, const std::uint8_t* prev, std::size_t size, int bpp,
           std::uint8_t* out) {
    for (std::size_t i = 0; i < size; ++i) {
        const int a = i >= static_cast<std::size_t>(bpp) ? cur[i - bpp] : 0;
        const int b = prev[i];
        const int c = i >= static_cast<std::size_t>(bpp) ? prev[i - bpp] : 0;
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        const int pred = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
        out[i] = static_cast<std::uint8_t>(cur[i] - pred);
    }
}

struct Band {
    std::vector<std::uint8_t> deflated;
    uLong adler = 1;
    std::size_t filtered = 0;  // bytes before compression
};

// A worker's buffers and deflate state, kept between bands and images: fresh ones cost page
// faults and zeroing each time (a band's buffers are past malloc's mmap threshold).
struct Scratch {
    z_stream zs{};
    bool ready = false;
    std::vector<std::uint8_t> filtered, out, cur, prev;
    Scratch() = default;
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    ~Scratch() {
        if (ready) deflateEnd(&zs);
    }
};

// Rows [y0, y1) filtered and compressed; `last` finishes the stream.
Band compress_band(const std::uint8_t* pixels, std::ptrdiff_t stride, int bit_depth, int bpp,
                   std::size_t row_size, int y0, int y1, bool last) {
    thread_local Scratch t;
    if (!t.ready) {
        if (deflateInit2(&t.zs, 1, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) throw std::bad_alloc();
        t.ready = true;
    } else {
        deflateReset(&t.zs);
    }
    const std::size_t size = (row_size + 1) * static_cast<std::size_t>(y1 - y0);
    t.filtered.resize(std::max(t.filtered.size(), size));
    t.cur.resize(row_size);
    t.prev.assign(row_size, 0);
    if (y0 > 0) raw_row(pixels, stride, bit_depth, y0 - 1, row_size, t.prev.data());
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* out = t.filtered.data() + (row_size + 1) * static_cast<std::size_t>(y - y0);
        raw_row(pixels, stride, bit_depth, y, row_size, t.cur.data());
        out[0] = 4;  // Paeth
        paeth(t.cur.data(), t.prev.data(), row_size, bpp, out + 1);
        std::swap(t.cur, t.prev);
    }
    Band band;
    band.filtered = size;
    band.adler = adler32(1, t.filtered.data(), static_cast<uInt>(size));
    t.out.resize(std::max<std::size_t>(t.out.size(), deflateBound(&t.zs, size) + 64));
    z_stream& zs = t.zs;
    zs.next_in = t.filtered.data();
    zs.avail_in = static_cast<uInt>(size);
    std::size_t produced = 0;
    for (;;) {
        zs.next_out = t.out.data() + produced;
        zs.avail_out = static_cast<uInt>(t.out.size() - produced);
        const int r = deflate(&zs, last ? Z_FINISH : Z_SYNC_FLUSH);
        produced = t.out.size() - zs.avail_out;
        if (r == Z_STREAM_END || (!last && r == Z_OK && zs.avail_out != 0)) break;
        if (r != Z_OK && r != Z_BUF_ERROR) throw std::bad_alloc();
        t.out.resize(t.out.size() * 2);
    }
    band.deflated.assign(t.out.begin(), t.out.begin() + static_cast<std::ptrdiff_t>(produced));
    return band;
}

}  // namespace

int png_band_rows(std::size_t row_bytes) {
    return static_cast<int>(std::max<std::size_t>(1, kBandBytes / row_bytes));
}

std::vector<std::uint8_t> encode_png(int width, int height, int bit_depth, int channels,
                                     const std::uint8_t* pixels, std::ptrdiff_t stride) {
    const int bpp = channels * bit_depth / 8;
    const std::size_t row_size = static_cast<std::size_t>(width) * bpp;
    const int rows = png_band_rows(row_size + 1);
    const int bands = (height + rows - 1) / rows;
    std::vector<Band> band(static_cast<std::size_t>(bands));
    tbb::parallel_for(0, bands, [&](int b) {
        const int y0 = b * rows, y1 = std::min(height, y0 + rows);
        band[static_cast<std::size_t>(b)] =
            compress_band(pixels, stride, bit_depth, bpp, row_size, y0, y1, b == bands - 1);
    });

    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<std::uint8_t> ihdr;
    put32(ihdr, static_cast<std::uint32_t>(width));
    put32(ihdr, static_cast<std::uint32_t>(height));
    const int colour_type = channels == 1 ? kPngGrey : channels == 3 ? kPngRgb : kPngRgba;
    for (int v : {bit_depth, colour_type, 0, 0, 0}) ihdr.push_back(static_cast<std::uint8_t>(v));
    chunk(out, "IHDR", {{ihdr.data(), ihdr.size()}});
    std::size_t total = 0;
    for (const Band& d : band) total += d.deflated.size() + 12;
    out.reserve(out.size() + total + 32);
    // Deflate, 32 KiB window, the fastest level: 0x78 0x01 (a multiple of 31).
    const std::uint8_t header[2] = {0x78, 0x01};
    uLong adler = 1;
    for (int b = 0; b < bands; ++b) {
        const Band& d = band[static_cast<std::size_t>(b)];
        adler = adler32_combine(adler, d.adler, static_cast<z_off_t>(d.filtered));
        std::uint8_t trailer[4];
        for (int k = 0; k < 4; ++k) trailer[k] = static_cast<std::uint8_t>(adler >> (24 - 8 * k));
        chunk(out, "IDAT",
              {{header, b == 0 ? 2u : 0u},
               {d.deflated.data(), d.deflated.size()},
               {trailer, b == bands - 1 ? 4u : 0u}});
    }
    chunk(out, "IEND", {});
    return out;
}

}  // namespace tessera
