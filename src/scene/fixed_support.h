// What the golden model's fixed-point arithmetic supports (docs/fixed-point.md): checked when a
// scene is validated, so that an unsupported feature is one clear error, not a different image.
#pragma once

#include <string>

#include "tessera/scene.h"

namespace tessera {

// Throws tessera::Error "where: options.arithmetic: fixed does not support ..." when the scene
// asks fixed arithmetic for something the golden model does not do; nothing under float.
void validate_fixed_support(const Scene& s, const std::string& where);

}  // namespace tessera
