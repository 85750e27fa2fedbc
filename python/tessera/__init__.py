"""tessera from Python: load a scene, render it to NumPy arrays (docs/python.md)."""

from ._tessera import (
    Animation,
    Error,
    Renderer,
    Scene,
    gallery_scene,
    load_animation,
    load_model,
    load_scene,
    model_turntable,
    output_files,
    scene_at_frame,
)

__all__ = [
    "Animation",
    "Error",
    "Renderer",
    "Scene",
    "gallery_scene",
    "load_animation",
    "load_model",
    "load_scene",
    "model_turntable",
    "output_files",
    "render",
    "scene_at_frame",
]


def render(scene, outputs=("rgb",)):
    """Renders `scene` once with a new Renderer; returns (images, stats)."""
    r = Renderer()
    images = r.render(scene, list(outputs))
    return images, r.stats
