// The raster stages' own counters summed into the frame's Stats, for every orchestrator that
// drives the stages (raster/chunk.cpp, and the organisations of src/organisation/).
#pragma once

#include "raster/depth_check.h"
#include "raster/shade.h"
#include "raster/texture_sample.h"
#include "tessera/stats.h"

namespace tessera {

inline void add_texture_counters(const SampleCounters& c, Stats& st) {
    st.texels_fetched += c.texels;
    st.texture_bytes_read += (c.texels - c.compressed_texels) * 4 + c.blocks.bytes_read;
    st.texture_blocks_decoded += c.blocks.misses;
    st.texture_block_hits += c.blocks.hits;
    for (int l = 0; l < kMaxMipLevels; ++l) st.mip_level_reads[l] += c.level_reads[l];
}

inline void add_shade_counters(const ShadeCounters& c, Stats& st) {
    st.pixels_shaded += c.shaded;
    st.fragments_shaded += c.fragments_shaded;
    st.pixels_lit_per_pixel += c.lit_per_pixel;
    st.pixels_fast_phong += c.fast_phong;
    st.pixels_fogged += c.fogged;
    st.pixels_reflected += c.reflected;
}

inline void add_depth_counters(const DepthCheckCounters& c, Stats& st) {
    st.pixels_rasterized += c.rasterized;
    st.pixels_depth_passed += c.passed;
}

}  // namespace tessera
