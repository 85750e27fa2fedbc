// Textures (thesis sections 1.16, 4.3, 4.7): an immutable RGBA8 image with its mip-map chain,
// built once when the texture is made, and the sampling parameters a material uses it with.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera {

// The thesis's "linear, bilinear, trilinear" (all using mip-maps), plus Talisman's anisotropic:
// nearest = nearest texel of the nearest level (GL_NEAREST_MIPMAP_NEAREST, magnified GL_NEAREST);
// bilinear = bilinear in the nearest level (GL_LINEAR_MIPMAP_NEAREST, magnified GL_LINEAR);
// trilinear = bilinear in the two nearest levels, blended (GL_LINEAR_MIPMAP_LINEAR);
// anisotropic = up to max_anisotropy trilinear probes along the footprint's major axis.
enum class TextureFilter { Nearest, Bilinear, Trilinear, Anisotropic };
// repeat = GL_REPEAT, clamp = GL_CLAMP_TO_EDGE, mirror = GL_MIRRORED_REPEAT.
enum class TextureWrap { Repeat, Clamp, Mirror };
// How the texel combines with the shaded colour Cf: off = Cf; replace = texel (colour and alpha);
// blend = Cf * texel colour, alpha Cf's (the thesis's "blend", a modulate); decal = Cf lerped to
// the texel colour by the texel's alpha, alpha Cf's.
enum class TextureMode { Off, Replace, Blend, Decal };
// Level of detail: pixel = per pixel from the screen-space derivatives of the texture
// coordinates (OpenGL's lambda = log2 rho); primitive = once per primitive from the ratio of its
// texel area to its pixel area (thesis section 4.3.1).
enum class LodRule { Pixel, Primitive };
// How the texels are stored (docs/textures.md, Compressed textures): rgba8 = 4 bytes a texel;
// bc1 (DXT1) = 8 bytes a 4x4 block, RGB with 1-bit alpha; bc3 (DXT5) = 16 bytes a block, BC1's
// colour with interpolated alpha; bc7 = 16 bytes a block, eight modes of RGB(A); trec = Talisman's
// JPEG-like codec: 8x8-texel tiles of baseline JPEG (DCT, quantization, Huffman), RGB only, of
// a size that varies with the picture and the quality.
enum class TextureFormat { RGBA8, BC1, BC3, BC7, TREC };

// TREC's quality knob: libjpeg's 1..100 (the IJG quantization tables scaled); 75 is libjpeg's
// default.
inline constexpr int kMinTrecQuality = 1, kMaxTrecQuality = 100, kDefaultTrecQuality = 75;

std::string_view to_string(TextureFilter);
std::string_view to_string(TextureWrap);
std::string_view to_string(TextureMode);
std::string_view to_string(LodRule);
std::string_view to_string(TextureFormat);
std::optional<TextureFilter> parse_texture_filter(std::string_view);
std::optional<TextureWrap> parse_texture_wrap(std::string_view);
std::optional<TextureMode> parse_texture_mode(std::string_view);
std::optional<LodRule> parse_lod_rule(std::string_view);
std::optional<TextureFormat> parse_texture_format(std::string_view);

struct Sampler {
    TextureFilter filter = TextureFilter::Trilinear;
    TextureWrap wrap_s = TextureWrap::Repeat;  // along u
    TextureWrap wrap_t = TextureWrap::Repeat;  // along v
    TextureMode mode = TextureMode::Blend;
    LodRule lod = LodRule::Pixel;
    float lod_bias = 0.0f;  // added to lambda
    float min_lod = 0.0f;   // lambda is clamped to [min_lod, max_lod]
    float max_lod = 1000.0f;
    int max_anisotropy = 16;  // 1..16 probes
};

inline constexpr int kMaxTextureSize = 16384;  // texels a side; larger files are refused
inline constexpr int kMaxMipLevels = 15;       // log2(16384) + 1

class Texture {
  public:
    // `rgba` holds width*height texels, 4 bytes each, row 0 the top of the picture as image files
    // store it. Texture coordinate v = 0 is the bottom row (OpenGL's and OBJ's convention), u = 0
    // the left column, (1, 1) the top-right corner. Builds the mip chain: each level half the
    // size of the one before (rounded down, at least 1), filtered by a box filter in linear light
    // (sRGB decoded, averaged, encoded), odd sizes by fractional box weights.
    // Throws tessera::Error naming `name` when the size is out of range or rgba's length is wrong.
    static std::shared_ptr<const Texture> create(std::string name, int width, int height,
                                                 const std::vector<std::uint8_t>& rgba);

