// Scene input, environment maps: a JSON environment object -> EnvironmentMap.
#include "scene/environment_read.h"

#include <fmt/format.h>

#include "scene/scene_keys.h"
#include "tessera/error.h"

namespace tessera {

std::array<std::shared_ptr<const Texture>, 6> split_cross(const Texture& cross) {
    const int n = cross.width() / 4;
    // Face origins in the image, in squares from its top-left: +x, -x, +y, -y, +z, -z.
    static constexpr int kColumn[6] = {2, 0, 1, 1, 1, 3};
    static constexpr int kRow[6] = {1, 1, 0, 2, 1, 1};
    std::array<std::shared_ptr<const Texture>, 6> faces;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(n) * n * 4);
    for (int f = 0; f < 6; ++f) {
        // Row i of the face (from its top) is image row kRow n + i from the top, which is
        // texel row (height - 1 - that) from the bottom.
        for (int i = 0; i < n; ++i) {
            const int y = cross.height() - 1 - (kRow[f] * n + i);
            for (int j = 0; j < n; ++j) {
                const std::uint32_t t = cross.texel(0, kColumn[f] * n + j, y);
                std::uint8_t* out = &rgba[(static_cast<std::size_t>(i) * n + j) * 4];
                for (int k = 0; k < 4; ++k) out[k] = static_cast<std::uint8_t>(t >> (8 * k));
            }
        }
        static constexpr const char* kName[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
        auto face = Texture::create(fmt::format("{} {}", cross.name(), kName[f]), n, n, rgba);
        faces[static_cast<std::size_t>(f)] = Texture::compress(face, cross.format());
    }
    return faces;
}

std::string environment_problem(const EnvironmentMap& map) {
    if (!(map.reflectivity >= 0.0f && map.reflectivity <= 1.0f))
        return fmt::format("environment reflectivity must lie in [0,1], got {}", map.reflectivity);
    const std::size_t n = map.kind == EnvironmentKind::Sphere ? 1 : 6;
    for (std::size_t f = 0; f < n; ++f) {
        const Texture* t = map.faces[f].get();
        if (!t) return fmt::format("environment map has no texture for face {}", f);
        if (n == 6 && (t->width() != t->height() || t->width() != map.faces[0]->width()))
            return fmt::format("environment cube face {} is {}x{}: faces are square, all one size",
                               f, t->width(), t->height());
    }
    return "";
}

std::shared_ptr<const EnvironmentMap> read_environment(
    const scene_json::Value& v, const EnvironmentTextureLookup& texture_entry) {
    v.expect_object(scene_keys::kEnvironment);
    auto map = std::make_shared<EnvironmentMap>();
    // Every name must be a 2D texture but a single cube's, which may be a cube map file.
    const auto texture = [&](const scene_json::Value& name) {
        EnvironmentTexture t = texture_entry(name);
        if (t.cube[0] && !(v.find("cube") && v["cube"].is_string()))
            name.fail("is a cube map: give it as the environment's cube");
        return t;
    };
    const auto sphere = v.find("sphere"), cube = v.find("cube");
    if (sphere && cube) v["cube"].fail("give sphere or cube, not both");
    if (!sphere && !cube) v.fail("needs \"sphere\" (one texture) or \"cube\" (six, or a cross)");
    if (sphere) {
        const EnvironmentTexture t = texture(*sphere);
        map->kind = EnvironmentKind::Sphere;
        map->faces[0] = t.texture;
        map->sampler = t.sampler;
    } else {
        map->kind = EnvironmentKind::Cube;
        if (cube->is_string() && texture(*cube).cube[0]) {
            const EnvironmentTexture t = texture(*cube);
            map->faces = t.cube;
            map->sampler = t.sampler;
        } else if (cube->is_string()) {
            const EnvironmentTexture t = texture(*cube);
            const int w = t.texture->width(), h = t.texture->height();
            if (w % 4 != 0 || w / 4 * 3 != h)
                cube->fail(fmt::format("a cross is 4n x 3n texels, got {}x{}", w, h));
            map->faces = split_cross(*t.texture);
            map->sampler = t.sampler;
        } else {
            if (cube->array_size() != 6)
                cube->fail(fmt::format("needs six textures (+x, -x, +y, -y, +z, -z), got {}",
                                       cube->array_size()));
            for (std::size_t f = 0; f < 6; ++f) {
                const EnvironmentTexture t = texture(cube->at(f));
                const int w = t.texture->width(), h = t.texture->height();
                if (w != h) cube->at(f).fail(fmt::format("a face is square, got {}x{}", w, h));
                if (f > 0 && w != map->faces[0]->width())
                    cube->at(f).fail(fmt::format("every face is {0}x{0} as the first, got {1}x{1}",
                                                 map->faces[0]->width(), w));
                map->faces[f] = t.texture;
                if (f == 0) map->sampler = t.sampler;
            }
        }
    }
    map->sampler.wrap_s = map->sampler.wrap_t = TextureWrap::Clamp;
    if (const auto r = v.find("reflectivity")) {
        map->reflectivity = r->number();
        if (!(map->reflectivity >= 0.0f && map->reflectivity <= 1.0f))
            r->fail(fmt::format("must lie in [0, 1], got {}", map->reflectivity));
    }
    return map;
}

}  // namespace tessera
