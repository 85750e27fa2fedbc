// Gallery scenes for shading: the lighting models side by side, and the highlight that Gouraud
// shading misses (section 1.15.1). Built by gallery_shading.cpp, listed by gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene lighting_models(int width, int height);
GalleryScene highlight_gouraud_phong(int width, int height);

}  // namespace tessera
