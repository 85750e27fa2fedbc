// Scene input, image layers (docs/scene-format.md, layers; docs/layers.md): the JSON "layers"
// list and "layer_reuse" object -> the scene's layers and reuse settings. Called by
// scene_loader.cpp, which assigns each object its layer by name (layer_index).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "scene/json_read.h"
#include "tessera/layers.h"
#include "tessera/scene.h"

namespace tessera {

// The layers listed, and a layer "default" (priority 0) after them when none is so named.
// Throws tessera::Error naming the file and JSON path for an unknown key, a name given twice, a
// singular warp or a negative threshold.
std::vector<Layer> read_layers(const scene_json::Value& v);

// After the objects are read: the "default" layer read_layers added is dropped again when no
// object is in it (it is the last layer, so no object's index changes).
void drop_unused_default_layer(std::vector<Layer>& layers, std::span<const Object> objects);

// Fails naming `key` (the "layers" value) when the rest of the scene is what layers cannot be
// combined with: passes, rects, fixed arithmetic, an organisation other than tessera's.
void check_layer_scene(const scene_json::Value& key, const Scene& scene);

LayerReuse read_layer_reuse(const scene_json::Value& v);

// The index of the layer an object's "layer" key names (`key`: that value), or of "default"
// when the object has none (`key` null); fails naming the key for a name not among `layers`.
std::uint32_t layer_index(const std::vector<Layer>& layers, const scene_json::Value* key);

}  // namespace tessera
