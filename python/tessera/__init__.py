"""tessera from Python: load a scene, render it to NumPy arrays (docs/python.md)."""

from ._tessera import Error, Renderer, Scene, gallery_scene, load_scene

__all__ = ["Error", "Renderer", "Scene", "gallery_scene", "load_scene", "render"]


def render(scene, outputs=("rgb",)):
    """Renders `scene` once with a new Renderer; returns (images, stats)."""
    r = Renderer()
    images = r.render(scene, list(outputs))
    return images, r.stats
