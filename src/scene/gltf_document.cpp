// Scene input: a glTF 2.0 file -> tinygltf's document. Everything that reaches the file system or
// allocates by a count from the file is checked here first: the file's size, the .glb container,
// external buffer files (regular, inside the glTF's folder, within the memory budget).
#include "scene/gltf_document.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstring>

#include "scene/gltf_schema.h"
#include "scene/scene_keys.h"
#include "tessera/error.h"

namespace tessera::gltf {
namespace {

namespace fs = std::filesystem;

// tinygltf parses a file's JSON into nlohmann values: as for scene files, 24 bytes a byte of
// JSON bounds it (memory_budget.h); the binary bytes are held twice (file and buffer copy).
constexpr std::uint64_t kJsonBytesPerByte = memory::kJsonBytesPerFileByte;
constexpr std::uint64_t kBinaryBytesPerByte = 2;

struct Context {
    fs::path dir;  // lexically normal
    memory::Budget* budget;
    std::string path;
    std::string error;  // set by a callback that refused a file
};

// Inside `dir` (after "." and ".." are resolved by name): the glTF names files relative to its
// own folder, and a URI that climbs out of it ("../../etc/passwd") is not one it means to ship.
bool inside(const fs::path& dir, const fs::path& file) {
    const fs::path rel = file.lexically_normal().lexically_relative(dir);
    return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

bool file_exists(const std::string& file, void* user) {
    auto* ctx = static_cast<Context*>(user);
    struct stat st {};
    if (inside(ctx->dir, file) && stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return true;
    // tinygltf looks beside the glTF first, then in the working folder (refused as outside):
    // the first place is the one to name.
    if (ctx->error.empty())
        ctx->error = fmt::format(
            "{}: {}", file,
            inside(ctx->dir, file) ? "cannot open file" : "outside the glTF file's folder");
    return false;
}

// tinygltf's own expansion once ran the name through wordexp(); a name is a name here.
std::string expand_path(const std::string& file, void*) { return file; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& file,
                     void* user) {
    auto* ctx = static_cast<Context*>(user);
    const auto refuse = [&](const std::string& why) {
        ctx->error = fmt::format("{}: {}", file, why);
        if (err) *err += ctx->error;
        return false;
    };
    if (!inside(ctx->dir, file)) return refuse("outside the glTF file's folder");
    struct stat st {};
    if (stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return refuse("cannot open file");
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > scene_keys::kMaxModelFileBytes)
        return refuse(
            fmt::format("the file is larger than {} bytes", scene_keys::kMaxModelFileBytes));
    try {
        ctx->budget->charge(size * kBinaryBytesPerByte, [&] { return file; });
    } catch (const Error& e) {
        ctx->error = e.what();
        if (err) *err += ctx->error;
        return false;
    }
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return refuse("cannot open file");
    out->resize(size);
    const std::size_t got = size ? std::fread(out->data(), 1, size, f) : 0;
    std::fclose(f);
    if (got != size) return refuse("read error");
    return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
    if (err) *err += "writing is not supported";
    return false;
}

// Images stay encoded: tessera decodes them itself, within the memory budget, once a material
// uses them. A buffer view's bytes are not copied here, as tinygltf hands them over before
// anything has checked the view against its buffer.
bool keep_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    if (image->bufferView < 0 && bytes != nullptr && size > 0)
        image->image.assign(bytes, bytes + size);
    return true;
}

std::uint32_t little32(const unsigned char* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
           std::uint32_t{p[3]} << 24;
}

// The .glb container (glTF 2.0 section 4.4): a 12-byte header, a JSON chunk, an optional BIN
// chunk. Checked here so that the message says which length is wrong. Returns "" or the problem.
std::string check_glb(const std::vector<unsigned char>& b) {
    if (b.size() < 20)
        return fmt::format(
            "a .glb needs at least 20 bytes (header and JSON chunk), the file has {}", b.size());
    if (std::memcmp(b.data(), "glTF", 4) != 0) return "not a .glb file (no 'glTF' magic)";
    const std::uint32_t version = little32(b.data() + 4), length = little32(b.data() + 8);
    if (version != 2) return fmt::format("binary glTF version {}, expected 2", version);
    if (length != b.size())
        return fmt::format("the header says {} bytes, the file has {}", length, b.size());
    const std::uint64_t json_length = little32(b.data() + 12);
    if (little32(b.data() + 16) != 0x4E4F534Au) return "the first chunk is not JSON";
    if (json_length == 0 || 20 + json_length > b.size())
        return fmt::format("the JSON chunk's length {} does not fit the file's {} bytes",
                           json_length, b.size());
    const std::uint64_t bin_at = 20 + ((json_length + 3) & ~std::uint64_t{3});
    if (bin_at + 8 <= b.size()) {
        const std::uint64_t bin_length = little32(b.data() + bin_at);
        if (bin_at + 8 + bin_length > b.size())
            return fmt::format("the BIN chunk's length {} does not fit the file's {} bytes",
                               bin_length, b.size());
    }
    return "";
}

}  // namespace

Document read_document(const std::string& path, memory::Budget& budget) {
    Document doc;
    doc.path = path;
    doc.dir = fs::path(path).parent_path();
    if (doc.dir.empty()) doc.dir = ".";
    doc.dir = doc.dir.lexically_normal();

    struct stat st {};
    if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
        throw Error(fmt::format("{}: cannot open file", path));
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > scene_keys::kMaxModelFileBytes)
        throw Error(fmt::format("{}: the file is larger than {} bytes", path,
                                scene_keys::kMaxModelFileBytes));
    std::vector<unsigned char> bytes(size);
    {
        std::FILE* f = std::fopen(path.c_str(), "rb");
        if (!f) throw Error(fmt::format("{}: cannot open file", path));
        const std::size_t got = size ? std::fread(bytes.data(), 1, size, f) : 0;
        std::fclose(f);
        if (got != size) throw Error(fmt::format("{}: read error", path));
    }
    if (bytes.empty()) throw Error(fmt::format("{}: the file is empty", path));
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (binary || ext == ".glb") {
        if (const std::string why = check_glb(bytes); !why.empty())
            throw Error(fmt::format("{}: {}", path, why));
        const std::uint64_t json_length = little32(bytes.data() + 12);
        budget.charge(json_length * kJsonBytesPerByte + (size - json_length) * kBinaryBytesPerByte,
                      [&] { return path; });
    } else {
        budget.charge(size * kJsonBytesPerByte, [&] { return path; });
    }

