// Texture objects (sections 1.16 and 4.7): an RGBA8 image -> its mip-map chain in tiled storage,
// built once when the texture is made; and the names of the sampling parameters.
// The chain is box filtered in linear light with fractional weights for odd sizes
// (docs/textures.md).
#include "tessera/texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/enum_names.h"
#include "raster/texture_block.h"
#include "raster/texture_storage.h"
#include "tessera/error.h"

namespace tessera {
namespace {

// ---- names ----------------------------------------------------------------------------------

constexpr NameTable<TextureFilter, 4> kFilterNames{{{TextureFilter::Nearest, "nearest"},
                                                    {TextureFilter::Bilinear, "bilinear"},
                                                    {TextureFilter::Trilinear, "trilinear"},
                                                    {TextureFilter::Anisotropic, "anisotropic"}}};
constexpr NameTable<TextureWrap, 3> kWrapNames{{{TextureWrap::Repeat, "repeat"},
                                                {TextureWrap::Clamp, "clamp"},
                                                {TextureWrap::Mirror, "mirror"}}};
constexpr NameTable<TextureMode, 4> kModeNames{{{TextureMode::Off, "off"},
                                                {TextureMode::Replace, "replace"},
                                                {TextureMode::Blend, "blend"},
                                                {TextureMode::Decal, "decal"}}};
constexpr NameTable<LodRule, 2> kLodNames{
    {{LodRule::Pixel, "pixel"}, {LodRule::Primitive, "primitive"}}};
constexpr NameTable<TextureFormat, 5> kFormatNames{{{TextureFormat::RGBA8, "rgba8"},
                                                    {TextureFormat::BC1, "bc1"},
                                                    {TextureFormat::BC3, "bc3"},
                                                    {TextureFormat::BC7, "bc7"},
                                                    {TextureFormat::TREC, "trec"}}};

// ---- sRGB -----------------------------------------------------------------------------------

// The exact sRGB transfer function (IEC 61966-2-1), in double.
double srgb_decode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Linear light of each 8-bit sRGB value.
const std::array<float, 256>& decode_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgb_decode(i / 255.0));
        return t;
    }();
    return table;
}

// threshold[k] = the linear value where the rounded encoding steps from k to k + 1, the decoding
// of (k + 0.5) / 255. Encoding is then a search: exactly round(255 * encode(linear)), without a
// pow per texel.
const std::array<float, 255>& encode_thresholds() {
    static const std::array<float, 255> table = [] {
        std::array<float, 255> t{};
        for (int k = 0; k < 255; ++k) t[k] = static_cast<float>(srgb_decode((k + 0.5) / 255.0));
        return t;
    }();
    return table;
}

// The encoding by search: the number of thresholds at or below `linear`.
std::uint32_t encode_by_search(float linear) {
    const auto& t = encode_thresholds();
    return static_cast<std::uint32_t>(std::upper_bound(t.begin(), t.end(), linear) - t.begin());
}

// A start for the search, per 1/4096 of linear light: the sRGB curve rises at most 0.8 steps of
// 1/255 over such a cell (its steepest slope is 12.92 at 0), so one or two steps finish it.
constexpr int kEncodeCells = 4096;
const std::array<std::uint8_t, kEncodeCells + 1>& encode_starts() {
    static const std::array<std::uint8_t, kEncodeCells + 1> table = [] {
        std::array<std::uint8_t, kEncodeCells + 1> t{};
        for (int k = 0; k <= kEncodeCells; ++k)
            t[k] = static_cast<std::uint8_t>(
                encode_by_search(static_cast<float>(k) / static_cast<float>(kEncodeCells)));
        return t;
    }();
    return table;
}

// round(255 * sRGB(linear)), exactly as the search gives it.
std::uint32_t encode_srgb(float linear) {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    const auto& t = encode_thresholds();
    std::uint32_t b = encode_starts()[static_cast<int>(linear * kEncodeCells)];
    while (b < 255 && t[b] <= linear) ++b;
    return b;
}

std::uint32_t encode_alpha(float a) {  // a in byte units
    return static_cast<std::uint32_t>(std::clamp(a + 0.5f, 0.0f, 255.0f));
}

// ---- the box filter ------------------------------------------------------------------------

// Fractional box weights from n source texels to m destination texels along one axis: texel i
// covers source [i n/m, (i + 1) n/m), each source texel weighted by its overlap, weights summing
// to 1. In units of 1/m of a source texel, i covers [i n, (i + 1) n) and source k covers
// [k m, (k + 1) m): integers, so the overlaps are exact.
struct BoxTaps {
    std::vector<int> first;   // first source texel of destination i
    std::vector<int> offset;  // index of its first weight in `weight`; offset[m] = end
    std::vector<float> weight;

