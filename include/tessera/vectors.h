// Test vectors of the golden model (docs/fixed-point.md): per chunk and per raster stage, every
// call's inputs and outputs in hexadecimal, for an HDL test bench to replay; and their check
// through tessera's own stages, so that an RTL simulation's dump can be compared line by line.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "tessera/scene.h"

namespace tessera {

// Renders `scene` with fixed arithmetic and writes `dir`/params.txt and, for each chunk asked for
// (grid column, row; none: every chunk with a primitive), `dir`/chunk_X_Y/<stage>.txt. Returns the
// chunk folders written. Throws tessera::Error naming the chunk or path that is wrong.
int write_vectors(const Scene& scene, const std::string& dir,
                  const std::vector<std::array<int, 2>>& chunks);

struct VectorCheck {
    std::size_t lines = 0;  // stage lines replayed
    std::string mismatch;   // empty when every output matched; else "file:line: what differs"
};

// Replays every line of every stage file under `dir` through its stage. Throws tessera::Error
// for a folder or line that is not a vector file (not for a mismatch: that is the result).
VectorCheck check_vectors(const std::string& dir);

}  // namespace tessera
