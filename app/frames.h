// tessera render --frames A:B [--shard I/N]: the frames of a scene file's animation, each written
// under a name made from the -o pattern, skipping frames already written (docs/frames.md).
#pragma once

#include "commands.h"
#include "outputs.h"

namespace tessera::cli {

// Renders and writes the frames; throws tessera::Error for bad arguments or input.
void render_frames(const RenderArgs& a, const OutputList& outputs);

}  // namespace tessera::cli