    BoxTaps(int n, int m) : first(m), offset(m + 1) {
        for (int i = 0; i < m; ++i) {
            const std::int64_t lo = static_cast<std::int64_t>(i) * n, hi = lo + n;
            first[i] = static_cast<int>(lo / m);
            offset[i] = static_cast<int>(weight.size());
            for (std::int64_t k = lo / m; k * m < hi; ++k) {
                const std::int64_t overlap =
                    std::min<std::int64_t>(hi, (k + 1) * m) - std::max<std::int64_t>(lo, k * m);
                weight.push_back(static_cast<float>(static_cast<double>(overlap) / n));
            }
        }
        offset[m] = static_cast<int>(weight.size());
    }
    int count(int i) const { return offset[i + 1] - offset[i]; }
};

// A level's texels in linear light, 4 floats a texel: RGB linear in [0, 1], alpha in byte units
// (averaged linearly, never gamma decoded). Row y = 0 is the bottom.
struct LinearLevel {
    int width = 0, height = 0;
    std::vector<float> texels;
    const float* row(int y) const {
        return texels.data() + static_cast<std::size_t>(y) * width * 4;
    }
};

// Level 0 is read from the caller's bytes one row at a time, so a large texture never has a
// full-size float copy.
struct ByteSource {
    const std::vector<std::uint8_t>& rgba;
    int width, height;
    std::vector<float> buffer;
    const float* row(int y) {
        const auto& dec = decode_table();
        // Texel row y = 0 is the picture's bottom row, the last row of rgba.
        const std::uint8_t* p = rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
        for (int x = 0; x < 4 * width; x += 4) {
            buffer[x + 0] = dec[p[x + 0]];
            buffer[x + 1] = dec[p[x + 1]];
            buffer[x + 2] = dec[p[x + 2]];
            buffer[x + 3] = static_cast<float>(p[x + 3]);
        }
        return buffer.data();
    }
};

struct FloatSource {
    const LinearLevel& level;
    const float* row(int y) { return level.row(y); }
};

// Filters a source of w x h texels down to `out` (its size already set): separable, each
// destination row the weighted sum of the horizontally filtered source rows it covers.
template <typename Source>
void downsample(Source& src, int w, int h, LinearLevel& out) {
    const int dw = out.width, dh = out.height;
    const BoxTaps tx(w, dw), ty(h, dh);
    std::vector<float> filtered(static_cast<std::size_t>(dw) * 4);
    out.texels.assign(static_cast<std::size_t>(dw) * dh * 4, 0.0f);
    for (int j = 0; j < dh; ++j) {
        float* dst = out.texels.data() + static_cast<std::size_t>(j) * dw * 4;
        for (int t = 0; t < ty.count(j); ++t) {
            const float* s = src.row(ty.first[j] + t);
            for (int i = 0; i < dw; ++i) {
                const float* wgt = tx.weight.data() + tx.offset[i];
                const float* p = s + static_cast<std::size_t>(tx.first[i]) * 4;
                float acc[4] = {0, 0, 0, 0};
                for (int k = 0; k < tx.count(i); ++k, p += 4)
                    for (int c = 0; c < 4; ++c) acc[c] += wgt[k] * p[c];
                for (int c = 0; c < 4; ++c) filtered[i * 4 + c] = acc[c];
            }
            const float wy = ty.weight[ty.offset[j] + t];
            for (int i = 0; i < 4 * dw; ++i) dst[i] += wy * filtered[i];
        }
    }
}

void store_level(Texture::Storage& s, int l, const LinearLevel& lin) {
    for (int y = 0; y < lin.height; ++y) {
        const float* p = lin.row(y);
        for (int x = 0; x < lin.width; ++x, p += 4)
            s.at(l, x, y) = encode_srgb(p[0]) | encode_srgb(p[1]) << 8 | encode_srgb(p[2]) << 16 |
                            encode_alpha(p[3]) << 24;
    }
}

}  // namespace

