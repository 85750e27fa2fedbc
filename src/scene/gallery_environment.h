// Gallery scene for environment maps (docs/environment-maps.md). Built by
// gallery_environment.cpp, listed by gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene environment_maps(int width, int height);

}  // namespace tessera
