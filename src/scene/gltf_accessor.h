// Scene input: glTF accessors (glTF 2.0 section 3.6) -> plain arrays of floats or vertex indices,
// every element checked against the bytes its buffer view holds before anything is allocated.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/gltf_document.h"
#include "scene/memory_budget.h"

namespace tessera::gltf {

// What a use of an accessor accepts: its element type (TINYGLTF_TYPE_*) and component types.
struct AccessorUse {
    std::string where;  // the JSON path that names the accessor, for messages
    int type = TINYGLTF_TYPE_VEC3;
    bool allow_float = true;
    bool allow_normalized = false;  // normalized unsigned/signed byte and short (the spec's)
    bool allow_integer = false;     // unsigned byte, short and int, not normalized (indices)
};

// The element count of accessor `index`, checked in range: what the arrays read from it will hold.
std::size_t accessor_count(const Document& doc, int index, const AccessorUse& use);

// Accessor `index` as floats, components() per element; normalized integers map to [0, 1] or
// [-1, 1] as the spec says. Sparse substitutions applied. Charges `budget` before allocating.
std::vector<float> read_floats(const Document& doc, int index, const AccessorUse& use,
                               memory::Budget& budget);

// An index accessor (unsigned byte, short or int scalars). Charges `budget` before allocating.
std::vector<std::uint32_t> read_indices(const Document& doc, int index, const AccessorUse& use,
                                        memory::Budget& budget);

// The bytes [offset, offset + length) of buffer view `index`, checked against its buffer.
std::vector<std::uint8_t> view_bytes(const Document& doc, int index, const std::string& where);

// Components of a TINYGLTF_TYPE_* (SCALAR 1 ... MAT4 16); 0 for an unknown type.
int components(int type);

}  // namespace tessera::gltf
