// NPY output: NumPy's own array format (numpy.lib.format, version 1.0), so that Python reads the
// outputs with numpy.load and nothing else.
#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/atomic_file.h"
#include "tessera/error.h"
#include "tessera/output_files.h"

namespace tessera {

static_assert(std::endian::native == std::endian::little, "the NPY headers say little-endian");

std::string npy_header(const std::string& descr, const std::vector<std::size_t>& shape) {
    std::string dims;
    for (const std::size_t d : shape) dims += fmt::format("{}{}", dims.empty() ? "" : ", ", d);
    if (shape.size() == 1) dims += ',';  // Python's 1-tuple
    std::string dict =
        fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': ({}), }}", descr, dims);
    // Magic (6), version (2), header length (2), then the dictionary padded with spaces and
    // ended by a newline: numpy aligns the data to 64 bytes, and so do we.
    const std::size_t unpadded = 10 + dict.size() + 1;
    dict.append((64 - unpadded % 64) % 64, ' ');
    dict += '\n';
    std::string h("\x93NUMPY\x01\x00", 8);
    h += static_cast<char>(dict.size() & 0xff);
    h += static_cast<char>(dict.size() >> 8);
    return h + dict;
}

void write_npy(const std::string& path, const std::string& descr,
               const std::vector<std::size_t>& shape, const void* data, std::size_t bytes) {
    std::size_t elements = 1;
    for (const std::size_t d : shape) elements *= d;
    const std::size_t size = descr.size() == 3 ? static_cast<std::size_t>(descr[2] - '0') : 0;
    if (size == 0 || elements * size != bytes)
        throw Error(fmt::format("{}: cannot write NPY: {} bytes do not make a {} array", path,
                                bytes, descr));
    const std::string header = npy_header(descr, shape);
    write_atomically(path, "NPY", [&](std::FILE* f) -> std::string {
        if (std::fwrite(header.data(), 1, header.size(), f) != header.size() ||
            (bytes > 0 && std::fwrite(data, 1, bytes, f) != bytes))
            return std::strerror(errno);
        return "";
    });
}

}  // namespace tessera
