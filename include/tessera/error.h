// Errors the library reports to its caller: bad input files, bad scene values, I/O failures.
// Every message is one line that names the file (or "scene" for a scene built in code) and what is
// wrong, so the CLI can print it as it is.
#pragma once

#include <stdexcept>
#include <string>

namespace tessera {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace tessera
