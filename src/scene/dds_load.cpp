// .dds files (Microsoft's DirectDraw Surface container, as DirectXTex writes it): the 128-byte
// header, the optional 20-byte DX10 header, then the levels' blocks, level 0 first, each in rows
// of blocks from the top of the picture. Untrusted input: every size is checked before use.
#include "scene/dds_load.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "tessera/error.h"

namespace tessera {
namespace {

std::uint32_t u32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

constexpr std::uint32_t kMipMapCountFlag = 0x20000;  // DDSD_MIPMAPCOUNT
constexpr std::uint32_t kCubeMapFlag = 0x200;        // DDSCAPS2_CUBEMAP
constexpr std::uint32_t kVolumeFlag = 0x200000;      // DDSCAPS2_VOLUME
constexpr std::uint32_t kFourCCFlag = 0x4;           // DDPF_FOURCC

bool read_exact(std::FILE* f, std::uint8_t* p, std::size_t n) {
    return std::fread(p, 1, n, f) == n;
}

}  // namespace

std::shared_ptr<const Texture> load_dds(const std::string& name, std::FILE* f, std::uint64_t size,
                                        std::uint64_t max_bytes) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot read DDS: {}", name, why));
    };
    std::uint8_t h[128];
    if (!read_exact(f, h, sizeof h)) throw fail("the header is truncated");
    if (u32(h + 4) != 124 || u32(h + 76) != 32) throw fail("the header sizes are not 124 and 32");
    const std::uint32_t flags = u32(h + 8);
    const std::uint32_t height = u32(h + 12), width = u32(h + 16);
    const std::uint32_t caps2 = u32(h + 112);
    if (caps2 & kCubeMapFlag) throw fail("cube maps are not supported");
    if (caps2 & kVolumeFlag) throw fail("volume textures are not supported");
    if (!(u32(h + 80) & kFourCCFlag)) throw fail("uncompressed DDS files are not supported");
    std::uint64_t offset = sizeof h;
    TextureFormat format;
    const char* fourcc = reinterpret_cast<const char*>(h + 84);
    if (std::memcmp(fourcc, "DXT1", 4) == 0) {
        format = TextureFormat::BC1;
    } else if (std::memcmp(fourcc, "DXT5", 4) == 0) {
        format = TextureFormat::BC3;
    } else if (std::memcmp(fourcc, "DX10", 4) == 0) {
        std::uint8_t x[20];
        if (!read_exact(f, x, sizeof x)) throw fail("the DX10 header is truncated");
        offset += sizeof x;
        const std::uint32_t dxgi = u32(x), dimension = u32(x + 4), array = u32(x + 12);
        if (dimension != 3) throw fail("only 2D textures are supported");
        if (array > 1 || (u32(x + 8) & 0x4))
            throw fail("texture arrays and cube maps are not supported");
        switch (dxgi) {
            case 71:  // DXGI_FORMAT_BC1_UNORM; colours are taken as stored, sRGB or not
            case 72: format = TextureFormat::BC1; break;
            case 77:
            case 78: format = TextureFormat::BC3; break;
            case 98:
            case 99: format = TextureFormat::BC7; break;
            default: throw fail(fmt::format("DXGI format {} is not BC1, BC3 or BC7", dxgi));
        }
    } else {
        throw fail("FourCC is not DXT1, DXT5 or DX10");
    }
    if (width < 1 || width > static_cast<std::uint32_t>(kMaxTextureSize) || height < 1 ||
        height > static_cast<std::uint32_t>(kMaxTextureSize))
        throw fail(fmt::format("size {}x{} is out of range (1..{} texels a side)", width, height,
                               kMaxTextureSize));
    int chain = 1;
    for (std::uint32_t w = width, hh = height; w > 1 || hh > 1; ++chain) {
        w = w > 1 ? w / 2 : 1;
        hh = hh > 1 ? hh / 2 : 1;
    }
    const std::uint32_t count = (flags & kMipMapCountFlag) ? u32(h + 28) : 1;
    const int levels = count == 0 ? 1 : static_cast<int>(count);
    if (count > static_cast<std::uint32_t>(chain))
        throw fail(fmt::format("{} mip levels for {}x{}, at most {}", count, width, height, chain));
    const std::uint64_t block = format == TextureFormat::BC1 ? 8 : 16;
    std::uint64_t total = 0;
    std::vector<std::uint64_t> bytes(static_cast<std::size_t>(levels));
    for (int l = 0; l < levels; ++l) {
        const std::uint64_t w = std::max<std::uint64_t>(1, width >> l);
        const std::uint64_t hh = std::max<std::uint64_t>(1, height >> l);
        bytes[l] = ((w + 3) / 4) * ((hh + 3) / 4) * block;
        total += bytes[l];
    }
    if (offset + total > size)
        throw fail(fmt::format("the file has {} bytes, its {} levels need {}", size, levels,
                               offset + total));
    // The blocks, and the chain's decoded float copy when levels are missing (16 bytes a texel
    // of the last level given), must fit the budget.
    std::uint64_t peak = total * 2;  // the levels read, and the texture's copy of them
    if (levels < chain)
        peak += std::uint64_t{std::max(1u, width >> (levels - 1))} *
                std::max(1u, height >> (levels - 1)) * 16;
    if (max_bytes && peak > max_bytes)
        throw fail(fmt::format("{} bytes needed, over the memory limit of {}", peak, max_bytes));
    std::vector<std::vector<std::uint8_t>> data(static_cast<std::size_t>(levels));
    for (int l = 0; l < levels; ++l) {
        data[l].resize(bytes[l]);
        if (!read_exact(f, data[l].data(), data[l].size())) throw fail("the blocks are truncated");
    }
    return Texture::from_blocks(name, format, static_cast<int>(width), static_cast<int>(height),
                                data);
}

}  // namespace tessera
