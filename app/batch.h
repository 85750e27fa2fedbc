// tessera batch MANIFEST.jsonl: the jobs of a batch manifest (tessera/batch.h, docs/batch.md),
// each rendered with its seed's randomization and written with a label file of what was drawn,
// skipping jobs already written.
#pragma once

#include <optional>
#include <string>

namespace tessera::cli {

struct BatchArgs {
    std::string manifest;
    std::optional<std::string> shard;  // --shard I/N: every N-th job from the I-th
    std::optional<int> threads;
};

int batch(const BatchArgs&);

}  // namespace tessera::cli
