// Many frames of one scene: a scene file's "animation" key (docs/scene-format.md, "Animation"):
// how many frames, at what rate, and a turntable orbit of the camera. Frame k of a scene is the
// scene with its camera moved for k (scene_at_frame); everything else stays.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "tessera/scene.h"

namespace tessera {

// The camera orbits `center` about `axis` (right-handed: counter-clockwise looking down the
// axis), `degrees` over the whole animation: frame k is turned by degrees * k / frames.
struct Turntable {
    glm::vec3 center{0.0f};
    glm::vec3 axis{0.0f, 1.0f, 0.0f};
    float degrees = 360.0f;
};

struct Animation {
    int frames = 1;     // frames 0 .. frames - 1
    float fps = 24.0f;  // for players; rendering does not depend on it
    std::optional<Turntable> orbit;
};

// The "animation" of the scene file at `path`; one frame and no motion when it has none. Throws
// tessera::Error naming the file and the key.
Animation load_animation(const std::string& path);

// `scene` at frame `frame` of `animation` (0 <= frame < animation.frames). Throws tessera::Error
// for a frame out of range.
Scene scene_at_frame(const Scene& scene, const Animation& animation, int frame);

}  // namespace tessera
