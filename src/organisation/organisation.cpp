// What the organisations share (organisation/organisation.h): the frame's primitives in
// submission order, the refusal of what an organisation cannot draw, and tessera's chunks
// described in the same figures.
#include "organisation/organisation.h"

#include <algorithm>

#include <fmt/format.h>

#include "tessera/error.h"

namespace tessera {

std::vector<std::uint32_t> submission_order(const BinnedFrame& frame) {
    std::vector<std::uint32_t> ids;
    for (const SliceBins& slice : frame.slices)
        for (std::uint32_t id : slice.entry_prim)
            if (ids.empty() || ids.back() != id) ids.push_back(id);
    return ids;
}

std::uint64_t textures_used(std::span<const Primitive> primitives,
                            std::span<const std::uint32_t> ids) {
    std::vector<std::uint32_t> materials;
    for (std::uint32_t id : ids)
        if (primitives[id].textured) materials.push_back(primitives[id].material);
    std::sort(materials.begin(), materials.end());
    return static_cast<std::uint64_t>(std::unique(materials.begin(), materials.end()) -
                                      materials.begin());
}

void require_opaque(std::span<const Primitive> primitives, std::span<const std::uint32_t> ids,
                    Organisation organisation) {
    for (std::uint32_t id : ids)
        if (primitives[id].transparent)
            throw Error(fmt::format(
                "scene: organisation {} draws no transparent primitive (it has no fragment "
                "buffer to sort and blend them): use tessera, talisman or tayra (which blends them "
                "in submission "
                "order)",
                to_string(organisation)));
}

OrganisationStats tessera_organisation(const Stats& frame, const ChunkGrid& grid) {
    OrganisationStats org;
    org.units = static_cast<std::uint64_t>(grid.count());
    org.unit_pixels = static_cast<std::uint64_t>(grid.chunk_size) * grid.chunk_size;
    org.primitives = frame.triangles_binned;
    org.visits = frame.bin_entries;
    for (const ChunkFigures& c : frame.chunk_figures)
        org.unit_work.push_back(
            {c.entries, c.rasterized, c.shaded, 0, c.distinct_lines, c.cache_misses});
    return org;
}

}  // namespace tessera
