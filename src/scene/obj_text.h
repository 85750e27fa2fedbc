// Scene input, before tinyobjloader: the text of OBJ and MTL files read within a size limit,
// normalised (UTF-8 BOM, CRLF, '\' line continuations) and checked strictly, statement by
// statement, so that every malformed number, index or face is an error naming file and line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tessera::obj_text {

// A file's logical lines: continuation lines joined, line ends removed, each line ending in '\n'
// in `text`; first_line[i] is the source line number (1-based) where logical line i starts.
struct Text {
    std::string text;
    std::vector<std::uint32_t> first_line;
};

// Reads the file whole if it is at most `max_bytes` long (checked before reading), strips a
// UTF-8 byte order mark, turns CRLF into LF and joins a line ending in '\' with the next.
// Throws tessera::Error "path: ..." for a missing, unreadable or oversized file.
Text read(const std::string& path, std::uintmax_t max_bytes);

// Throws tessera::Error "path:line: what is wrong" for the first statement of an OBJ file that
// tinyobjloader would misread or that tessera cannot draw faithfully: numbers that are not
// finite decimal numbers within float range, vertex colours outside [0, 1], faces using a zero
// normal, face corners that are not integers, refer to no vertex or overflow, faces of fewer than
// three corners, unknown statements.
// Returns how many faces, lines (l) and points (p) the file has.
struct ObjCounts {
    std::uint64_t faces = 0, lines = 0, points = 0;
};
ObjCounts check_obj(const Text& obj, const std::string& path);

// The same for an MTL file: colours outside [0, 1], negative exponents, dissolve outside
// [0, 1], forms tinyobjloader cannot read (spectral or xyz colours, "d -halo"), values before any
// newmtl, unknown statements. Returns the text for tinyobjloader, in which a one-number colour
// ("Kd 0.8", meaning 0.8 0.8 0.8) is written out as three.
std::string check_mtl(const Text& mtl, const std::string& path);

}  // namespace tessera::obj_text
