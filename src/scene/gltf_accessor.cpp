// Scene input: glTF accessors -> arrays. A count from the file is never trusted: each element's
// last byte is checked to lie inside its buffer view, and each view inside its buffer, before the
// array is allocated; sparse indices are checked against the count.
#include "scene/gltf_accessor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/limits.h"
#include "tessera/error.h"

namespace tessera::gltf {
namespace {

[[noreturn]] void fail(const Document& doc, int index, const AccessorUse& use,
                       const std::string& what) {
    throw Error(fmt::format("{}: accessors[{}] ({}): {}", doc.path, index, use.where, what));
}

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

const char* component_name(int c) {
    switch (c) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "unknown";
    }
}

// A run of elements in a buffer: `count` elements of `size` bytes, `stride` apart from `data`.
struct Run {
    const std::uint8_t* data = nullptr;
    std::size_t stride = 0;
};

// Buffer view `view`'s bytes, the view checked against its buffer; "" or the problem in `why`.
const std::uint8_t* view_data(const Document& doc, int view, std::size_t* length,
                              std::string* why) {
    const auto& views = doc.model.bufferViews;
    if (view < 0 || static_cast<std::size_t>(view) >= views.size()) {
        *why = fmt::format("bufferView {} does not exist (the file has {})", view, views.size());
        return nullptr;
    }
    const tinygltf::BufferView& bv = views[static_cast<std::size_t>(view)];
    const auto& buffers = doc.model.buffers;
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= buffers.size()) {
        *why = fmt::format("bufferViews[{}] names buffer {}, the file has {}", view, bv.buffer,
                           buffers.size());
        return nullptr;
    }
    if (bv.extensions.count("EXT_meshopt_compression") ||
        bv.extensions.count("KHR_meshopt_compression")) {
        *why = fmt::format("bufferViews[{}] is compressed (meshopt), which tessera does not decode",
                           view);
        return nullptr;
    }
    const std::vector<unsigned char>& data = buffers[static_cast<std::size_t>(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
        *why = fmt::format(
            "bufferViews[{}] (bytes {} to {}) runs past the end of buffers[{}] ({} bytes)", view,
            bv.byteOffset, static_cast<std::uint64_t>(bv.byteOffset) + bv.byteLength, bv.buffer,
            data.size());
        return nullptr;
    }
    *length = bv.byteLength;
    return data.data() + bv.byteOffset;
}

// Checks that `count` elements of `size` bytes, `stride` apart, starting `offset` bytes into
// buffer view `view`, lie inside it; returns where they start.
Run checked_run(const Document& doc, int index, const AccessorUse& use, int view,
                std::uint64_t offset, std::uint64_t stride, std::uint64_t count, std::uint64_t size,
                const char* what) {
    std::size_t length = 0;
    std::string why;
    const std::uint8_t* base = view_data(doc, view, &length, &why);
    if (!base) fail(doc, index, use, fmt::format("{}: {}", what, why));
    // count <= 2^31 and stride <= 2^32 keep the product inside 64 bits.
    const std::uint64_t end = offset + stride * (count - 1) + size;
    if (offset > length || end > length)
        fail(doc, index, use,
             fmt::format("{}: {} elements of {} bytes, {} apart from byte {}, need {} bytes but "
                         "bufferViews[{}] has {}",
                         what, count, size, stride, offset, end, view, length));
    return {base + offset, static_cast<std::size_t>(stride)};
}

float component(const std::uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? p[0] / 255.0f : static_cast<float>(p[0]);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(v / 127.0f, -1.0f) : static_cast<float>(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0f : static_cast<float>(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0f, -1.0f) : static_cast<float>(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return static_cast<float>(v);
        }
    }
    return 0.0f;
}

std::uint32_t index_at(const std::uint8_t* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

const tinygltf::Accessor& accessor(const Document& doc, int index, const AccessorUse& use) {
    const auto& all = doc.model.accessors;
    if (index < 0 || static_cast<std::size_t>(index) >= all.size())
        throw Error(fmt::format("{}: {}: accessor {} does not exist (the file has {})", doc.path,
                                use.where, index, all.size()));
    return all[static_cast<std::size_t>(index)];
}

// The checks every read shares: element type, component type, count. Returns the accessor.
const tinygltf::Accessor& checked(const Document& doc, int index, const AccessorUse& use) {
    const tinygltf::Accessor& a = accessor(doc, index, use);
    if (a.type != use.type)
        fail(doc, index, use,
             fmt::format("type {}, expected {}", type_name(a.type), type_name(use.type)));
    const int c = a.componentType;
    const bool is_float = c == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool small_int =
        c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
        c == TINYGLTF_COMPONENT_TYPE_SHORT || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    const bool index_int = c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                           c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    const bool ok = (use.allow_float && is_float) ||
                    (use.allow_normalized && small_int && a.normalized) ||
                    (use.allow_integer && index_int && !a.normalized);
    if (!ok)
        fail(doc, index, use,
             fmt::format("componentType {}{} is not allowed here", component_name(c),
                         a.normalized ? " (normalized)" : ""));
    if (a.count == 0) fail(doc, index, use, "count is 0");
    if (a.count > kMaxMeshVertices)
        fail(doc, index, use, fmt::format("count {} is more than {}", a.count, kMaxMeshVertices));
    return a;
}

// Calls put(element, pointer to its first component) for the accessor's elements, the dense
// part first and the sparse substitutions after, every byte checked first.
template <typename Put>
void for_each_element(const Document& doc, int index, const AccessorUse& use,
                      const tinygltf::Accessor& a, Put put) {
    const int n = components(a.type);
    const std::uint64_t size = static_cast<std::uint64_t>(n) * component_size(a.componentType);
    if (a.bufferView >= 0) {
        std::uint64_t stride = size;
        if (static_cast<std::size_t>(a.bufferView) < doc.model.bufferViews.size()) {
            const std::size_t s =
                doc.model.bufferViews[static_cast<std::size_t>(a.bufferView)].byteStride;
            if (s != 0) {
                if (s < size || s > 252)
                    fail(doc, index, use,
                         fmt::format("bufferViews[{}].byteStride {} is not in {}..252",
                                     a.bufferView, s, size));
                stride = s;
            }
        }
        const Run run = checked_run(doc, index, use, a.bufferView, a.byteOffset, stride, a.count,
                                    size, "the elements");
        for (std::size_t i = 0; i < a.count; ++i) put(i, run.data + i * run.stride);
    }
    if (!a.sparse.isSparse) return;
    const auto& sp = a.sparse;
    if (sp.count <= 0 || static_cast<std::size_t>(sp.count) > a.count)
        fail(doc, index, use,
             fmt::format("sparse.count {} is not in 1..{} (the accessor's count)", sp.count,
                         a.count));
    const int ic = sp.indices.componentType;
    if (ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(doc, index, use,
             fmt::format("sparse.indices.componentType {} is not an unsigned "
                         "integer type",
                         component_name(ic)));
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
        fail(doc, index, use, "a sparse byteOffset is negative");
    const auto count = static_cast<std::uint64_t>(sp.count);
    const std::uint64_t isize = static_cast<std::uint64_t>(component_size(ic));
    const Run indices = checked_run(doc, index, use, sp.indices.bufferView,
                                    static_cast<std::uint64_t>(sp.indices.byteOffset), isize, count,
                                    isize, "sparse.indices");
    const Run values = checked_run(doc, index, use, sp.values.bufferView,
                                   static_cast<std::uint64_t>(sp.values.byteOffset), size, count,
                                   size, "sparse.values");
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t i = index_at(indices.data + k * indices.stride, ic);
        if (i >= a.count)
            fail(doc, index, use,
                 fmt::format("sparse index {} is out of range (count {})", i, a.count));
        put(i, values.data + k * values.stride);
    }
}

}  // namespace

int components(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

std::size_t accessor_count(const Document& doc, int index, const AccessorUse& use) {
    return checked(doc, index, use).count;
}

std::vector<float> read_floats(const Document& doc, int index, const AccessorUse& use,
                               memory::Budget& budget) {
    const tinygltf::Accessor& a = checked(doc, index, use);
    const int n = components(a.type);
    // Every byte checked before anything is allocated: the count may be a lie.
    for_each_element(doc, index, use, a, [](std::size_t, const std::uint8_t*) {});
    budget.charge(static_cast<std::uint64_t>(a.count) * n * sizeof(float),
                  [&] { return fmt::format("{}: accessors[{}]", doc.path, index); });
    // Without a buffer view, the elements are zeros (the spec's rule, for sparse accessors).
    std::vector<float> out(a.count * static_cast<std::size_t>(n), 0.0f);
    const int c = a.componentType;
    for_each_element(doc, index, use, a, [&](std::size_t i, const std::uint8_t* p) {
        const int step = component_size(c);
        for (int k = 0; k < n; ++k)
            out[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(k)] =
                component(p + k * step, c, a.normalized);
    });
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            fail(doc, index, use,
                 fmt::format("element {} has a component that is not finite", i / n));
    return out;
}

std::vector<std::uint32_t> read_indices(const Document& doc, int index, const AccessorUse& use,
                                        memory::Budget& budget) {
    const tinygltf::Accessor& a = checked(doc, index, use);
    for_each_element(doc, index, use, a, [](std::size_t, const std::uint8_t*) {});
    budget.charge(static_cast<std::uint64_t>(a.count) * sizeof(std::uint32_t),
                  [&] { return fmt::format("{}: accessors[{}]", doc.path, index); });
    std::vector<std::uint32_t> out(a.count, 0);
    for_each_element(doc, index, use, a, [&](std::size_t i, const std::uint8_t* p) {
        out[i] = index_at(p, a.componentType);
    });
    return out;
}

std::vector<std::uint8_t> view_bytes(const Document& doc, int index, const std::string& where) {
    std::size_t length = 0;
    std::string why;
    const std::uint8_t* data = view_data(doc, index, &length, &why);
    if (!data) throw Error(fmt::format("{}: {}: {}", doc.path, where, why));
    return std::vector<std::uint8_t>(data, data + length);
}

}  // namespace tessera::gltf
