// The gallery's shadow-map scene (docs/shadows.md). Built by gallery_shadows.cpp, listed by
// gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene shadow_courtyard(int width, int height);

}  // namespace tessera