    // The JSON's types first, by JSON path: tinygltf skips a key of the wrong type without a word.
    {
        const char* json_begin = reinterpret_cast<const char*>(bytes.data());
        std::size_t json_size = bytes.size();
        if (binary || ext == ".glb") {
            json_begin += 20;
            json_size = little32(bytes.data() + 12);
        }
        const nlohmann::json root =
            nlohmann::json::parse(json_begin, json_begin + json_size, nullptr, false);
        if (root.is_discarded())
            throw Error(fmt::format("{}: not valid JSON{}", path,
                                    binary || ext == ".glb" ? " in the JSON chunk" : ""));
        check_schema(root, path);
    }

    Context ctx{doc.dir, &budget, path, ""};
    tinygltf::TinyGLTF parser;
    parser.SetFsCallbacks(
        tinygltf::FsCallbacks{file_exists, expand_path, read_whole_file, write_whole_file, &ctx});
    parser.SetImageLoader(keep_image, nullptr);
    // Only numbers and structure that tinygltf itself needs are checked by it; tessera checks the
    // rest (gltf_accessor, gltf_loader) and reports them by JSON path.
    std::string err, warn;
    bool ok = false;
    try {
        const std::string base = doc.dir.string();
        ok = binary || ext == ".glb"
                 ? parser.LoadBinaryFromMemory(&doc.model, &err, &warn, bytes.data(),
                                               static_cast<unsigned int>(bytes.size()), base)
                 : parser.LoadASCIIFromString(&doc.model, &err, &warn,
                                              reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()), base);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        // nlohmann's own exceptions, should tinygltf let one through.
        throw Error(fmt::format("{}: {}", path, one_line(e.what())));
    }
    // A buffer's or an image's name comes from the file and may hold line breaks.
    if (!ctx.error.empty()) throw Error(fmt::format("{}: buffers: {}", path, one_line(ctx.error)));
    if (!ok) {
        std::string e = one_line(err);
        if (e.empty()) e = "cannot parse the file";
        throw Error(fmt::format("{}: {}", path, e));
    }
    return doc;
}

}  // namespace tessera::gltf
