// Compressed textures at load time (docs/textures.md, Compressed textures): an RGBA8 texture's
// mip chain -> BC1 or BC3 blocks by libsquish (cluster fit), BC7 blocks by bc7_encode; and a
// texture from the blocks a .dds file holds, the chain completed where the file stops short.
#include <fmt/format.h>
#include <squish.h>

#include <algorithm>
#include <utility>

#include "raster/texture_block.h"
#include "raster/texture_storage.h"
#include "scene/bc7_encode.h"
#include "scene/trec_encode.h"
#include "tessera/error.h"
#include "tessera/texture.h"

namespace tessera {
namespace {

int block_bytes(TextureFormat f) { return f == TextureFormat::BC1 ? 8 : 16; }

std::shared_ptr<Texture::Storage> compressed_storage(int width, int height, TextureFormat f) {
    std::shared_ptr<Texture::Storage> s = allocate_storage(width, height, false);
    s->format = f;
    s->block_bytes = block_bytes(f);
    const Texture::Storage::Level& last = s->level[s->levels - 1];
    s->blocks.resize((last.first_tile + 1) * static_cast<std::size_t>(s->block_bytes));
    return s;
}

std::size_t level_blocks(const Texture::Storage::Level& lv) {
    return static_cast<std::size_t>(lv.tiles_x) * ((lv.height + kTileMask) >> kTileShift);
}

// Level l of `source` into level l of `s`, block by block from the top row of blocks. Texels
// past the level's edge are left out of the fit (the mask), never sampled.
void encode_level(const Texture& source, int l, Texture::Storage& s) {
    const Texture::Storage::Level& lv = s.level[l];
    const int rows = (lv.height + kTileMask) >> kTileShift;
    std::uint8_t* out = s.blocks.data() + lv.first_tile * static_cast<std::size_t>(s.block_bytes);
    for (int by = 0; by < rows; ++by)
        for (int bx = 0; bx < lv.tiles_x; ++bx, out += s.block_bytes) {
            std::uint32_t texel[16];
            std::uint8_t rgba[64];
            std::uint32_t mask = 0;
            for (int i = 0; i < 16; ++i) {
                const int x = bx * kTileSide + (i & kTileMask);
                const int yf = by * kTileSide + (i >> kTileShift);  // from the top
                if (x < lv.width && yf < lv.height) mask |= 1u << i;
                texel[i] = source.texel(l, std::min(x, lv.width - 1),
                                        lv.height - 1 - std::min(yf, lv.height - 1));
                for (int k = 0; k < 4; ++k)
                    rgba[4 * i + k] = static_cast<std::uint8_t>(texel[i] >> (8 * k));
            }
            switch (s.format) {
                case TextureFormat::BC1:
                    squish::CompressMasked(rgba, static_cast<int>(mask), out,
                                           squish::kDxt1 | squish::kColourClusterFit);
                    break;
                case TextureFormat::BC3:
                    squish::CompressMasked(rgba, static_cast<int>(mask), out,
                                           squish::kDxt5 | squish::kColourClusterFit);
                    break;
                default: encode_bc7(texel, mask, out); break;
            }
        }
}

}  // namespace

std::shared_ptr<const Texture> Texture::compress(const std::shared_ptr<const Texture>& source,
                                                 TextureFormat format, int trec_quality) {
    if (format == TextureFormat::RGBA8 || source->format() == format) return source;
    if (format == TextureFormat::TREC) return encode_trec(*source, trec_quality);
    std::shared_ptr<Storage> s = compressed_storage(source->width(), source->height(), format);
    for (int l = 0; l < s->levels; ++l) encode_level(*source, l, *s);
    return std::make_shared<const Texture>(source->name(), source->width(), source->height(),
                                           std::move(s));
}

std::shared_ptr<const Texture> Texture::from_blocks(
    std::string name, TextureFormat format, int width, int height,
    const std::vector<std::vector<std::uint8_t>>& levels) {
    if (format == TextureFormat::RGBA8 || format == TextureFormat::TREC)
        throw Error(fmt::format("{}: from_blocks needs a block format (bc1, bc3 or bc7)", name));
    if (width < 1 || width > kMaxTextureSize || height < 1 || height > kMaxTextureSize)
        throw Error(fmt::format("{}: texture size {}x{} is out of range (1..{} texels a side)",
                                name, width, height, kMaxTextureSize));
    std::shared_ptr<Storage> s = compressed_storage(width, height, format);
    if (levels.empty() || static_cast<int>(levels.size()) > s->levels)
        throw Error(fmt::format("{}: {} mip levels given, expected 1..{} for {}x{}", name,
                                levels.size(), s->levels, width, height));
    const int given = static_cast<int>(levels.size());
    for (int l = 0; l < given; ++l) {
        const Storage::Level& lv = s->level[l];
        const std::size_t bytes = level_blocks(lv) * static_cast<std::size_t>(s->block_bytes);
        if (levels[l].size() != bytes)
            throw Error(fmt::format("{}: mip level {} has {} bytes, expected {} for {}x{} {}", name,
                                    l, levels[l].size(), bytes, lv.width, lv.height,
                                    to_string(format)));
        std::copy(
            levels[l].begin(), levels[l].end(),
            s->blocks.begin() + static_cast<std::ptrdiff_t>(
                                    lv.first_tile * static_cast<std::size_t>(s->block_bytes)));
    }
    if (given < s->levels) {
        // The rest of the chain from the last level given, decoded, as create() filters it.
        const int l = given - 1;
        const Storage::Level& lv = s->level[l];
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(lv.width) * lv.height * 4);
        for (int y = 0; y < lv.height; ++y)
            for (int x = 0; x < lv.width; ++x) {
                const std::uint32_t t = compressed_texel(*s, l, x, y);
                std::uint8_t* p =
                    rgba.data() + (static_cast<std::size_t>(lv.height - 1 - y) * lv.width + x) * 4;
                for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(t >> (8 * k));
            }
        const auto rest = Texture::create(name, lv.width, lv.height, rgba);
        Storage tail = *compressed_storage(lv.width, lv.height, format);
        for (int k = 1; k < tail.levels; ++k) encode_level(*rest, k, tail);
        for (int k = 1; k < tail.levels; ++k) {
            const Storage::Level& from = tail.level[k];
            const Storage::Level& to = s->level[l + k];
            const std::size_t n = level_blocks(from) * static_cast<std::size_t>(s->block_bytes);
            std::copy_n(
                tail.blocks.begin() + static_cast<std::ptrdiff_t>(from.first_tile * s->block_bytes),
                n, s->blocks.begin() + static_cast<std::ptrdiff_t>(to.first_tile * s->block_bytes));
        }
    }
    return std::make_shared<const Texture>(std::move(name), width, height, std::move(s));
}

}  // namespace tessera
