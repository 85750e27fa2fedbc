// The outputs' list, their files' names, and the 16-bit PNG encodings of depth and object IDs
// (docs/outputs.md). The values themselves come from Renderer::render.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tessera/error.h"
#include "tessera/output_files.h"

namespace tessera {
namespace {

constexpr const char* kNames = "rgb, depth, object_id, primitive_id, normal, coverage";

std::vector<std::size_t> shape(const FrameBuffer& fb, std::size_t channels = 1) {
    std::vector<std::size_t> s{static_cast<std::size_t>(fb.height),
                               static_cast<std::size_t>(fb.width)};
    if (channels > 1) s.push_back(channels);
    return s;
}

// Eye depth over the camera's depth range [near, far] to 1 .. 65535, linearly, rounded; 0 where
// nothing was drawn. A preview a PNG viewer shows: the .npy holds the values.
std::vector<std::uint16_t> depth_png(const FrameBuffer& fb, const Scene& scene) {
    const double near = double(scene.camera.prp.z) - scene.camera.front;
    const double far = double(scene.camera.prp.z) - scene.camera.back;
    std::vector<std::uint16_t> out(fb.eye_depth.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double d = fb.eye_depth[i];
        if (std::isinf(d)) {
            out[i] = 0;
            continue;
        }
        const double t = std::clamp((d - near) / (far - near), 0.0, 1.0);
        out[i] = static_cast<std::uint16_t>(1 + std::lround(t * 65534.0));
    }
    return out;
}

// Object IDs are exact in a 16-bit PNG while the scene has fewer than 65,536 objects; else only
// the .npy holds them.
bool object_ids_fit_png(const Scene& scene) {
    return scene.objects.size() <= std::numeric_limits<std::uint16_t>::max();
}

}  // namespace

bool add_output(OutputList& list, const std::string& name) {
    if (name == "rgb")
        list.rgb = true;
    else if (name == "depth")
        list.extra.depth = true;
    else if (name == "object_id")
        list.extra.object_id = true;
    else if (name == "primitive_id")
        list.extra.primitive_id = true;
    else if (name == "normal")
        list.extra.normal = true;
    else if (name == "coverage")
        list.extra.coverage = true;
    else
        return false;
    return true;
}

std::string unknown_output(const std::string& name) {
    return fmt::format("unknown output '{}' (expected a list of: {})", name, kNames);
}

OutputList parse_outputs(const std::string& list, const std::string& what) {
    OutputList out;
    if (list.empty()) return out;
    out.rgb = false;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        if (!add_output(out, name)) throw Error(what + ": " + unknown_output(name));
        start = comma + 1;
    }
    return out;
}

std::string output_path(const std::string& path, const std::string& name, const std::string& ext) {
    std::string base = path;
    if (base.size() >= 4) {
        std::string tail = base.substr(base.size() - 4);
        std::transform(tail.begin(), tail.end(), tail.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        if (tail == ".png") base.resize(base.size() - 4);
    }
    return base + "." + name + ext;
}

std::vector<std::string> output_paths(const Scene& scene, const OutputList& list,
                                      const std::string& path) {
    std::vector<std::string> out;
    if (list.rgb) out.push_back(path);
    if (list.extra.depth) {
        out.push_back(output_path(path, "depth", ".npy"));
        out.push_back(output_path(path, "depth", ".png"));
        out.push_back(output_path(path, "depth", ".exr"));
    }
    if (list.extra.object_id) {
        out.push_back(output_path(path, "object_id", ".npy"));
        if (object_ids_fit_png(scene)) out.push_back(output_path(path, "object_id", ".png"));
    }
    if (list.extra.primitive_id) out.push_back(output_path(path, "primitive_id", ".npy"));
    if (list.extra.normal) out.push_back(output_path(path, "normal", ".npy"));
    if (list.extra.coverage) {
        out.push_back(output_path(path, "coverage_object", ".npy"));
        out.push_back(output_path(path, "coverage", ".npy"));
    }
    return out;
}

std::vector<std::string> write_outputs(const FrameBuffer& fb, const Scene& scene,
                                       const OutputList& list, const std::string& path) {
    std::vector<std::string> written;
    if (list.rgb) {
        write_png(fb, path);
        written.push_back(path);
    }
    const auto npy = [&](const std::string& name, const char* descr, const auto& image,
                         std::size_t channels) {
        const std::string p = output_path(path, name, ".npy");
        write_npy(p, descr, shape(fb, channels), image.data(), image.size() * sizeof(image[0]));
        written.push_back(p);
    };
    if (list.extra.depth) {
        npy("depth", "<f4", fb.eye_depth, 1);
        const std::string p = output_path(path, "depth", ".png");
        write_png16(p, fb.width, fb.height, 1, depth_png(fb, scene).data());
        written.push_back(p);
        const std::string e = output_path(path, "depth", ".exr");
        write_exr(e, fb.width, fb.height, {"Z"}, fb.eye_depth.data());
        written.push_back(e);
    }
    if (list.extra.object_id) {
        npy("object_id", "<u4", fb.object_id, 1);
        if (object_ids_fit_png(scene)) {
            std::vector<std::uint16_t> ids(fb.object_id.begin(), fb.object_id.end());
            const std::string p = output_path(path, "object_id", ".png");
            write_png16(p, fb.width, fb.height, 1, ids.data());
            written.push_back(p);
        }
    }
    if (list.extra.primitive_id) npy("primitive_id", "<u4", fb.primitive_id, 1);
    if (list.extra.normal) npy("normal", "<f4", fb.normal, 3);
    if (list.extra.coverage) {
        npy("coverage_object", "<u4", fb.coverage_object, 2);
        npy("coverage", "<f4", fb.coverage, 2);
    }
    return written;
}

}  // namespace tessera
