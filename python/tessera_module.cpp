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

#include "scene/mesh_build.h"
#include "tessera/animation.h"
#include "tessera/tessera.h"

namespace py = pybind11;
using namespace tessera;

namespace {

// The outputs named by the CLI's --outputs names (docs/outputs.md).
OutputList outputs_named(const std::vector<std::string>& names) {
    OutputList list;
    list.rgb = false;
    for (const std::string& n : names)
        if (!add_output(list, n)) throw Error("outputs: " + unknown_output(n));
    return list;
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
    const OutputList list = outputs_named(names);
    const bool rgb = list.rgb;
    const RenderOutputs& outputs = list.extra;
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
    if (outputs.coverage) {
        out["coverage_object"] = view<std::uint32_t>(raw->coverage_object, {h, w, 2}, owner);
        out["coverage"] = view<float>(raw->coverage, {h, w, 2}, owner);
    }
    if (outputs.normal) out["normal"] = view<float>(raw->normal, {h, w, 3}, owner);
    return out;
}

// Renders one frame and writes its outputs' files as the CLI does for `-o path`; returns the
// paths written.
std::vector<std::string> render_to_files(Renderer& renderer, const Scene& scene,
                                         const std::string& path,
                                         const std::vector<std::string>& names) {
    const OutputList list = outputs_named(names);
    py::gil_scoped_release released;
    FrameBuffer fb;
    renderer.render(scene, fb, list.extra);
    return write_outputs(fb, scene, list, path);
}

std::vector<std::string> output_files(const Scene& scene, const std::string& path,
                                      const std::vector<std::string>& names) {
    return output_paths(scene, outputs_named(names), path);
}

template <typename E>
void set_enum(E& field, const std::string& name, std::optional<E> (*parse)(std::string_view),
              const char* what) {
    const std::optional<E> v = parse(name);
    if (!v) throw Error(std::string(what) + ": unknown value '" + name + "'");
    field = *v;
}

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>;

// A new scene with a look-at camera on +Z, an ambient and a directional light: somewhere to add
// meshes from NumPy.
Scene new_scene(int width, int height) {
    Scene s;
    s.width = width;
    s.height = height;
    s.camera =
        look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, float(width) / float(height), 0.1f, 100.0f);
    Light ambient{LightType::Ambient};
    ambient.colour = glm::vec3(0.2f);
    Light sun{LightType::Directional};
    sun.direction = glm::vec3(-0.4f, -0.6f, -1.0f);
    s.lights = {ambient, sun};
    return s;
}

glm::vec3 vec3(const std::array<float, 3>& a) { return {a[0], a[1], a[2]}; }

// An (n, k) array's rows, checked; `what` names it in messages.
void check_rows(const py::buffer_info& b, py::ssize_t k, const char* what) {
    if (b.ndim != 2 || b.shape[1] != k)
        throw Error(std::string("add_mesh: ") + what + " must be an (n, " + std::to_string(k) +
                    ") array");
}

// Adds a mesh as a new object (its own material, of colour `colour`); returns its object ID
// (1-based, as the object_id output names it).
std::size_t add_mesh(Scene& s, const FloatArray& positions, const IndexArray& triangles,
                     const std::optional<FloatArray>& normals,
                     const std::optional<FloatArray>& transform, const std::array<float, 3>& colour,
                     const std::string& name) {
    const py::buffer_info p = positions.request(), t = triangles.request();
    check_rows(p, 3, "positions");
    check_rows(t, 3, "triangles");
    auto mesh = std::make_shared<Mesh>();
    const float* pv = static_cast<const float*>(p.ptr);
    for (py::ssize_t i = 0; i < p.shape[0]; ++i)
        mesh->positions.emplace_back(pv[3 * i], pv[3 * i + 1], pv[3 * i + 2]);
    const std::uint32_t* tv = static_cast<const std::uint32_t*>(t.ptr);
    for (py::ssize_t i = 0; i < t.shape[0]; ++i)
        mesh->triangles.push_back({{tv[3 * i], tv[3 * i + 1], tv[3 * i + 2]}});
    for (const Triangle& tri : mesh->triangles)
        for (const std::uint32_t v : tri.v)
            if (v >= mesh->positions.size())
                throw Error("add_mesh: triangles: vertex index " + std::to_string(v) +
                            " is out of range (" + std::to_string(mesh->positions.size()) +
                            " positions)");
    if (normals) {
        const py::buffer_info n = normals->request();
        check_rows(n, 3, "normals");
        if (n.shape[0] != p.shape[0])
            throw Error("add_mesh: normals must have as many rows as positions");
        const float* nv = static_cast<const float*>(n.ptr);
        for (py::ssize_t i = 0; i < n.shape[0]; ++i)
            mesh->normals.push_back(
                glm::normalize(glm::vec3(nv[3 * i], nv[3 * i + 1], nv[3 * i + 2])));
    } else {
        compute_smooth_normals(*mesh);
    }
    Object o;
    o.name = name;
    o.mesh = std::move(mesh);
    if (transform) {
        const py::buffer_info m = transform->request();
        if (m.ndim != 2 || m.shape[0] != 4 || m.shape[1] != 4)
            throw Error("add_mesh: transform must be a 4x4 array");
        // NumPy's rows are the matrix's rows (x' = M @ x); glm indexes [column][row].
        const float* mv = static_cast<const float*>(m.ptr);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) o.transform[c][r] = mv[4 * r + c];
    }
    Material mat;
    mat.name = name;
    mat.od = vec3(colour);
    s.materials.push_back(mat);
    o.material = static_cast<std::uint32_t>(s.materials.size() - 1);
    s.objects.push_back(std::move(o));
    try {
        validate(s, "scene");
    } catch (const Error&) {  // the scene stays as it was
        s.objects.pop_back();
        s.materials.pop_back();
        throw;
    }
    return s.objects.size();
}

}  // namespace

