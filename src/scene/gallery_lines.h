// Gallery scenes for Tayra's other primitives (docs/lines.md). Built by gallery_lines.cpp,
// listed by gallery().
#pragma once

#include "tessera/loaders.h"

namespace tessera {

GalleryScene wireframe_lines(int width, int height);

}  // namespace tessera
