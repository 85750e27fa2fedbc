// Gallery scenes for fog and the stencil buffer (docs/fog.md, docs/stencil.md). Built by
// gallery_buffers.cpp, listed by gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene fog_colonnade(int width, int height);
GalleryScene ground_fog(int width, int height);
GalleryScene stencil_mirror(int width, int height);

}  // namespace tessera
