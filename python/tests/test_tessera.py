"""The Python module against the CLI and against facts of the scene (docs/python.md).

Run from the build tree: PYTHONPATH=build/python python3 -m pytest python/tests
(ctest runs it as Python.pytest, with TESSERA_CLI set to the CLI it built).
"""

import os
import struct
import subprocess
import threading
import zlib

import numpy as np
import pytest

import tessera

SOURCE = os.environ.get(
    "TESSERA_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")
)
SCENE = os.path.join(SOURCE, "scenes", "examples", "look_at.json")
ALL = ["rgb", "depth", "object_id", "primitive_id", "normal"]
W, H = 96, 54


def read_png(path):
    """A non-interlaced 8- or 16-bit PNG (grey, RGB or RGBA) to an array: the decoder tessera's
    outputs need, written here so that the test depends on nothing tessera wrote."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert interlace == 0
    channels = {0: 1, 2: 3, 6: 4}[colour]
    bpp = channels * depth // 8
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    dtype = np.uint8 if depth == 8 else np.dtype(">u2")
    return np.frombuffer(b"".join(rows), dtype=dtype).reshape(height, width, channels)


@pytest.fixture(scope="module")
def frame():
    scene = tessera.load_scene(SCENE, width=W, height=H)
    r = tessera.Renderer()
    return scene, r.render(scene, ALL), r.stats


def test_arrays_have_the_documented_shapes_and_types(frame):
    _, images, _ = frame
    assert images["rgb"].shape == (H, W, 4) and images["rgb"].dtype == np.uint8
    assert images["depth"].shape == (H, W) and images["depth"].dtype == np.float32
    assert images["object_id"].dtype == np.uint32
    assert images["primitive_id"].dtype == np.uint32
    assert images["normal"].shape == (H, W, 3) and images["normal"].dtype == np.float32
    # Views of the frame's own memory, not copies.
    assert all(not a.flags.owndata for a in images.values())


def test_outputs_agree_with_each_other(frame):
    scene, images, _ = frame
    ids, depth, normal = images["object_id"], images["depth"], images["normal"]
    background = ids == 0
    assert set(np.unique(ids)) == set(range(scene.objects + 1))
    assert np.all(np.isinf(depth[background])) and np.all(depth[~background] > 0)
    assert np.all(images["primitive_id"][background] == 0)
    assert np.all(images["primitive_id"][~background] > 0)
    length = np.linalg.norm(normal, axis=2)
    assert np.allclose(length[~background], 1.0, atol=1e-5)
    assert np.all(length[background] == 0)


def test_stats_are_a_dict(frame):
    scene, _, stats = frame
    assert stats["objects"] == scene.objects == 4
    assert stats["triangles_in"] > 0 and stats["pixels_shaded"] > 0


def test_counters_reach_the_stats_dict():
    """With counting on, the stats carry the operation table, the trip counts, memory and
    traffic (docs/architecture-model.md), checked against what one triangle must give; the
    image is the same bits as with counting off."""
    scene = tessera.Scene(64, 64)
    scene.look_at([0, 0, 3], [0, 0, 0])
    scene.add_mesh([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], [[0, 1, 2]])
    r = tessera.Renderer()
    off = r.render(scene)["rgb"].copy()
    assert "operations" not in r.stats and "traffic_per_frame" not in r.stats
    scene.counters = True
    on = r.render(scene)["rgb"]
    assert np.array_equal(on, off)
    stats = r.stats
    work = stats["work"]
    assert work["frame_pixels"] == 64 * 64
    ops = {row["stage"]: row for row in stats["operations"]}
    assert len(ops) == 15  # the pipeline's 14 stages and the compositor (image layers)
    assert ops["compositor"]["ours"]["add"] == 0  # no layers: nothing composited
    # 3.1.2: 9A 9M per vertex and as many again per normal: three of each.
    assert ops["modeling"]["thesis"]["add"] == 54 and ops["modeling"]["thesis"]["mul"] == 54
    # 4.2.2: 1A per pixel rasterized, 6A per primitive, 5A per scan line.
    assert ops["depth_check"]["thesis"]["add"] == (
        6 * stats["bin_entries"] + 5 * work["scan_lines"] + stats["pixels_rasterized"]
    )
    traffic = {t["stage"]: t for t in stats["traffic_per_frame"]}
    assert traffic["frame buffer"]["written"] == 64 * 64 * (4 + 4)  # RGBA8 and float depth
    memory = {m["unit"]: m["bytes"] for m in stats["memory_per_unit"]}
    assert memory["depth chunk"] == 32 * 32 * 8  # 4-byte depth and 4-byte ID per pixel


def test_python_and_the_cli_agree_bit_for_bit(frame, tmp_path):
    _, images, _ = frame
    out = tmp_path / "out.png"
    cli = os.environ.get("TESSERA_CLI", "tessera")
    subprocess.run(
        [cli, "render", SCENE, "--width", str(W), "--height", str(H),
         "--outputs", ",".join(ALL), "-o", str(out)],
        check=True, capture_output=True,
    )
    assert np.array_equal(read_png(out), images["rgb"])
    for name in ["depth", "object_id", "primitive_id", "normal"]:
        a = np.load(tmp_path / f"out.{name}.npy")
        assert a.dtype == images[name].dtype and a.shape == images[name].shape
        assert a.tobytes() == images[name].tobytes(), name
    ids_png = read_png(tmp_path / "out.object_id.png")[:, :, 0]
    assert np.array_equal(ids_png.astype(np.uint32), images["object_id"])
    depth_png = read_png(tmp_path / "out.depth.png")[:, :, 0]
    assert np.array_equal(depth_png == 0, images["object_id"] == 0)


def test_every_thread_count_gives_the_same_ids():
    results = []
    for threads in (1, 3):
        scene = tessera.load_scene(SCENE, width=W, height=H)
        scene.threads = threads
        scene.antialias = "abuffer16"
        images, _ = tessera.render(scene, ["object_id", "depth"])
        results.append(images)
    assert np.array_equal(results[0]["object_id"], results[1]["object_id"])
    assert results[0]["depth"].tobytes() == results[1]["depth"].tobytes()


def test_the_gil_is_released_while_rendering():
    scene = tessera.gallery_scene("spheres", 640, 480)
    scene.threads = 1
    started, counted = threading.Event(), []

    def work():
        started.set()
        tessera.Renderer().render(scene)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    n = 0
    while t.is_alive():
        n += 1
    t.join()
    # Holding the GIL, the render would leave this thread a handful of iterations at most.
    assert n > 1000


def test_bad_input_raises_tessera_error_naming_it(tmp_path):
    with pytest.raises(tessera.Error, match="nothere.json"):
        tessera.load_scene(str(tmp_path / "nothere.json"))
    scene = tessera.load_scene(SCENE, width=16, height=16)
    with pytest.raises(tessera.Error, match="unknown output 'albedo'"):
        tessera.Renderer().render(scene, ["rgb", "albedo"])
    with pytest.raises(tessera.Error, match="antialias"):
        scene.antialias = "ssaa"


def test_frames_agree_with_the_cli(tmp_path):
    scene_file = tmp_path / "turn.json"
    scene_file.write_text(
        '{"viewport": {"width": 32, "height": 24},'
        ' "camera": {"look_at": {"eye": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0]}},'
        ' "objects": [{"mesh": {"generator": "cube"}}, {"mesh": {"generator": "sphere"},'
        '   "transforms": [{"translate": [1.5, 0, 0]}]}],'
        ' "animation": {"frames": {"count": 3}, "orbit": {"degrees": 120}}}'
    )
    cli = os.environ.get("TESSERA_CLI", "tessera")
    subprocess.run(
        [cli, "render", str(scene_file), "--frames", "0:2", "--outputs", "rgb,object_id",
         "-o", str(tmp_path / "f_{:02d}.png")],
        check=True, capture_output=True,
    )
    scene = tessera.load_scene(str(scene_file))
    animation = tessera.load_animation(str(scene_file))
    assert animation.frames == 3
    r = tessera.Renderer()
    for k in range(3):
        images = r.render(tessera.scene_at_frame(scene, animation, k), ["rgb", "object_id"])
        assert np.array_equal(read_png(tmp_path / f"f_{k:02d}.png"), images["rgb"])
        ids = np.load(tmp_path / f"f_{k:02d}.object_id.npy")
        assert ids.tobytes() == images["object_id"].tobytes()


def test_meshes_from_numpy_render_at_their_distance():
    scene = tessera.Scene(48, 32)
    scene.look_at([0, 0, 4], [0, 0, 0], fovy=40)
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    far = np.diag([20.0, 20.0, 1.0, 1.0])
    far[2, 3] = -3.0  # 7 from the eye, larger than the view
    assert scene.add_mesh(quad, faces, transform=far, name="wall") == 1
    near = np.eye(4)
    near[:3, 3] = [0.5, 0.0, 1.0]  # 3 from the eye, right of centre
    assert scene.add_mesh(quad * 0.5, faces, transform=near, colour=(1, 0, 0)) == 2
    images, _ = tessera.render(scene, ["object_id", "depth", "normal"])
    ids, depth = images["object_id"], images["depth"]
    assert set(np.unique(ids)) == {1, 2}
    assert np.allclose(depth[ids == 1], 7.0, rtol=1e-4)
    assert np.allclose(depth[ids == 2], 3.0, rtol=1e-4)
    assert np.allclose(images["normal"][ids > 0], [0, 0, 1], atol=1e-6)
    # The near quad spans x in [0, 1] at distance 3: exactly the columns whose centres' rays
    # meet that span, worked out by hand.
    half_width = 3 * np.tan(np.radians(20)) * 48 / 32
    centre_x = ((np.arange(48) + 0.5) / 48 * 2 - 1) * half_width
    cols = (ids == 2).any(axis=0)
    assert np.array_equal(cols, (centre_x > 0) & (centre_x < 1))


def test_bad_meshes_raise_and_leave_the_scene_as_it_was():
    scene = tessera.Scene(16, 16)
    quad = np.zeros((4, 3), dtype=np.float32)
    with pytest.raises(tessera.Error, match="out of range"):
        scene.add_mesh(quad, [[0, 1, 4]])
    with pytest.raises(tessera.Error, match="positions must be an"):
        scene.add_mesh(np.zeros((4, 2)), [[0, 1, 2]])
    assert scene.objects == 0


def test_dask_local_cluster_gives_the_frames_bit_for_bit(tmp_path):
    distributed = pytest.importorskip("distributed")
    import tessera.dask

    scene_file = tmp_path / "turn.json"
    scene_file.write_text(
        '{"viewport": {"width": 32, "height": 24},'
        ' "objects": [{"mesh": {"generator": "cube"}}],'
        ' "animation": {"frames": {"count": 6}, "orbit": {"degrees": 90}}}'
    )
    frames = [5, 0, 3, 1]
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None,
        processes=True,
    ) as cluster, distributed.Client(cluster) as client:
        results = tessera.dask.render_frames(
            str(scene_file), frames, client, outputs=("rgb", "object_id", "depth")
        )
        # The cluster has its two worker processes.
        assert len(client.scheduler_info()["workers"]) == 2
        # Written by the workers to a shared path: the files the CLI's --frames writes.
        pattern = str(tmp_path / "dask" / "f_{:02d}.png")
        written = tessera.dask.render_frames(
            str(scene_file), frames, client, outputs=("rgb", "depth"), output=pattern
        )
        # A second call finds every file there and renders nothing.
        stamps = {p: os.stat(p).st_mtime_ns for paths in written for p in paths}
        again = tessera.dask.render_frames(
            str(scene_file), frames, client, outputs=("rgb", "depth"), output=pattern
        )
        assert again == written
        assert all(os.stat(p).st_mtime_ns == t for p, t in stamps.items())
        # A bare model on a turntable, written by the workers.
        model = tmp_path / "wedge.obj"
        model.write_text("v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
        turned = tessera.dask.render_frames(
            str(model), [0, 2, 3], client, outputs=("rgb", "object_id"), width=48, height=40,
            output=str(tmp_path / "dask_turn" / "t_{}.png"), turntable=4,
        )
    cli = os.environ.get("TESSERA_CLI", "tessera")
    subprocess.run(
        [cli, "render", str(scene_file), "--frames", "0:5", "--outputs", "rgb,depth",
         "-o", str(tmp_path / "cli" / "f_{:02d}.png")],
        check=True, capture_output=True,
    )
    # The model's turntable: the CLI's --turntable, Python's own render_to_files and the Dask
    # workers' files are the same bytes.
    subprocess.run(
        [cli, "render", str(model), "--turntable", "4", "--width", "48", "--height", "40",
         "--outputs", "rgb,object_id", "-o", str(tmp_path / "cli_turn" / "t_{}.png")],
        check=True, capture_output=True,
    )
    scene = tessera.load_model(str(model), 48, 40)
    turn = tessera.model_turntable(scene, 4)
    r = tessera.Renderer()
    os.makedirs(tmp_path / "py_turn")
    for k, paths in zip([0, 2, 3], turned):
        local = r.render_to_files(tessera.scene_at_frame(scene, turn, k),
                                  str(tmp_path / "py_turn" / f"t_{k}.png"), ["rgb", "object_id"])
        assert [os.path.basename(p) for p in paths] == [os.path.basename(p) for p in local]
        for p, q in zip(paths, local):
            name = os.path.basename(p)
            with open(p, "rb") as a, open(q, "rb") as b, \
                    open(tmp_path / "cli_turn" / name, "rb") as c:
                assert a.read() == b.read() == c.read(), name
    with open(turned[0][0], "rb") as a, open(turned[1][0], "rb") as b:
        assert a.read() != b.read()  # turned half round, the wedge shows another side
    for k, paths in zip(frames, written):
        names = [os.path.basename(p) for p in paths]
        assert names == [f"f_{k:02d}.png", f"f_{k:02d}.depth.npy", f"f_{k:02d}.depth.png",
                         f"f_{k:02d}.depth.exr"]
        for p in paths:
            with open(p, "rb") as a, open(tmp_path / "cli" / os.path.basename(p), "rb") as b:
                assert a.read() == b.read(), p
    for k, images in zip(frames, results):
        local = tessera.dask.render_frame(str(scene_file), k, ("rgb", "object_id", "depth"))
        for name in local:
            assert images[name].tobytes() == local[name].tobytes(), (k, name)
    assert results[0]["rgb"].tobytes() != results[1]["rgb"].tobytes()
