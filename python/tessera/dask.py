"""Frames of a scene file's animation mapped over a Dask cluster (docs/python.md, "Dask").

Each task loads the scene file on its worker and renders one frame, so only the file's path and
the frame numbers travel to the workers, and the images travel back. A frame depends on nothing
but the scene and its number: whichever worker renders it, the bits are those of
Renderer.render and of the CLI's --frames.
"""

from . import Renderer, load_animation, load_scene, scene_at_frame


def render_frame(scene_path, frame, outputs=("rgb",), width=None, height=None):
    """Frame `frame` of the scene file at `scene_path`: a dict of NumPy arrays, as
    Renderer.render returns them (copied, so that they can be sent back from a worker)."""
    scene = load_scene(scene_path, width=width, height=height)
    animation = load_animation(scene_path)
    images = Renderer().render(scene_at_frame(scene, animation, frame), list(outputs))
    return {name: array.copy() for name, array in images.items()}


def render_frames(scene_path, frames, client, outputs=("rgb",), width=None, height=None):
    """Renders `frames` (an iterable of frame numbers) of the scene file at `scene_path` on the
    Dask `client`'s cluster; returns their images in the order of `frames`. The scene file must
    be readable at the same path on every worker (a shared file system)."""
    frames = list(frames)
    futures = client.map(
        render_frame,
        [scene_path] * len(frames),
        frames,
        outputs=tuple(outputs),
        width=width,
        height=height,
        pure=True,
    )
    return client.gather(futures)