PYBIND11_MODULE(_tessera, m) {
    m.doc() = "tessera: a chunked 3D raster pipeline (Brown 1999) rendering to NumPy arrays";
    py::register_exception<Error>(m, "Error", PyExc_ValueError);

    py::class_<Scene>(m, "Scene")
        .def(py::init(&new_scene), py::arg("width") = 640, py::arg("height") = 480,
             "An empty scene: a look-at camera at (0, 0, 5) towards the origin, an ambient and "
             "a directional light.")
        .def(
            "look_at",
            [](Scene& s, std::array<float, 3> eye, std::array<float, 3> target,
               std::array<float, 3> up, float fovy, float near, float far) {
                s.camera = look_at(vec3(eye), vec3(target), vec3(up), fovy,
                                   float(s.width) / float(s.height), near, far);
                validate(s, "scene");
            },
            py::arg("eye"), py::arg("target"), py::arg("up") = std::array<float, 3>{0, 1, 0},
            py::arg("fovy") = 45.0f, py::arg("near") = 0.1f, py::arg("far") = 100.0f)
        .def("add_mesh", &add_mesh, py::arg("positions"), py::arg("triangles"),
             py::arg("normals") = py::none(), py::arg("transform") = py::none(),
             py::arg("colour") = std::array<float, 3>{0.8f, 0.8f, 0.8f}, py::arg("name") = "",
             "Adds a mesh from arrays (positions (n, 3) float, triangles (m, 3) int, "
             "counter-clockwise from the front; normals (n, 3) or smooth ones; a 4x4 object "
             "transform); returns its object ID.")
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
            "counters", [](const Scene& s) { return s.options.counters; },
            [](Scene& s, bool c) { s.options.counters = c; })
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
        "load_model",
        [](const std::string& path, int width, int height, const std::string& view,
           const std::string& up) {
            ModelSceneOptions o;
            o.width = width;
            o.height = height;
            const std::optional<ModelView> v = parse_model_view(view);
            if (!v) throw Error("load_model: view: unknown view '" + view + "'");
            o.view = *v;
            if (up != "y" && up != "z") throw Error("load_model: up: '" + up + "' is not y or z");
            o.up = up == "z" ? UpAxis::Z : UpAxis::Y;
            py::gil_scoped_release released;
            Scene s = load_model_scene(path, o);
            validate(s, path);
            return s;
        },
        py::arg("path"), py::arg("width") = 800, py::arg("height") = 600,
        py::arg("view") = "three-quarter", py::arg("up") = "y",
        "A scene around a bare model file (.obj, .gltf, .glb), framed as `tessera render "
        "model.glb --view VIEW --up UP` frames it.");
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
    m.def(
        "model_turntable",
        [](const Scene& scene, int frames, const std::string& up) {
            if (up != "y" && up != "z")
                throw Error("model_turntable: up: '" + up + "' is not y or z");
            return model_turntable(scene, frames,
                                   up == "z" ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0));
        },
        py::arg("scene"), py::arg("frames"), py::arg("up") = "y",
        "A model turned once round its up axis in `frames` frames, camera and lights fixed "
        "(tessera render --turntable; docs/frames.md).");
    m.def("scene_at_frame", &scene_at_frame, py::arg("scene"), py::arg("animation"),
          py::arg("frame"), "The scene at one frame of its animation (camera and objects moved).");

    m.def("output_files", &output_files, py::arg("scene"), py::arg("path"),
          py::arg("outputs") = std::vector<std::string>{"rgb"},
          "The files Renderer.render_to_files (and tessera render -o PATH) writes for these "
          "outputs, in order.");

    py::class_<Renderer>(m, "Renderer")
        .def(py::init<>())
        .def("render", &render, py::arg("scene"),
             py::arg("outputs") = std::vector<std::string>{"rgb"},
             "Renders one frame; returns a dict of the outputs asked for as NumPy arrays.")
        .def("render_to_files", &render_to_files, py::arg("scene"), py::arg("path"),
             py::arg("outputs") = std::vector<std::string>{"rgb"},
             "Renders one frame and writes the files `tessera render -o PATH --outputs ...` "
             "writes (each atomically); returns their paths.")
        .def_property_readonly("stats", [](const Renderer& r) { return stats_dict(r.stats()); });
}
