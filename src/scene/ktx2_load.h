// Display traversal's texture files (section 1.16): a KTX 2.0 file (Khronos) of RGBA8, BC1, BC3
// or BC7 texels, 2D or a cube map, with its mip levels -> one Texture per face (docs/textures.md,
// KTX 2.0). Called by texture_load.cpp when the file starts with KTX 2.0's identifier.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tessera/texture.h"

namespace tessera {

// KTX 2.0's twelve identifier bytes: "«KTX 20»\r\n\x1A\n".
inline constexpr std::uint8_t kKtx2Identifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                     0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

// Reads the identifier, header, index and level index, checks every offset and length against
// the file's `size` before reading or allocating, then the levels: faces 1 (a 2D texture) or 6
// (a cube map: +x, -x, +y, -y, +z, -z, each as the file stores it, top row first). Throws
// tessera::Error "name: cannot read KTX2: what is wrong" for anything else: supercompression
// (BasisLZ, Zstandard, ZLIB), a vkFormat other than R8G8B8A8_UNORM/SRGB and BC1/BC3/BC7
// UNORM/SRGB (Basis Universal files have vkFormat 0), arrays, 3D or 1D textures, a size out of
// range, more levels than the chain has, a level whose length is not its faces' size, a region
// past the end of the file, or more than `max_bytes` (0: no limit).
std::vector<std::shared_ptr<const Texture>> load_ktx2(const std::string& name, std::FILE* f,
                                                      std::uint64_t size, std::uint64_t max_bytes);

}  // namespace tessera
