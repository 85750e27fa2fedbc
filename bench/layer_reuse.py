#!/usr/bin/python3
"""Image layers re-used across frames against the full render (docs/layers.md): runs
bench/layer_reuse (built with the project) over an animated scene, writes its CSV, a Markdown
table of the means per threshold and a plot of PSNR, layers rendered and time per frame into
docs/images/. Needs Debian's python3-matplotlib, hence /usr/bin/python3.
Usage: bench/layer_reuse.py [BUILD (build/release)] [SCENE (bench/layers.json)]
Environment: THRESHOLDS (0,0.25,0.5,1,2), BUDGET (0), THREADS (2), OUT (docs/images)."""
import csv
import io
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    scene = sys.argv[2] if len(sys.argv) > 2 else "bench/layers.json"
    out = os.environ.get("OUT", "docs/images")
    thresholds = os.environ.get("THRESHOLDS", "0,0.25,0.5,1,2")
    png_dir = os.path.join(out, "layers")
    os.makedirs(png_dir, exist_ok=True)
    text = subprocess.run(
        [os.path.join(build, "bench", "layer_reuse"), scene, "--thresholds", thresholds,
         "--budget", os.environ.get("BUDGET", "0"), "--threads", os.environ.get("THREADS", "2"),
         "--png-frame", "47", "--png-dir", png_dir],
        check=True, capture_output=True, text=True).stdout
    with open(os.path.join(out, "layer_reuse.csv"), "w") as f:
        f.write(text)
    rows = list(csv.DictReader(io.StringIO(text)))
    modes = []
    for r in rows:
        key = (r["mode"], None) if r["mode"] != "reuse" else ("reuse", float(r["threshold"]))
        if key not in modes:
            modes.append(key)

    def of(key):
        return [r for r in rows if (r["mode"], None if r["mode"] != "reuse" else float(r["threshold"])) == key]

    lines = ["| render | ms a frame (mean) | of which compositing | pixels shaded a frame (mean) | layers rendered (of "
             f"{rows[0]['layers']} a frame, {len(of(modes[0]))} frames) | PSNR dB mean | PSNR dB worst |",
             "|---|---|---|---|---|---|---|"]
    for key in modes:
        rs = of(key)
        ms = sum(float(r["ms"]) for r in rs) / len(rs)
        px = sum(int(r["pixels_shaded"]) for r in rs) / len(rs)
        cm = sum(float(r["compositor_ms"]) for r in rs) / len(rs)
        lr = sum(int(r["layers_rendered"]) for r in rs)
        ps = [float(r["psnr"]) for r in rs[1:]]
        finite = [p for p in ps if math.isfinite(p)]
        mean = f"{sum(finite) / len(finite):.1f}" if finite else "exact"
        worst = f"{min(ps):.1f}" if ps and math.isfinite(min(ps)) else "exact"
        names = {"full": "full: every layer every frame", "plain": "plain: one image, no layers"}
        name = names[key[0]] if key[0] in names else f"reuse, threshold {key[1]:g} px"
        if key[0] == "full":
            mean = worst = "(reference)"
        if key[0] == "plain":
            ps = [float(r["psnr"]) for r in rs]
            mean, worst = f"{sum(ps) / len(ps):.1f}", f"{min(ps):.1f}"
            lr = "-"
        lines.append(f"| {name} | {ms:.1f} | {cm:.1f} | {px:,.0f} | {lr} | {mean} | {worst} |")
    with open(os.path.join(out, "layer_reuse.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    fig, axes = plt.subplots(1, 4, figsize=(19, 4.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for n, key in enumerate(modes):
        rs = of(key)
        frames = [int(r["frame"]) for r in rs]
        label = key[0] if key[0] != "reuse" else f"reuse {key[1]:g} px"
        style = {"color": colours[n % len(colours)], "label": label,
                 "linestyle": ":" if key[0] == "plain" else "-"}
        if key[0] == "reuse":
            axes[0].plot(frames[1:], [min(float(r["psnr"]), 80.0) for r in rs[1:]], **style)
        if key[0] != "plain":
            axes[1].step(frames, [int(r["layers_rendered"]) for r in rs], where="mid", **style)
        axes[2].plot(frames, [int(r["pixels_shaded"]) / 1000 for r in rs], **style)
        axes[3].plot(frames, [float(r["ms"]) for r in rs], **style)
    axes[0].set(title="PSNR against the full render (80 = identical)", xlabel="frame", ylabel="dB")
    axes[1].set(title="layers rendered (of 4)", xlabel="frame", ylabel="layers")
    axes[2].set(title="pixels shaded", xlabel="frame", ylabel="thousands")
    axes[3].set(title="time a frame (2 threads, loaded machine)", xlabel="frame", ylabel="ms")
    for a in axes:
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "layer_reuse.png"), dpi=90)


if __name__ == "__main__":
    main()
