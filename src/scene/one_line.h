// Messages are one line each (tessera::Error's convention); the parsers' own (tinyobjloader's,
// tinygltf's) and names taken from files may span lines.
#pragma once

#include <string>
#include <string_view>

namespace tessera {

// s with each run of line breaks made one space, and no trailing spaces.
inline std::string one_line(std::string_view s) {
    std::string out;
    for (const char c : s) {
        if (c == '\n' || c == '\r') {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace tessera
