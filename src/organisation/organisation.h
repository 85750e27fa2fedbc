// The raster organisations of the thesis's three machines as back ends of tessera's geometry
// half and setup (docs/three-machines.md): each consumes the frame's set-up primitives in its own
// traversal order and buffers, through tessera's own raster stages, and draws the same image.
// Heresy: bands of scan lines, an active list, lazy shading. Talisman: tessera's chunks and
// bins, shading as generated. Tayra: the whole frame in submission order, shading as generated.
#pragma once

#include <cstdint>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "raster/chunk.h"
#include "raster/raster_params.h"
#include "tessera/options.h"
#include "tessera/stats.h"

namespace tessera {

using ThreadStats = tbb::enumerable_thread_specific<Stats>;

// The frame's primitives in submission order: each slice's, from its bins' entries (a primitive's
// entries are consecutive and slices are in order).
std::vector<std::uint32_t> submission_order(const BinnedFrame& frame);

// How many distinct textured materials the primitives `ids` use: the textures a unit that reads
// them needs (chapter 5: "the textures within a particular chunk will tend to be similar").
std::uint64_t textures_used(std::span<const Primitive> primitives,
                            std::span<const std::uint32_t> ids);

// Throws tessera::Error when one of `ids` is transparent: `organisation` has no fragment buffer
// to sort and blend it (Heresy's and Tayra's specifications, thesis 1.18).
void require_opaque(std::span<const Primitive> primitives, std::span<const std::uint32_t> ids,
                    Organisation organisation);

// Each rasterizes the whole frame into `fb`; every worker counts into its copy of `stats`, the
// organisation's own figures go into `org`.
void raster_heresy(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                   ThreadStats& stats, OrganisationStats& org);
void raster_talisman(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                     ThreadStats& stats, OrganisationStats& org);
void raster_tayra(const BinnedFrame& frame, const RasterParams& params, const FrameTarget& fb,
                  ThreadStats& stats, OrganisationStats& org);

// Tessera's own chunks described as an organisation: from the frame's statistics, and with
// counters from its chunk figures.
OrganisationStats tessera_organisation(const Stats& frame, const ChunkGrid& grid);

}  // namespace tessera
