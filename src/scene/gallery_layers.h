// The gallery's image-layer scene (docs/layers.md). Built by gallery_layers.cpp, listed by
// gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene layers_composited(int width, int height);

}  // namespace tessera
