// Scene input: glTF materials -> tessera materials. pbrMetallicRoughness becomes Strauss's model
// (section 1.8), the one tessera model whose parameters are a metalness and a perceptual
// smoothness, as glTF's are; the base colour is Od, its texture modulates the lit colour.
#include "scene/gltf_material.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene/gltf_accessor.h"
#include "tessera/error.h"

namespace tessera::gltf {
namespace {

namespace fs = std::filesystem;

float clamp01(double v) {
    return std::isfinite(v) ? static_cast<float>(std::clamp(v, 0.0, 1.0)) : 0.0f;
}

Sampler to_sampler(const tinygltf::Sampler& s) {
    Sampler out;
    // tessera always samples a mip chain; glTF's filters choose how far it reaches for it. An
    // unstated filter is trilinear, as viewers default.
    switch (s.minFilter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            out.filter = TextureFilter::Nearest;
            break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            out.filter = TextureFilter::Bilinear;
            break;
        default: out.filter = TextureFilter::Trilinear; break;
    }
    if (s.minFilter == -1 && s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
        out.filter = TextureFilter::Nearest;
    const auto wrap = [](int w) {
        switch (w) {
            case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::Clamp;
            case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::Mirror;
            default: return TextureWrap::Repeat;
        }
    };
    out.wrap_s = wrap(s.wrapS);
    out.wrap_t = wrap(s.wrapT);
    out.mode = TextureMode::Blend;
    return out;
}

// KHR_texture_transform's matrix: translation * rotation * scale, applied to (u, v, 1) with v down.
glm::mat3 texture_transform(const tinygltf::Value& ext, int* texcoord) {
    glm::vec2 offset(0.0f), scale(1.0f);
    float rotation = 0.0f;
    const auto vec2 = [&](const char* key, glm::vec2& out) {
        if (!ext.Has(key)) return;
        const tinygltf::Value& v = ext.Get(key);
        if (v.IsArray() && v.ArrayLen() == 2 && v.Get(0).IsNumber() && v.Get(1).IsNumber())
            out = glm::vec2(static_cast<float>(v.Get(0).GetNumberAsDouble()),
                            static_cast<float>(v.Get(1).GetNumberAsDouble()));
    };
    vec2("offset", offset);
    vec2("scale", scale);
    if (ext.Has("rotation") && ext.Get("rotation").IsNumber())
        rotation = static_cast<float>(ext.Get("rotation").GetNumberAsDouble());
    if (ext.Has("texCoord") && ext.Get("texCoord").IsNumber())
        *texcoord = ext.Get("texCoord").GetNumberAsInt();
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Column-major, as glm stores it: the extension's own matrices, multiplied out.
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

}  // namespace

glm::vec3 encode_srgb(glm::vec3 c) {
    for (int k = 0; k < 3; ++k) {
        const float x = std::clamp(c[k], 0.0f, 1.0f);
        c[k] = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
    }
    return c;
}

const MaterialInfo& MaterialReader::get(int index, const std::string& where) {
    if (index < -1 || index >= static_cast<int>(doc_.model.materials.size()))
        throw Error(fmt::format("{}: {}.material: material {} does not exist (the file has {})",
                                doc_.path, where, index, doc_.model.materials.size()));
    auto it = materials_.find(index);
    if (it == materials_.end()) it = materials_.emplace(index, read(index)).first;
    return it->second;
}

MaterialInfo MaterialReader::read(int index) {
    MaterialInfo info;
    Material& m = info.material;
    m.model = LightingModel::Strauss;
    if (index < 0) {  // the spec's default: white, fully metallic, fully rough
        m.name = "default";
        m.od = glm::vec3(1.0f);
        m.metalness = 1.0f;
        m.smoothness = 0.0f;
        return info;
    }
    const tinygltf::Material& g = doc_.model.materials[static_cast<std::size_t>(index)];
    const std::string where = fmt::format("materials[{}]", index);
    const auto fail = [&](const std::string& key, const std::string& what) {
        throw Error(fmt::format("{}: {}.{}: {}", doc_.path, where, key, what));
    };
    m.name = g.name.empty() ? where : g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    glm::vec4 base(1.0f);
    if (!pbr.baseColorFactor.empty()) {
        if (pbr.baseColorFactor.size() != 4)
            fail("pbrMetallicRoughness.baseColorFactor", "expected 4 numbers");
        for (int k = 0; k < 4; ++k) {
            const double v = pbr.baseColorFactor[static_cast<std::size_t>(k)];
            if (!std::isfinite(v)) fail("pbrMetallicRoughness.baseColorFactor", "not finite");
            base[k] = clamp01(v);
        }
    }
    info.base_colour = glm::vec3(base);
    m.od = encode_srgb(glm::vec3(base));
    if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
        fail("pbrMetallicRoughness", "metallicFactor or roughnessFactor is not finite");
    m.metalness = clamp01(pbr.metallicFactor);
    m.smoothness = 1.0f - clamp01(pbr.roughnessFactor);

    if (g.alphaMode == "BLEND") {
        m.alpha = base.a;
    } else if (g.alphaMode == "MASK") {
        if (!std::isfinite(g.alphaCutoff) || g.alphaCutoff < 0) fail("alphaCutoff", "must be >= 0");
        info.hidden = base.a < g.alphaCutoff;
    } else if (!g.alphaMode.empty() && g.alphaMode != "OPAQUE") {
        fail("alphaMode", fmt::format("'{}' is not OPAQUE, MASK or BLEND", one_line(g.alphaMode)));
    }
    info.double_sided = g.doubleSided;

    if (!g.emissiveFactor.empty()) {
        if (g.emissiveFactor.size() != 3) fail("emissiveFactor", "expected 3 numbers");
        for (int k = 0; k < 3; ++k)
            m.emission[k] = clamp01(g.emissiveFactor[static_cast<std::size_t>(k)]);
        m.emission = encode_srgb(m.emission);
    }
    if (g.extensions.count("KHR_materials_unlit")) {
        // Unlit: the base colour as it is, no light involved.
        m.model = LightingModel::Phong;
        m.ka = m.kd = m.ks = 0.0f;
        m.emission = glm::min(m.emission + m.od, glm::vec3(1.0f));
    }

    if (pbr.baseColorTexture.index >= 0) {
        const auto& tex_info = pbr.baseColorTexture;
        const std::string key = "pbrMetallicRoughness.baseColorTexture";
        const auto& textures = doc_.model.textures;
        if (static_cast<std::size_t>(tex_info.index) >= textures.size())
            fail(key + ".index", fmt::format("texture {} does not exist (the file has {})",
                                             tex_info.index, textures.size()));
        const tinygltf::Texture& t = textures[static_cast<std::size_t>(tex_info.index)];
        info.texcoord = tex_info.texCoord;
        if (const auto e = tex_info.extensions.find("KHR_texture_transform");
            e != tex_info.extensions.end())
            info.uv_transform = texture_transform(e->second, &info.texcoord);
        if (info.texcoord < 0 || info.texcoord > 1)
            fail(key + ".texCoord",
                 fmt::format("TEXCOORD_{} is not supported (0 or 1)", info.texcoord));
        if (t.source >= 0) {
            m.texture = image(t.source, fmt::format("textures[{}].source", tex_info.index));
            if (t.sampler >= 0) {
                if (static_cast<std::size_t>(t.sampler) >= doc_.model.samplers.size())
                    throw Error(fmt::format("{}: textures[{}].sampler: sampler {} does not exist",
                                            doc_.path, tex_info.index, t.sampler));
                m.sampler = to_sampler(doc_.model.samplers[static_cast<std::size_t>(t.sampler)]);
            }
        }
    }
    // An emissive texture on a surface with no base colour of its own (a label, a screen): all
    // its colour is emitted, so the texture may modulate the emission as a base colour texture
    // modulates the lit colour. Elsewhere the emissive texture is ignored (docs/gltf.md).
    if (!m.texture && g.emissiveTexture.index >= 0 && m.od == glm::vec3(0.0f) &&
        m.emission != glm::vec3(0.0f)) {
        const int t = g.emissiveTexture.index;
        const auto& textures = doc_.model.textures;
        if (static_cast<std::size_t>(t) >= textures.size())
            fail("emissiveTexture.index",
                 fmt::format("texture {} does not exist (the file has {})", t, textures.size()));
        const tinygltf::Texture& tex = textures[static_cast<std::size_t>(t)];
        info.texcoord = g.emissiveTexture.texCoord;
        if (info.texcoord < 0 || info.texcoord > 1)
            fail("emissiveTexture.texCoord",
                 fmt::format("TEXCOORD_{} is not supported (0 or 1)", info.texcoord));
        if (tex.source >= 0) {
            m.texture = image(tex.source, fmt::format("textures[{}].source", t));
            if (tex.sampler >= 0 &&
                static_cast<std::size_t>(tex.sampler) < doc_.model.samplers.size())
                m.sampler = to_sampler(doc_.model.samplers[static_cast<std::size_t>(tex.sampler)]);
        }
    }
    return info;
}

std::shared_ptr<const Texture> MaterialReader::image(int index, const std::string& where) {
    if (index < 0 || static_cast<std::size_t>(index) >= doc_.model.images.size())
        throw Error(fmt::format("{}: {}: image {} does not exist (the file has {})", doc_.path,
                                where, index, doc_.model.images.size()));
    if (const auto it = images_.find(index); it != images_.end()) return it->second;
    const tinygltf::Image& img = doc_.model.images[static_cast<std::size_t>(index)];
    const std::string name = fmt::format("{}: images[{}]", doc_.path, index);
    std::shared_ptr<const Texture> tex;
    if (img.bufferView >= 0) {
        tex =
            decode_texture(name, view_bytes(doc_, img.bufferView, fmt::format("images[{}]", index)),
                           budget_.remaining());
    } else if (!img.image.empty()) {
        tex = decode_texture(name, img.image, budget_.remaining());
    } else if (!img.uri.empty()) {
        // An external image: a file beside the glTF, named relative to it (percent-escapes
        // decoded), never outside its folder.
        std::string file;
        for (std::size_t i = 0; i < img.uri.size(); ++i) {
            if (img.uri[i] == '%' && i + 2 < img.uri.size() &&
                std::isxdigit(static_cast<unsigned char>(img.uri[i + 1])) &&
                std::isxdigit(static_cast<unsigned char>(img.uri[i + 2]))) {
                file += static_cast<char>(std::stoi(img.uri.substr(i + 1, 2), nullptr, 16));
                i += 2;
            } else {
                file += img.uri[i];
            }
        }
        const fs::path path = (doc_.dir / file).lexically_normal();
        const fs::path rel = path.lexically_relative(doc_.dir);
        if (fs::path(file).is_absolute() || rel.empty() || *rel.begin() == ".." ||
            file.find("://") != std::string::npos)
            throw Error(fmt::format("{}: images[{}].uri: '{}' is outside the glTF file's folder",
                                    doc_.path, index, one_line(img.uri)));
        try {
            tex = load_texture(path.string(), budget_.remaining());
        } catch (const Error& e) {
            throw Error(fmt::format("{} (images[{}] of {})", e.what(), index, doc_.path));
        }
    } else {
        throw Error(fmt::format("{}: images[{}]: no image data", doc_.path, index));
    }
    budget_.charge(std::uint64_t(tex->width()) * tex->height() * memory::kTextureBytesPerTexel,
                   [&] { return name; });
    images_[index] = tex;
    return tex;
}

}  // namespace tessera::gltf
