// Output files written so that a reader sees the old file or the whole new one, never a part
// (png_io.cpp): shared by the PNG, 16-bit PNG and NPY writers.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace tessera {

// Creates a hidden temporary file beside `path` exclusively, lets `write` fill it ("" on
// success, else why not), flushes it to disk and renames it over `path`. Replaces only a regular
// file or nothing. On failure the temporary file is removed and tessera::Error says
// "PATH: cannot write WHAT: why".
void write_atomically(const std::string& path, const std::string& what,
                      const std::function<std::string(std::FILE*)>& write);

}  // namespace tessera
