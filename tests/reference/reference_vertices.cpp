// The reference renderer's vertices: where llvmpipe reads them from (VertexSource), client-side
// arrays every frame, or buffer objects and display lists made once per scene, and the index
// sets (opaque, transparent triangles) each frame draws. The images are the same either way.
#include <algorithm>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>

#include "reference_impl.h"

namespace tessera::reference {
namespace {

const void* at_byte(std::size_t offset) { return reinterpret_cast<const void*>(offset); }

bool all_opaque(const Scene& scene, const Object& obj) {
    if (scene.materials[obj.material].alpha < 1.0f) return false;
    for (const glm::vec4& c : obj.mesh->colours)
        if (c.a < 1.0f) return false;
    return true;
}

bool textured(const Scene& scene, const Object& obj) {
    const Material& m = scene.materials[obj.material];
    return m.texture && m.sampler.mode != TextureMode::Off;
}

}  // namespace

void ReferenceRenderer::Impl::unbind_buffers() {
    if (!buffers_bound) return;
    buffers.bind_buffer(GL_ARRAY_BUFFER, 0);
    buffers.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    buffers_bound = false;
}

// Object k's vertex arrays: pointers into the mesh (client arrays), offsets into its buffer
// object, or nothing for a display list, which holds its vertices.
void ReferenceRenderer::Impl::bind_arrays(const Scene& scene, std::size_t k, VertexSource from) {
    if (from == VertexSource::DisplayLists) return;
    const Object& obj = scene.objects[k];
    const Mesh& mesh = *obj.mesh;
    const void *positions, *normals = nullptr, *vertex_colour = nullptr, *texcoords = nullptr;
    GLsizei stride = 0;  // client arrays: each attribute packed on its own
    if (from == VertexSource::ClientArrays) {
        unbind_buffers();
        positions = mesh.positions.data();
        if (!mesh.normals.empty()) normals = mesh.normals.data();
        vertex_colour = vertex_colours(scene, obj, colours);
        if (textured(scene, obj)) texcoords = mesh.texcoords.data();
    } else {
        const GpuObject& g = gpu[k];
        buffers.bind_buffer(GL_ARRAY_BUFFER, g.vertex_buffer);
        buffers.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, g.index_buffer);
        buffers_bound = true;
        stride = g.stride;
        positions = at_byte(0);
        if (g.has_normals) normals = at_byte(g.normals_at);
        if (g.has_colours) vertex_colour = at_byte(g.colours_at);
        if (g.has_texcoords) texcoords = at_byte(g.texcoords_at);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, stride, positions);
    if (normals) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, stride, normals);
    } else {
        glDisableClientState(GL_NORMAL_ARRAY);
    }
    if (vertex_colour) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, stride, vertex_colour);
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    if (texcoords) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, stride, texcoords);
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
}

// Copies every object's geometry into GL: one vertex buffer (GpuObject: interleaved) and one
// index buffer (opaque triangles, then transparent ones) per object; or one display list per
// object and triangle set, compiled from the client arrays. Buffers and lists can be held at
// once (bench_sources). Needs the frame's size (setup_frame): a per-primitive level of detail is
// compiled into the list.
void ReferenceRenderer::Impl::upload(const Scene& scene, VertexSource from) {
    if (uploaded != &scene) {
        release();
        buffers.load();
        gpu.resize(scene.objects.size());
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            GpuObject& g = gpu[k];
            select_triangles(scene, scene.objects[k], false, g.indices);
            g.opaque_count = g.indices.size();
            select_triangles(scene, scene.objects[k], true, transparent_indices);
            g.indices.insert(g.indices.end(), transparent_indices.begin(),
                             transparent_indices.end());
        }
        uploaded = &scene;
    }
    const bool lists = from == VertexSource::DisplayLists;
    if (from == VertexSource::ClientArrays || (lists ? lists_made : buffers_made)) return;
    ambient_sum = scene_ambient(scene);  // the unlit vertex colours hold it
    cam = gl_camera(scene.camera);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& obj = scene.objects[k];
        const Mesh& mesh = *obj.mesh;
        GpuObject& g = gpu[k];
        if (lists) {
            bind_arrays(scene, k, VertexSource::ClientArrays);
            const auto compile = [&](const GLuint* first, std::size_t count) -> GLuint {
                if (count == 0) return 0;
                const GLuint list = glGenLists(1);
                glNewList(list, GL_COMPILE);
                draw_triangles(scene, obj, first, first, count);
                glEndList();
                return list;
            };
            g.opaque_list = compile(g.indices.data(), g.opaque_count);
            g.transparent_list =
                compile(g.indices.data() + g.opaque_count, g.indices.size() - g.opaque_count);
            continue;
        }
        const glm::vec4* vertex_colour = vertex_colours(scene, obj, colours);
        const std::size_t n = mesh.positions.size();
        g.has_normals = !mesh.normals.empty();
        g.has_colours = vertex_colour != nullptr;
        g.has_texcoords = textured(scene, obj);
        std::size_t floats = 3;
        g.normals_at = floats * sizeof(float);
        if (g.has_normals) floats += 3;
        g.colours_at = floats * sizeof(float);
        if (g.has_colours) floats += 4;
        g.texcoords_at = floats * sizeof(float);
        if (g.has_texcoords) floats += 2;
        g.stride = static_cast<GLsizei>(floats * sizeof(float));
        interleaved.resize(n * floats);
        for (std::size_t i = 0; i < n; ++i) {
            float* v = interleaved.data() + i * floats;
            const auto put = [&v](const float* attribute, int count) {
                v = std::copy_n(attribute, count, v);
            };
            put(glm::value_ptr(mesh.positions[i]), 3);
            if (g.has_normals) put(glm::value_ptr(mesh.normals[i]), 3);
            if (g.has_colours) put(glm::value_ptr(vertex_colour[i]), 4);
            if (g.has_texcoords) put(glm::value_ptr(mesh.texcoords[i]), 2);
        }
        buffers.gen_buffers(1, &g.vertex_buffer);
        buffers.gen_buffers(1, &g.index_buffer);
        buffers_bound = true;
        buffers.bind_buffer(GL_ARRAY_BUFFER, g.vertex_buffer);
        buffers.buffer_data(GL_ARRAY_BUFFER,
                            static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                            interleaved.data(), GL_STATIC_DRAW);
        buffers.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, g.index_buffer);
        if (n <= 65536) {
            g.index_type = GL_UNSIGNED_SHORT;
            short_indices.assign(g.indices.begin(), g.indices.end());
            buffers.buffer_data(GL_ELEMENT_ARRAY_BUFFER,
                                static_cast<GLsizeiptr>(short_indices.size() * sizeof(GLushort)),
                                short_indices.data(), GL_STATIC_DRAW);
        } else {
            buffers.buffer_data(GL_ELEMENT_ARRAY_BUFFER,
                                static_cast<GLsizeiptr>(g.indices.size() * sizeof(GLuint)),
                                g.indices.data(), GL_STATIC_DRAW);
        }
    }
    unbind_buffers();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw Error(fmt::format("reference: GL error 0x{:x} in upload", err));
    (lists ? lists_made : buffers_made) = true;
}

