// The organisations' memory, traffic and throughput figures (model/organisation_model.h).
#include "tessera/organisation_model.h"

#include <algorithm>

#include "raster/types.h"

namespace tessera {

std::uint64_t unit_pixels(Organisation o, int width, int height, int chunk) {
    const auto w = static_cast<std::uint64_t>(width), h = static_cast<std::uint64_t>(height),
               c = static_cast<std::uint64_t>(chunk);
    switch (o) {
        case Organisation::Heresy: return w * std::min(c, h);
        case Organisation::Tayra: return w * h;
        case Organisation::Tessera:
        case Organisation::Talisman: break;
    }
    return c * c;
}

std::uint64_t unit_buffer_bytes(Organisation o, int width, int height, int chunk, int samples) {
    return unit_pixels(o, width, height, chunk) *
           (static_cast<std::uint64_t>(samples) * (sizeof(float) + sizeof(std::uint32_t)) +
            sizeof(glm::vec4));
}

OrganisationTraffic organisation_traffic(Organisation o, const Stats& s, int width, int height) {
    const OrganisationStats& g = s.organisation;
    const auto pixels = static_cast<std::uint64_t>(width) * height;
    OrganisationTraffic t;
    t.primitives = g.visits * sizeof(Primitive);
    t.texels = s.texture_bytes_read;
    switch (o) {
        case Organisation::Tessera:
        case Organisation::Talisman:
            // Binning writes each entry's chunk and ID and the sorted ID; each chunk reads its
            // list (docs/architecture-model.md).
            t.bins = g.visits * (3 * sizeof(std::uint32_t) + sizeof(std::uint32_t));
            t.frame_buffer = pixels * (4 + sizeof(float));
            break;
        case Organisation::Heresy:
            // One 4-byte ID a primitive written into its first band's bucket and read once; the
            // active list is on chip.
            t.bins = g.bucket_entries * 2 * sizeof(std::uint32_t);
            t.frame_buffer = pixels * (4 + sizeof(float));
            break;
        case Organisation::Tayra:
            t.frame_buffer = g.depth_bytes_read + g.depth_bytes_written + g.colour_bytes_written +
                             g.colour_bytes_read;
            break;
    }
    return t;
}

std::uint64_t unit_cycles(const UnitWork& u) {
    return kVisitCost * u.visits + u.rasterized + u.shaded;
}

ParallelFigure parallel_figure(std::span<const UnitWork> work, int n) {
    std::vector<std::uint64_t> busy(static_cast<std::size_t>(n), 0);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < work.size(); ++i) {
        const std::uint64_t c = unit_cycles(work[i]);
        busy[i % busy.size()] += c;
        total += c;
    }
    const std::uint64_t busiest = *std::max_element(busy.begin(), busy.end());
    if (busiest == 0) return {n, 1.0, 1.0, 0};
    return {n, double(total) / double(busiest), double(total) / double(n) / double(busiest),
            busiest};
}

}  // namespace tessera
