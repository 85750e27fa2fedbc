// The Python module: scene files and gallery scenes in, NumPy arrays out (docs/python.md). The
// arrays are views of the frame's own images (no copy), kept alive by the array that owns them;
// rendering runs with the GIL released, so other Python threads run meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/animation.h"
#include "tessera/tessera.h"

namespace py = pybind11;
using namespace tessera;

namespace {

// The outputs named by the CLI's --outputs names (docs/outputs.md).
RenderOutputs parse_outputs(const std::vector<std::string>& names, bool& rgb) {
    RenderOutputs o;
    rgb = false;
    for (const std::string& n : names) {
        if (n == "rgb")
            rgb = true;
        else if (n == "depth")
            o.depth = true;
        else if (n == "object_id")
            o.object_id = true;
        else if (n == "primitive_id")
            o.primitive_id = true;
        else if (n == "normal")
            o.normal = true;
        else
            throw Error("outputs: unknown output '" + n +
                        "' (expected rgb, depth, object_id, primitive_id, normal)");
    }
    return o;
}

// A view of `image` shaped `shape`, owned by `owner` (the frame buffer's capsule).
template <typename T, typename V>
py::array_t<T> view(V& image, std::vector<py::ssize_t> shape, const py::capsule& owner) {
    return py::array_t<T>(shape, image.data(), owner);
}

py::object stats_dict(const Stats& st) {
    return py::module_::import("json").attr("loads")(format_stats_json(st));
}

py::dict render(Renderer& renderer, const Scene& scene, const std::vector<std::string>& names) {
    bool rgb = false;
    const RenderOutputs outputs = parse_outputs(names, rgb);
    auto fb = std::make_unique<FrameBuffer>();
    {
        py::gil_scoped_release released;
        renderer.render(scene, *fb, outputs);
    }
    FrameBuffer* raw = fb.release();
    const py::capsule owner(raw, [](void* p) { delete static_cast<FrameBuffer*>(p); });
    const py::ssize_t h = raw->height, w = raw->width;
    py::dict out;
    if (rgb) out["rgb"] = view<std::uint8_t>(raw->rgba, {h, w, 4}, owner);
    if (outputs.depth) out["depth"] = view<float>(raw->eye_depth, {h, w}, owner);
    if (outputs.object_id) out["object_id"] = view<std::uint32_t>(raw->object_id, {h, w}, owner);
    if (outputs.primitive_id)
        out["primitive_id"] = view<std::uint32_t>(raw->primitive_id, {h, w}, owner);
    if (outputs.normal) out["normal"] = view<float>(raw->normal, {h, w, 3}, owner);
    return out;
}

template <typename E>
void set_enum(E& field, const std::string& name, std::optional<E> (*parse)(std::string_view),
              const char* what) {
    const std::optional<E> v = parse(name);
    if (!v) throw Error(std::string(what) + ": unknown value '" + name + "'");
    field = *v;
}

}  // namespace

PYBIND11_MODULE(_tessera, m) {
    m.doc() = "tessera: a chunked 3D raster pipeline (Brown 1999) rendering to NumPy arrays";
    py::register_exception<Error>(m, "Error", PyExc_ValueError);

    py::class_<Scene>(m, "Scene")
        .def_property_readonly("width", [](const Scene& s) { return s.width; })
        .def_property_readonly("height", [](const Scene& s) { return s.height; })
        .def_property_readonly("objects", [](const Scene& s) { return s.objects.size(); })
        .def_property(
            "threads", [](const Scene& s) { return s.options.threads; },
            [](Scene& s, int t) { s.options.threads = t; })
        .def_property(
            "chunk_size", [](const Scene& s) { return s.options.chunk_size; },
            [](Scene& s, int c) { s.options.chunk_size = c; })
        .def_property(
            "antialias", [](const Scene& s) { return std::string(to_string(s.options.antialias)); },
            [](Scene& s, const std::string& a) {
                set_enum(s.options.antialias, a, parse_antialias, "antialias");
            });

    m.def(
        "load_scene",
        [](const std::string& path, std::optional<int> width, std::optional<int> height) {
            LoadOptions lo;
            lo.width = width;
            lo.height = height;
            py::gil_scoped_release released;
            Scene s = load_scene(path, lo);
            validate(s, path);
            return s;
        },
        py::arg("path"), py::arg("width") = py::none(), py::arg("height") = py::none(),
        "Loads a scene file (docs/scene-format.md); width and height replace the file's.");
    m.def(
        "gallery_scene",
        [](const std::string& name, int width, int height) {
            std::string names;
            for (GalleryScene& g : gallery(width, height)) {
                if (g.name == name) return std::move(g.scene);
                names += (names.empty() ? "" : ", ") + g.name;
            }
            throw Error("gallery:" + name +
                        ": no gallery scene of that name (expected one of: " + names + ")");
        },
        py::arg("name"), py::arg("width") = 640, py::arg("height") = 480);

    py::class_<Animation>(m, "Animation")
        .def_readonly("frames", &Animation::frames)
        .def_readonly("fps", &Animation::fps);
    m.def("load_animation", &load_animation, py::arg("path"),
          "The scene file's \"animation\" key (one still frame when it has none).");
    m.def("scene_at_frame", &scene_at_frame, py::arg("scene"), py::arg("animation"),
          py::arg("frame"), "The scene at one frame of its animation (the camera turned).");

    py::class_<Renderer>(m, "Renderer")
        .def(py::init<>())
        .def("render", &render, py::arg("scene"),
             py::arg("outputs") = std::vector<std::string>{"rgb"},
             "Renders one frame; returns a dict of the outputs asked for as NumPy arrays.")
        .def_property_readonly("stats", [](const Renderer& r) { return stats_dict(r.stats()); });
}
