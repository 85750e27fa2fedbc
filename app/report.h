// tessera report: a scene rendered with the instrumented model's counters, written as
// report.json and a self-contained index.html (docs/architecture-model.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"

namespace tessera::cli {

struct ReportArgs {
    std::string input;
    std::string output;  // folder
    bool sweep = true;   // the chunk-size sweep (8..128)
    Overrides overrides;
};

int report(const ReportArgs&);

// A map beside the image: a PNG of one figure per chunk or per pixel, its name and scale.
struct ReportMap {
    std::string name, title, file;
    double min = 0, max = 0;
    std::string per;  // "chunk" or "pixel"
};

// The page, from the report's JSON, its image's and maps' files in `dir`.
std::string report_html(const nlohmann::ordered_json& report, const std::string& dir,
                        const std::vector<ReportMap>& maps);

// A heat map colour, t in [0, 1] (a perceptually ordered scale, dark blue to yellow).
void heat_colour(double t, unsigned char rgb[3]);

}  // namespace tessera::cli
