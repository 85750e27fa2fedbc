"""Frames of a scene file's animation mapped over a Dask cluster (docs/python.md, "Dask").

Each task loads the scene file on its worker and renders one frame, so only the file's path and
the frame numbers travel to the workers. The images travel back, or each worker writes its
frames' files to a path all of them share and only the file names travel back. A frame depends
on nothing but the scene and its number: whichever worker renders it, the bits are those of
Renderer.render and of the CLI's --frames.
"""

import os

from . import (
    Renderer,
    load_animation,
    load_model,
    load_scene,
    model_turntable,
    output_files,
    scene_at_frame,
)


def _scene_at(scene_path, frame, width, height, turntable=None):
    if turntable is None:
        scene = load_scene(scene_path, width=width, height=height)
        return scene_at_frame(scene, load_animation(scene_path), frame)
    # A bare model file on a turntable of that many frames, as `render --turntable` makes it.
    scene = load_model(scene_path, **{k: v for k, v in (("width", width), ("height", height)) if v})
    return scene_at_frame(scene, model_turntable(scene, turntable), frame)


def render_frame(scene_path, frame, outputs=("rgb",), width=None, height=None, turntable=None):
    """Frame `frame` of the scene file at `scene_path`: a dict of NumPy arrays, as
    Renderer.render returns them (copied, so that they can be sent back from a worker). With
    `turntable` (a number of frames), `scene_path` is a model file on a turntable."""
    images = Renderer().render(_scene_at(scene_path, frame, width, height, turntable),
                               list(outputs))
    return {name: array.copy() for name, array in images.items()}


def write_frame(scene_path, frame, output, outputs=("rgb",), width=None, height=None,
                skip_existing=True, turntable=None):
    """Frame `frame` written as `tessera render SCENE --frames ... -o OUTPUT` writes it: OUTPUT is
    a pattern such as "out/frame_{:04d}.png" (str.format of the frame number), every file written
    atomically, folders made as needed. With `skip_existing`, a frame whose files all exist is
    not rendered again (resuming, as --frames does). Returns the frame's file paths."""
    path = output.format(frame)
    scene = _scene_at(scene_path, frame, width, height, turntable)
    paths = output_files(scene, path, list(outputs))
    if skip_existing and all(os.path.exists(p) for p in paths):
        return paths
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    return Renderer().render_to_files(scene, path, list(outputs))


def render_frames(scene_path, frames, client, outputs=("rgb",), width=None, height=None,
                  output=None, skip_existing=True, turntable=None):
    """Renders `frames` (an iterable of frame numbers) of the scene file at `scene_path` on the
    Dask `client`'s cluster. Without `output`, returns their images (dicts of NumPy arrays) in
    the order of `frames`. With `output` (a pattern, see write_frame), the workers write the
    files to that path, which must be the same place for every worker (a shared file system),
    and the call returns each frame's file paths. The scene file must be readable at the same
    path on every worker. With `turntable` (a number of frames), `scene_path` is a model file
    turned as `tessera render --turntable` turns it."""
    frames = list(frames)
    if output is None:
        futures = client.map(
            render_frame,
            [scene_path] * len(frames),
            frames,
            outputs=tuple(outputs),
            width=width,
            height=height,
            turntable=turntable,
            pure=True,
        )
    else:
        futures = client.map(
            write_frame,
            [scene_path] * len(frames),
            frames,
            output=output,
            outputs=tuple(outputs),
            width=width,
            height=height,
            skip_existing=skip_existing,
            turntable=turntable,
            pure=False,
        )
    return client.gather(futures)
