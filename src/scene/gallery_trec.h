// The gallery's TREC scene (docs/textures.md, TREC). Built by gallery_trec.cpp, listed by
// gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene trec_textures(int width, int height);

}  // namespace tessera
