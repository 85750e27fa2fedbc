// Scene files: the "options" key (docs/scene-format.md, "Options"), read onto existing options so
// that a batch manifest's options override a scene's key by key (tessera/batch.h).
#pragma once

#include "scene/json_read.h"
#include "tessera/options.h"

namespace tessera {

// Sets the options `v` gives, leaving the others; throws tessera::Error naming the key.
void read_options(const scene_json::Value& v, Options& o);

}  // namespace tessera
