#!/usr/bin/python3
"""Draws the growth sweep (bench/sweep.sh's CSV) as one PNG: time per triangle against the
triangle count at 1920x1080, and time per pixel against the pixel count, tessera (with its
geometry / binning / raster split) beside llvmpipe. Needs Debian's python3-matplotlib, hence
/usr/bin/python3. Usage: bench/plot_sweep.py [CSV (docs/images/sweep.csv)] [PNG (docs/images/sweep.png)]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def series(data, sweep, program, key, per):
    """x (triangles or pixels) and y (ns per triangle or per pixel) of one program's points."""
    pts = []
    for r in data:
        if r["sweep"] != sweep or r["program"] != program or not r[key]:
            continue
        tris, pixels = int(r["triangles"]), int(r["width"]) * int(r["height"])
        x = tris if sweep == "triangles" else pixels
        pts.append((x, float(r[key]) * 1e6 / (tris if per == "triangle" else pixels)))
    pts.sort()
    return [p[0] for p in pts], [p[1] for p in pts]


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "docs/images/sweep.csv"
    dst = sys.argv[2] if len(sys.argv) > 2 else "docs/images/sweep.png"
    data = rows(src)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    first = {sweep: next((r for r in data if r["sweep"] == sweep), None) for sweep in ("triangles", "pixels")}
    at = f"{first['triangles']['width']}x{first['triangles']['height']}" if first["triangles"] else ""
    tris = f"{int(first['pixels']['triangles']):,} triangles" if first["pixels"] else ""
    for ax, sweep, per, label in [
        (axes[0], "triangles", "triangle", f"triangles in the frame ({at})"),
        (axes[1], "pixels", "pixel", f"pixels in the frame ({tris})"),
    ]:
        for program, key, style in [
            ("tessera", "frame_ms", "o-"),
            ("llvmpipe", "frame_ms", "s-"),
            ("tessera", "geometry_ms", "^:"),
            ("tessera", "bin_ms", "v:"),
            ("tessera", "raster_ms", "d:"),
        ]:
            x, y = series(data, sweep, program, key, per)
            if x:
                name = program if key == "frame_ms" else f"tessera {key[:-3]}"
                ax.plot(x, y, style, label=name)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel(f"ns per {per} (wall time of the frame)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small")
    axes[0].set_title("growth with triangles: flat or falling is the target")
    axes[1].set_title("growth with resolution: flat or falling is the target")
    fig.tight_layout()
    fig.savefig(dst, dpi=100)
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