    // The mip chain of `source` (as it was built, level by level) encoded into blocks of
    // `format` (bc1, bc3 or bc7; rgba8 returns `source` itself): BC1 and BC3 by libsquish's
    // cluster fit, BC7 by tessera's own encoder (texture_encode.cpp), TREC by libjpeg at
    // `trec_quality` (trec_encode.cpp). TREC holds no alpha: a source with a texel of alpha
    // below 255 in any level throws tessera::Error naming the texture.
    static std::shared_ptr<const Texture> compress(const std::shared_ptr<const Texture>& source,
                                                   TextureFormat format,
                                                   int trec_quality = kDefaultTrecQuality);
    // A compressed texture from its blocks: levels[l] holds level l's blocks as .dds files store
    // them (rows of blocks from the top of the picture, each block's texels from its top row).
    // Levels missing from the end of the chain are made by decoding the last one given,
    // filtering the chain down from it as create() does and encoding those levels.
    // Throws tessera::Error naming `name` for a size out of range or a level of the wrong length.
    static std::shared_ptr<const Texture> from_blocks(
        std::string name, TextureFormat format, int width, int height,
        const std::vector<std::vector<std::uint8_t>>& levels);

    TextureFormat format() const;
    const std::string& name() const { return name_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int levels() const;
    int level_width(int level) const;
    int level_height(int level) const;
    // Texel (x, y) of `level`, 0 <= x < level_width, 0 <= y < level_height, y = 0 at v = 0:
    // RGBA8 packed, R in the low byte. For tests and tools (the sampler reads storage()
    // directly); a level or texel out of range throws std::out_of_range.
    std::uint32_t texel(int level, int x, int y) const;

    struct Storage;  // the texels of every level, in a cache-friendly layout (docs/textures.md)
    const Storage& storage() const { return *storage_; }

    Texture(std::string name, int width, int height, std::shared_ptr<const Storage> storage);

  private:
    std::string name_;
    int width_, height_;
    std::shared_ptr<const Storage> storage_;
};

// Reads a PNG or JPEG file (libpng, libjpeg-turbo), a .dds file of BC1, BC3 or BC7 blocks
// (DXT1, DXT5 or DX10 header; read by tessera, kept compressed), or a 2D KTX 2.0 file, chosen by
// the first bytes. Throws
// tessera::Error "path: what is wrong" for a missing, unreadable, corrupt, empty or too large file.
// The size is checked from the header before any texel memory is allocated: at most kMaxTextureSize
// a side, and at most `max_bytes` to decode and build the mip chain (16 bytes a texel at the peak;
// 0: no limit but the side). A PNG whose image data is too short for the size it claims is refused
// before allocating too; a JPEG is decoded into memory that grows with the rows actually decoded.
std::shared_ptr<const Texture> load_texture(const std::string& path, std::uint64_t max_bytes = 0);

// The same, and a KTX 2.0 file (tessera's own reader: RGBA8, BC1, BC3, BC7, UNORM or SRGB, no
// supercompression) 2D or a cube map: a cube map's six faces +x, -x, +y, -y, +z, -z, else the one
// texture. load_texture refuses a cube map.
std::vector<std::shared_ptr<const Texture>> load_texture_faces(const std::string& path,
                                                               std::uint64_t max_bytes = 0);

// An encoded PNG or JPEG image held in memory (a glTF buffer view or data URI), read with the
// same decoders and checks as load_texture; `name` stands for the image in messages.
std::shared_ptr<const Texture> decode_texture(const std::string& name,
                                              const std::vector<std::uint8_t>& bytes,
                                              std::uint64_t max_bytes = 0);

// Built-in procedural textures, `size` texels a side: "checker" (8x8 squares), "stone" (grey
// mottled blocks), "rings" (a red ring on white). Throws tessera::Error for an unknown name.
std::shared_ptr<const Texture> make_procedural_texture(const std::string& pattern, int size);

}  // namespace tessera
