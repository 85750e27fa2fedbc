// PNG encoding in bands on every core: the container by hand (three chunk types), the
// compression by zlib. libpng compresses a whole image on one thread; a render's PNG took three
// times its frame (docs/benchmarks.md, "PNG encoding in bands").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera {

// PNG's colour types for 8- and 16-bit samples of 1, 3 or 4 channels.
inline constexpr int kPngGrey = 0, kPngRgb = 2, kPngRgba = 6;

// The PNG file of `height` rows of `width` pixels, `channels` (1, 3, 4) samples of `bit_depth`
// (8 or 16; 16-bit samples in native order) each, row y at pixels + y * stride (a negative stride
// for an image stored bottom row first). Every row Paeth
// filtered, zlib level 1 with its run-length strategy, in bands of rows compressed independently
// (a band's size fixed by the row's, so the bytes are the same whatever the thread count).
// Throws std::bad_alloc when zlib cannot allocate.
std::vector<std::uint8_t> encode_png(int width, int height, int bit_depth, int channels,
                                     const std::uint8_t* pixels, std::ptrdiff_t stride);

// Rows a band holds for rows of `row_bytes` filtered bytes (the filter byte included).
int png_band_rows(std::size_t row_bytes);

}  // namespace tessera