// Deletes the buffers and lists of upload (the context is current).
void ReferenceRenderer::Impl::release() {
    unbind_buffers();
    for (GpuObject& g : gpu) {
        if (g.vertex_buffer) buffers.delete_buffers(1, &g.vertex_buffer);
        if (g.index_buffer) buffers.delete_buffers(1, &g.index_buffer);
        if (g.opaque_list) glDeleteLists(g.opaque_list, 1);
        if (g.transparent_list) glDeleteLists(g.transparent_list, 1);
    }
    gpu.clear();
    uploaded = nullptr;
    buffers_made = lists_made = false;
    // Cube maps are the frame's, like its geometry: no later scene finds one at the same address.
    for (auto& entry : cube_textures) glDeleteTextures(1, &entry.second);
    cube_textures.clear();
}

// Whether object k has transparent triangles to draw after the opaque ones. From client arrays
// the vertex alphas are looked at (no triangle is selected for an opaque object); the index sets
// of upload know.
bool ReferenceRenderer::Impl::has_transparent(const Scene& scene, std::size_t k) const {
    if (source == VertexSource::ClientArrays) return !all_opaque(scene, scene.objects[k]);
    return gpu[k].indices.size() > gpu[k].opaque_count;
}

// Object k's opaque or transparent triangles. From client arrays the index lists are the mesh's
// own (an opaque object) or selected this frame, as an application without buffers would do.
TriangleSet ReferenceRenderer::Impl::triangle_set(const Scene& scene, std::size_t k,
                                                  bool transparent) {
    TriangleSet set;
    if (source == VertexSource::ClientArrays) {
        const Object& obj = scene.objects[k];
        const bool opaque = all_opaque(scene, obj);
        if (opaque && transparent) return set;
        if (opaque) {
            static_assert(sizeof(Triangle) == 3 * sizeof(GLuint));
            set.cpu = reinterpret_cast<const GLuint*>(obj.mesh->triangles.data());
            set.count = obj.mesh->triangles.size() * 3;
        } else {
            std::vector<GLuint>& out = transparent ? transparent_indices : opaque_indices;
            select_triangles(scene, obj, transparent, out);
            set.cpu = out.data();
            set.count = out.size();
        }
        set.gl = set.cpu;
        return set;
    }
    const GpuObject& g = gpu[k];
    const std::size_t first = transparent ? g.opaque_count : 0;
    set.cpu = g.indices.data() + first;
    set.type = g.index_type;
    set.gl = at_byte(first * (g.index_type == GL_UNSIGNED_SHORT ? 2 : 4));
    set.count = transparent ? g.indices.size() - g.opaque_count : g.opaque_count;
    if (source == VertexSource::DisplayLists)
        set.list = transparent ? g.transparent_list : g.opaque_list;
    return set;
}

void ReferenceRenderer::Impl::draw_set(const Scene& scene, const Object& obj,
                                       const TriangleSet& set) {
    if (set.list != 0) {
        glCallList(set.list);
        return;
    }
    draw_triangles(scene, obj, set.cpu, set.gl, set.count, set.type);
}

}  // namespace tessera::reference
