// tessera compare: one scene drawn by each raster organisation (tessera, Heresy, Talisman,
// Tayra), their memory, traffic, work and modelled parallel speed-up side by side, written as
// compare.json and a self-contained index.html (docs/three-machines.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "tessera/scene.h"
#include "tessera/stats.h"

namespace tessera::cli {

struct CompareArgs {
    std::string input;   // a scene, or "gallery" for every gallery scene
    std::string output;  // folder
    Overrides overrides;
};

int compare(const CompareArgs&);

// The organisation's figures of one frame: its own counts, unit memory by formula and as
// allocated, traffic, and the throughput model for N = 1..64 (also in tessera report).
nlohmann::ordered_json organisation_json(const Stats& st, const Scene& s);

}  // namespace tessera::cli
