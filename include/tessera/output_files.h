// Writing the outputs besides colour (docs/outputs.md): NumPy .npy arrays and 16-bit PNGs, each
// written like write_png (a hidden temporary file renamed over the target; regular files only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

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

// A text file (a label file's JSON), written like the rest. Throws tessera::Error.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace tessera
