// Writing the outputs besides colour (docs/outputs.md): NumPy .npy arrays, 16-bit PNGs and OpenEXR
// images, each written like write_png (a hidden temporary file renamed over the target; regular
// files only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer.h"
#include "tessera/scene.h"

namespace tessera {

// Which outputs a render writes, and their file names (docs/outputs.md): for the colour image
// out.png, out.depth.npy, out.depth.png, out.depth.exr, out.object_id.npy ... The CLI's --outputs,
// its frames and batch jobs, and Python's Renderer.render_to_files write the same files.
struct OutputList {
    bool rgb = true;
    RenderOutputs extra;
};

// Adds the output called `name` ("rgb", "depth", "object_id", "primitive_id", "normal",
// "coverage") to `list`; false for any other name.
bool add_output(OutputList& list, const std::string& name);

// Why `name` is not an output: "unknown output 'NAME' (expected a list of: ...)".
std::string unknown_output(const std::string& name);

// "rgb,depth,object_id,primitive_id,normal" (any of them, in any order; empty = rgb). Throws
// tessera::Error "WHAT: unknown output ..." for an unknown name.
OutputList parse_outputs(const std::string& list, const std::string& what = "--outputs");

// The file name of output `name` ("depth", ...) for the colour image `path`: `path` without a
// final ".png", then ".NAME" and `ext`.
std::string output_path(const std::string& path, const std::string& name, const std::string& ext);

// The files write_outputs writes for these arguments, in the same order.
std::vector<std::string> output_paths(const Scene& scene, const OutputList& list,
                                      const std::string& path);

// Writes every output of `list` from `fb` (rendered from `scene`) under names made from `path`,
// each atomically; returns the paths written, in order.
std::vector<std::string> write_outputs(const FrameBuffer& fb, const Scene& scene,
                                       const OutputList& list, const std::string& path);

// An array as NPY format version 1.0 (C order, little-endian): `descr` is NumPy's type string
// ("<f4" float32, "<u4" uint32, "|u1" uint8), `shape` its dimensions, `data` the elements' bytes
// (the product of shape times the element size). Throws tessera::Error.
void write_npy(const std::string& path, const std::string& descr,
               const std::vector<std::size_t>& shape, const void* data, std::size_t bytes);

// The NPY 1.0 header for such an array: magic, version, length and the padded dictionary, so
// that the data starts at a multiple of 64 bytes.
std::string npy_header(const std::string& descr, const std::vector<std::size_t>& shape);

// A 16-bit greyscale (channels 1) or RGB (channels 3) PNG of width x height samples in native
// byte order, row 0 at the top. Throws tessera::Error.
void write_png16(const std::string& path, int width, int height, int channels,
                 const std::uint16_t* samples);

// A float OpenEXR image (libopenexr; ZIP compression, scan lines) of width x height pixels whose
// `channels` (OpenEXR names, such as "Z" for depth) are interleaved in `samples`, row 0 at the
// top. Throws tessera::Error.
void write_exr(const std::string& path, int width, int height,
               const std::vector<std::string>& channels, const float* samples);

// A text file (a label file's JSON), written like the rest. Throws tessera::Error.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace tessera