std::shared_ptr<Texture::Storage> allocate_storage(int width, int height, bool with_tiles) {
    auto s = std::make_shared<Texture::Storage>();
    std::size_t tiles = 0;
    int w = width, h = height;
    for (int l = 0;; ++l) {
        Texture::Storage::Level& lv = s->level[l];
        lv.width = w;
        lv.height = h;
        lv.fwidth = static_cast<float>(w);
        lv.fheight = static_cast<float>(h);
        lv.tiles_x = (w + kTileMask) >> kTileShift;
        lv.first_tile = tiles;
        tiles += static_cast<std::size_t>(lv.tiles_x) * ((h + kTileMask) >> kTileShift);
        s->levels = l + 1;
        if (w == 1 && h == 1) break;
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
    }
    if (with_tiles) s->tiles.resize(tiles);  // value-initialised: padding texels are zero
    for (int l = 0; l < 16; ++l) {
        const Texture::Storage::Level& lv = s->level[std::min(l, s->levels - 1)];
        s->tables.width[l] = lv.width;
        s->tables.height[l] = lv.height;
        s->tables.tiles_x[l] = lv.tiles_x;
        s->tables.first_texel[l] = static_cast<std::int32_t>(lv.first_tile * kTileSide * kTileSide);
        s->tables.fwidth[l] = lv.fwidth;
        s->tables.fheight[l] = lv.fheight;
    }
    return s;
}

std::string_view to_string(TextureFilter f) { return name_of(kFilterNames, f); }
std::string_view to_string(TextureWrap w) { return name_of(kWrapNames, w); }
std::string_view to_string(TextureMode m) { return name_of(kModeNames, m); }
std::string_view to_string(LodRule r) { return name_of(kLodNames, r); }
std::optional<TextureFilter> parse_texture_filter(std::string_view s) {
    return value_of(kFilterNames, s);
}
std::optional<TextureWrap> parse_texture_wrap(std::string_view s) {
    return value_of(kWrapNames, s);
}
std::optional<TextureMode> parse_texture_mode(std::string_view s) {
    return value_of(kModeNames, s);
}
std::optional<LodRule> parse_lod_rule(std::string_view s) { return value_of(kLodNames, s); }
std::string_view to_string(TextureFormat f) { return name_of(kFormatNames, f); }
std::optional<TextureFormat> parse_texture_format(std::string_view s) {
    return value_of(kFormatNames, s);
}

std::shared_ptr<const Texture> Texture::create(std::string name, int width, int height,
                                               const std::vector<std::uint8_t>& rgba) {
    if (width < 1 || width > kMaxTextureSize || height < 1 || height > kMaxTextureSize)
        throw Error(fmt::format("{}: texture size {}x{} is out of range (1..{} texels a side)",
                                name, width, height, kMaxTextureSize));
    const std::size_t expected = static_cast<std::size_t>(width) * height * 4;
    if (rgba.size() != expected)
        throw Error(fmt::format("{}: texel data has {} bytes, expected {} for {}x{} RGBA8", name,
                                rgba.size(), expected, width, height));

    std::shared_ptr<Storage> s = allocate_storage(width, height);
    // Level 0 as given, flipped so that row y = 0 is the bottom (v = 0).
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* p = rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
        for (int x = 0; x < width; ++x, p += 4)
            s->at(0, x, y) =
                static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
    }
    // Each further level from the one before in float linear light, never from its 8-bit
    // rounding, so rounding errors do not accumulate down the chain.
    LinearLevel prev, cur;
    for (int l = 1; l < s->levels; ++l) {
        cur.width = s->level[l].width;
        cur.height = s->level[l].height;
        if (l == 1) {
            ByteSource src{rgba, width, height,
                           std::vector<float>(static_cast<std::size_t>(width) * 4)};
            downsample(src, width, height, cur);
        } else {
            FloatSource src{prev};
            downsample(src, prev.width, prev.height, cur);
        }
        store_level(*s, l, cur);
        std::swap(prev, cur);
    }
    return std::make_shared<const Texture>(std::move(name), width, height, std::move(s));
}

Texture::Texture(std::string name, int width, int height, std::shared_ptr<const Storage> storage)
    : name_(std::move(name)), width_(width), height_(height), storage_(std::move(storage)) {}

int Texture::levels() const { return storage_->levels; }
TextureFormat Texture::format() const { return storage_->format; }

int Texture::level_width(int level) const {
    if (level < 0 || level >= storage_->levels)
        throw std::out_of_range(fmt::format("{}: no mip level {}", name_, level));
    return storage_->level[level].width;
}

int Texture::level_height(int level) const {
    if (level < 0 || level >= storage_->levels)
        throw std::out_of_range(fmt::format("{}: no mip level {}", name_, level));
    return storage_->level[level].height;
}

std::uint32_t Texture::texel(int level, int x, int y) const {
    if (x < 0 || x >= level_width(level) || y < 0 || y >= level_height(level))
        throw std::out_of_range(
            fmt::format("{}: texel ({}, {}) is outside mip level {}", name_, x, y, level));
    if (storage_->format != TextureFormat::RGBA8) return compressed_texel(*storage_, level, x, y);
    return storage_->fetch(level, x, y);
}

}  // namespace tessera
