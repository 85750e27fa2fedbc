// TREC encoding at load time (section 1.2.2, Talisman's texture compression): an RGBA8 texture's
// mip chain -> 8x8-texel tiles of baseline JPEG by libjpeg-turbo, the tables once per texture
// (docs/textures.md, Compressed textures: TREC).
#pragma once

#include <memory>

#include "tessera/texture.h"

namespace tessera {

// Every level of `source` as TREC tiles at libjpeg quality `quality` (1..100). Throws
// tessera::Error naming the texture when a texel's alpha is below 255 (TREC stores RGB only) or
// the quality is out of range.
std::shared_ptr<const Texture> encode_trec(const Texture& source, int quality);

}  // namespace tessera
