// Many frames of one scene: a scene file's "animation" key (docs/scene-format.md, "Animation"):
// how many frames, at what rate, and how the camera and the objects move: a turntable orbit of
// the camera, or keyframes of the camera's eye and of objects' transforms. Frame k of a scene is
// the scene with its camera and objects moved for k (scene_at_frame); everything else stays.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tessera/scene.h"

namespace tessera {

// The camera orbits `center` about `axis` (right-handed: counter-clockwise looking down the
// axis), `degrees` over the whole animation: frame k is turned by degrees * k / frames.
struct Turntable {
    glm::vec3 center{0.0f};
    glm::vec3 axis{0.0f, 1.0f, 0.0f};
    float degrees = 360.0f;
};

// Between keyframes: positions, targets, scales and up vectors along straight lines (Linear) or
// along a Catmull-Rom spline through the keys (Smooth: no kink at a key); rotations always by
// spherical linear interpolation. Before the first key and after the last the end key holds.
enum class KeyInterpolation { Linear, Smooth };

// The camera's eye, the point it looks at and its up direction at one frame. The camera keeps
// its window, projection and clipping planes, placed relative to the eye as in the scene's own
// camera.
struct CameraKey {
    int frame = 0;
    glm::vec3 eye{0.0f, 0.0f, 1.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

// A motion of objects at one frame: scale, then rotate, then translate, applied in world space
// after the object's own transforms.
struct TransformKey {
    int frame = 0;
    glm::vec3 translate{0.0f};
    glm::quat rotate{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

// The keys of the objects named `object` (a model file's parts, "<object>/part<k>", move with
// it), in increasing frame order.
struct ObjectTrack {
    std::string object;
    std::vector<TransformKey> keys;
};

struct Animation {
    int frames = 1;     // frames 0 .. frames - 1
    float fps = 24.0f;  // for players; rendering does not depend on it
    std::optional<Turntable> orbit;
    KeyInterpolation interpolation = KeyInterpolation::Linear;
    std::vector<CameraKey> camera;  // in increasing frame order; empty: the camera stays
    std::vector<ObjectTrack> objects;
};

// The "animation" of the scene file at `path`; one frame and no motion when it has none. Throws
// tessera::Error naming the file and the key.
Animation load_animation(const std::string& path);

// `scene` at frame `frame` of `animation` (0 <= frame < animation.frames). Throws tessera::Error
// for a frame out of range, a track naming no object of the scene, or a camera whose up
// direction lies along its view at that frame.
Scene scene_at_frame(const Scene& scene, const Animation& animation, int frame);

// A studio turntable for `scene` (a bare model's, as load_model_scene frames it): `frames`
// frames over which every object turns once about the direction `up` (a unit vector) through
// the centre of the objects' bounding box, counter-clockwise seen from above; the camera and the
// lights stay where they are, so the model shows every side under the same light. One key a
// frame, so frame k is turned by exactly 360 k / frames degrees.
Animation model_turntable(const Scene& scene, int frames, const glm::vec3& up);

}  // namespace tessera
