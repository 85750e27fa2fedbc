// The CLI's --outputs: which per-pixel outputs a render writes, and their file names
// (docs/outputs.md): -o out.png gives out.png, out.depth.npy, out.depth.png, out.object_id.npy ...
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer.h"
#include "tessera/scene.h"

namespace tessera::cli {

struct OutputList {
    bool rgb = true;
    RenderOutputs extra;
};

// "rgb,depth,object_id,primitive_id,normal" (any of them, in any order; empty = rgb). Throws
// tessera::Error naming an unknown output.
OutputList parse_outputs(const std::string& list);

// The file names of output `name` ("depth", ...) for the colour image `path`: `path` without a
// final ".png", then ".NAME" and `ext`.
std::string output_path(const std::string& path, const std::string& name, const std::string& ext);

// The files write_outputs writes for these arguments, in the same order.
std::vector<std::string> output_paths(const Scene& scene, const OutputList& list,
                                      const std::string& path);

// Writes every output of `list` from `fb` (rendered from `scene`) under names made from `path`,
// each atomically; returns the paths written, in order.
std::vector<std::string> write_outputs(const FrameBuffer& fb, const Scene& scene,
                                       const OutputList& list, const std::string& path);

}  // namespace tessera::cli
