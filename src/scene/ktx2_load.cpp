// KTX 2.0 files (Khronos KTX 2.0 specification): the identifier, the 68-byte header and index,
// the level index, then the levels wherever the index puts them, each level's faces one after
// the other. Untrusted input: every offset and length is checked against the file's size, with
// no arithmetic that can wrap, before anything is read or allocated.
#include "scene/ktx2_load.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "raster/texture_storage.h"
#include "tessera/error.h"

namespace tessera {
namespace {

std::uint32_t u32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t u64(const std::uint8_t* p) {
    return static_cast<std::uint64_t>(u32(p)) | static_cast<std::uint64_t>(u32(p + 4)) << 32;
}

constexpr std::uint64_t kHeaderBytes = 80;  // identifier 12, header 36, index 32
constexpr std::uint64_t kLevelEntryBytes = 24;

// The vkFormat values (Vulkan's VkFormat) tessera samples; colours are taken as stored, sRGB or
// not, as for PNG and .dds.
bool texture_format(std::uint32_t vk, TextureFormat& format) {
    switch (vk) {
        case 37:  // VK_FORMAT_R8G8B8A8_UNORM
        case 43:  // VK_FORMAT_R8G8B8A8_SRGB
            format = TextureFormat::RGBA8;
            return true;
        case 131:  // VK_FORMAT_BC1_RGB_UNORM_BLOCK
        case 132:  // VK_FORMAT_BC1_RGB_SRGB_BLOCK
        case 133:  // VK_FORMAT_BC1_RGBA_UNORM_BLOCK
        case 134:  // VK_FORMAT_BC1_RGBA_SRGB_BLOCK
            format = TextureFormat::BC1;
            return true;
        case 137:  // VK_FORMAT_BC3_UNORM_BLOCK
        case 138:  // VK_FORMAT_BC3_SRGB_BLOCK
            format = TextureFormat::BC3;
            return true;
        case 145:  // VK_FORMAT_BC7_UNORM_BLOCK
        case 146:  // VK_FORMAT_BC7_SRGB_BLOCK
            format = TextureFormat::BC7;
            return true;
        default: return false;
    }
}

// Bytes of one face of a w x h level.
std::uint64_t image_bytes(TextureFormat format, std::uint64_t w, std::uint64_t h) {
    if (format == TextureFormat::RGBA8) return w * h * 4;
    return ((w + 3) / 4) * ((h + 3) / 4) * (format == TextureFormat::BC1 ? 8 : 16);
}

// A region [offset, offset + length) lies inside a file of `size` bytes.
bool inside(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
    return offset <= size && length <= size - offset;
}

// An RGBA8 texture whose first `given` levels are the file's (top row first) and whose further
// levels are filtered down from the last given, as Texture::create filters.
std::shared_ptr<const Texture> rgba8_texture(const std::string& name, int width, int height,
                                             const std::vector<std::vector<std::uint8_t>>& levels) {
    const auto base = Texture::create(name, width, height, levels[0]);
    if (levels.size() == 1) return base;
    auto storage = std::make_shared<Texture::Storage>(base->storage());
    for (std::size_t l = 1; l < levels.size(); ++l) {
        const int li = static_cast<int>(l);
        const int w = storage->level[l].width, h = storage->level[l].height;
        for (int row = 0; row < h; ++row)
            for (int x = 0; x < w; ++x) {
                const std::uint8_t* p =
                    &levels[l][(static_cast<std::size_t>(row) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(x)) *
                               4];
                storage->at(li, x, h - 1 - row) = u32(p);
            }
        // The levels past the file's are made from its last one, not from the base's chain.
        if (l + 1 == levels.size() && l + 1 < static_cast<std::size_t>(storage->levels)) {
            const auto rest = Texture::create(name, w, h, levels[l]);
            for (int k = 1; k < rest->levels(); ++k)
                for (int y = 0; y < rest->level_height(k); ++y)
                    for (int x = 0; x < rest->level_width(k); ++x)
                        storage->at(li + k, x, y) = rest->texel(k, x, y);
        }
    }
    return std::make_shared<const Texture>(name, width, height, std::move(storage));
}

}  // namespace

std::vector<std::shared_ptr<const Texture>> load_ktx2(const std::string& name, std::FILE* f,
                                                      std::uint64_t size, std::uint64_t max_bytes) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot read KTX2: {}", name, why));
    };
    std::uint8_t h[kHeaderBytes];
    if (size < kHeaderBytes || std::fread(h, 1, sizeof h, f) != sizeof h)
        throw fail(
            fmt::format("the header is truncated ({} bytes, {} needed)", size, kHeaderBytes));
    if (std::memcmp(h, kKtx2Identifier, sizeof kKtx2Identifier) != 0)
        throw fail("the identifier is not KTX 2.0's");
    const std::uint32_t vk = u32(h + 12), type_size = u32(h + 16);
    const std::uint32_t width = u32(h + 20), height = u32(h + 24), depth = u32(h + 28);
    const std::uint32_t layers = u32(h + 32), faces = u32(h + 36), level_count = u32(h + 40);
    const std::uint32_t scheme = u32(h + 44);
    const std::uint32_t dfd_offset = u32(h + 48), dfd_length = u32(h + 52);
    const std::uint32_t kvd_offset = u32(h + 56), kvd_length = u32(h + 60);
    const std::uint64_t sgd_offset = u64(h + 64), sgd_length = u64(h + 72);
    if (scheme != 0) {
        static constexpr const char* kSchemes[] = {"", "BasisLZ", "Zstandard", "ZLIB"};
        throw fail(fmt::format("supercompression scheme {}{} is not supported", scheme,
                               scheme < 4 ? fmt::format(" ({})", kSchemes[scheme]) : ""));
    }
    TextureFormat format{};
    if (vk == 0)
        throw fail("vkFormat 0 (Basis Universal or another DFD-only format) is not supported");
    if (!texture_format(vk, format))
        throw fail(
            fmt::format("vkFormat {} is not R8G8B8A8_UNORM/SRGB or BC1, BC3, BC7 UNORM/SRGB", vk));
    if (type_size != 1) throw fail(fmt::format("typeSize is {}, 1 for this format", type_size));
    if (height == 0) throw fail("1D textures are not supported");
    if (depth != 0) throw fail("3D textures are not supported");
    if (layers > 1) throw fail(fmt::format("texture arrays ({} layers) are not supported", layers));
    if (faces != 1 && faces != 6) throw fail(fmt::format("faceCount is {}, 1 or 6", faces));
    if (width < 1 || width > static_cast<std::uint32_t>(kMaxTextureSize) ||
        height > static_cast<std::uint32_t>(kMaxTextureSize))
        throw fail(fmt::format("size {}x{} is out of range (1..{} texels a side)", width, height,
                               kMaxTextureSize));
    if (faces == 6 && width != height)
        throw fail(fmt::format("a cube map's faces are square, got {}x{}", width, height));
    std::uint32_t chain = 1;
    for (std::uint32_t w = width, hh = height; w > 1 || hh > 1; ++chain) {
        w = w > 1 ? w / 2 : 1;
        hh = hh > 1 ? hh / 2 : 1;
    }
    if (level_count > chain)
        throw fail(
            fmt::format("{} mip levels for {}x{}, at most {}", level_count, width, height, chain));
    // levelCount 0: one level stored, the rest to be made by the reader.
    const std::uint32_t levels = std::max<std::uint32_t>(1, level_count);
    const std::uint64_t index_end = kHeaderBytes + kLevelEntryBytes * levels;
    if (size < index_end)
        throw fail(
            fmt::format("the level index is truncated ({} bytes, {} needed)", size, index_end));
    if ((dfd_length && !inside(dfd_offset, dfd_length, size)) ||
        (kvd_length && !inside(kvd_offset, kvd_length, size)))
        throw fail("the data format descriptor or key/value data lies past the end of the file");
    if (sgd_length != 0 || sgd_offset != 0)
        throw fail("supercompression global data without supercompression");
    std::vector<std::uint8_t> index(kLevelEntryBytes * levels);
    if (std::fread(index.data(), 1, index.size(), f) != index.size())
        throw fail("the level index is truncated");
    std::uint64_t total = 0;
    for (std::uint32_t l = 0; l < levels; ++l) {
        const std::uint8_t* e = &index[kLevelEntryBytes * l];
        const std::uint64_t offset = u64(e), length = u64(e + 8), uncompressed = u64(e + 16);
        const std::uint64_t w = std::max<std::uint64_t>(1, width >> l);
        const std::uint64_t hh = std::max<std::uint64_t>(1, height >> l);
        const std::uint64_t want = image_bytes(format, w, hh) * faces;
        if (length != want || uncompressed != want)
            throw fail(
                fmt::format("level {} holds {} bytes ({} uncompressed), its {} face(s) of "
                            "{}x{} need {}",
                            l, length, uncompressed, faces, w, hh, want));
        if (offset < index_end || !inside(offset, length, size))
            throw fail(
                fmt::format("level {} at bytes {}..{} lies outside the file's data ({} "
                            "bytes, data from {})",
                            l, offset, offset + length, size, index_end));
        total += length;
    }
    // The levels read, the textures' copies of them, and the decoded float copy of a level when
    // the chain is filtered on (16 bytes a texel).
    const std::uint64_t peak = total * 2 + static_cast<std::uint64_t>(width) * height * 16;
    if (max_bytes && peak > max_bytes)
        throw fail(fmt::format("{} bytes needed, over the memory limit of {}", peak, max_bytes));
    std::vector<std::vector<std::vector<std::uint8_t>>> data(
        faces, std::vector<std::vector<std::uint8_t>>(levels));
    for (std::uint32_t l = 0; l < levels; ++l) {
        const std::uint8_t* e = &index[kLevelEntryBytes * l];
        const std::uint64_t face_bytes = u64(e + 8) / faces;
        if (std::fseek(f, static_cast<long>(u64(e)), SEEK_SET) != 0)
            throw fail(fmt::format("cannot seek to level {}", l));
        for (std::uint32_t k = 0; k < faces; ++k) {
            std::vector<std::uint8_t>& d = data[k][l];
            d.resize(face_bytes);
            if (std::fread(d.data(), 1, d.size(), f) != d.size())
                throw fail(fmt::format("level {} is truncated", l));
        }
    }
    std::vector<std::shared_ptr<const Texture>> out;
    for (std::uint32_t k = 0; k < faces; ++k) {
        const std::string face_name = faces == 1 ? name : fmt::format("{} face {}", name, k);
        const int w = static_cast<int>(width), hh = static_cast<int>(height);
        out.push_back(format == TextureFormat::RGBA8
                          ? rgba8_texture(face_name, w, hh, data[k])
                          : Texture::from_blocks(face_name, format, w, hh, data[k]));
    }
    return out;
}

}  // namespace tessera
