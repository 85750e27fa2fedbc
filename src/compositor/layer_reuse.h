// Layer reuse (thesis section 1.2.1, Talisman's test; docs/layers.md): a layer's bounding points
// in the frame it was rendered and in the frame now -> the affine warp that best carries the one
// onto the other, and its error, which decides whether the old rendering may stand in warped.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/layers.h"
#include "tessera/scene.h"

namespace tessera {

// The layer's bounding points on screen (pixels, y down): the eight corners of each of its
// objects' object-space bounding boxes, carried by the object's transform and the camera. False
// when a corner lies at or behind the eye's plane, where no warp of the image can follow it.
bool layer_bounding_points(const Scene& scene, std::uint32_t layer,
                           std::vector<glm::dvec2>& points);

struct WarpFit {
    Affine2 warp;        // old screen -> new screen
    double error = 0.0;  // pixels: the largest |warp(old_i) - new_i|; +inf when no fit
};

// The least-squares affine map carrying `from` onto `to` (same length), and its error. Points
// equal bit for bit give the identity exactly and error 0 (content that did not move); fewer
// than three points or points on a line give error +inf, unless they are equal.
WarpFit fit_affine(std::span<const glm::dvec2> from, std::span<const glm::dvec2> to);

// One layer's standing before a frame, for plan_updates.
struct LayerCheck {
    bool unrendered = false;  // no rendering to re-use: rendered whatever the budget
    bool wants = false;       // its update is Always, or its warp error is past its threshold
    int priority = 0;
    double error = 0.0;  // pixels (+inf for Always)
};

// Which layers are rendered this frame: every unrendered one, and of those that want it at most
// `budget` (0: all), highest priority first and, at equal priority, largest error first (then
// the earlier layer).
std::vector<bool> plan_updates(std::span<const LayerCheck> layers, int budget);

// a after b: the map x -> a(b(x)).
Affine2 compose(const Affine2& a, const Affine2& b);

}  // namespace tessera
