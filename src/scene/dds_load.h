// Display traversal's texture files (section 1.16): a .dds file of BC1, BC3 or BC7 blocks -> a
// compressed Texture (docs/textures.md, Compressed textures). Called by texture_load.cpp when
// the file starts with "DDS ".
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "tessera/texture.h"

namespace tessera {

// Reads the header (legacy DXT1/DXT5 FourCC, or DX10 with DXGI BC1, BC3 or BC7, UNORM or SRGB),
// then each mip level's blocks. Throws tessera::Error "name: what is wrong" for anything else: a
// cube map, volume or array, another format, a size out of range, a file too short for the
// levels it claims (checked before allocating), or more than `max_bytes` (0: no limit).
std::shared_ptr<const Texture> load_dds(const std::string& name, std::FILE* f, std::uint64_t size,
                                        std::uint64_t max_bytes);

}  // namespace tessera
