// The SIMD target the raster half's vector kernels run on. Each kernel is compiled once per
// target Highway supports (SSE4, AVX2, AVX-512 on x86; NEON elsewhere; scalar everywhere) and
// the best one the machine runs is chosen at run time; tests and benchmarks may restrict the
// choice to one target. Every kernel gives the same bits on every target (docs/architecture.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tessera {

// The target the kernels dispatch to now, e.g. "AVX3" (AVX-512), "AVX2", "SSE4", "SCALAR".
std::string simd_target();

// The targets compiled into this build that this machine can run, best first.
std::vector<std::string> simd_targets();

// Restricts dispatch to the named target (one of simd_targets()); "" restores the best one.
// Returns false, changing nothing, for a name that is not in simd_targets(). Not for use while
// a frame renders.
bool use_simd_target(std::string_view name);

}  // namespace tessera
