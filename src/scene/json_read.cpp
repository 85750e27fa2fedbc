// Scene files, first step: JSON text -> checked values, every message naming file and key path.
#include "scene/json_read.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <set>
#include <vector>

#include "tessera/error.h"

namespace tessera::scene_json {
namespace {

// 1-based line and column of the byte at `offset` (0-based).
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
        }
    }
    return {line, offset - line_start + 1};
}

// nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 5:
// <reason>"; the prefix repeats what our own "file:line:column:" says.
std::string parse_reason(const std::string& what) {
    const std::size_t at = what.find("parse error");
    if (at != std::string::npos) {
        const std::size_t colon = what.find(": ", at);
        if (colon != std::string::npos) return what.substr(colon + 2);
    }
    return what;
}

// Tracks the path of the value being parsed so that a key given twice can be reported with it.
// nlohmann keeps one of the two values silently; a scene file that says a thing twice is wrong.
// It also stops the parse at kMaxDepth levels of nesting: the deepest value of the scene format
// lies 6 levels down, and a 10-million-deep "[[[..." would otherwise cost gigabytes before any
// error.
class DuplicateKeyFinder {
  public:
    static constexpr std::size_t kMaxDepth = 64;

    explicit DuplicateKeyFinder(const std::string& file) : file_(file) {}

    bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        switch (event) {
            case E::object_start:
            case E::array_start:
                next_element();
                if (frames_.size() == kMaxDepth)
                    throw Error(fmt::format("{}: values are nested more than {} levels deep", file_,
                                            kMaxDepth));
                frames_.push_back(Frame{event == E::array_start, 0, {}, {}});
                break;
            case E::object_end:
            case E::array_end:
                if (!frames_.empty()) frames_.pop_back();
                break;
            case E::key:
                if (!frames_.empty() && parsed.is_string()) {
                    Frame& f = frames_.back();
                    f.key = parsed.get<std::string>();
                    if (!f.keys.insert(f.key).second && !duplicate_) duplicate_ = path_and_key();
                }
                break;
            case E::value: next_element(); break;
        }
        return true;
    }
    const std::optional<std::pair<std::string, std::string>>& duplicate() const {
        return duplicate_;
    }
    // The path of the value being parsed (the one a parse failure is in).
    std::string current_path() const {
        std::string path;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            const bool innermost = i + 1 == frames_.size();
            if (f.array)  // an inner array counted its current element when it started
                path += fmt::format("[{}]", innermost ? f.count : f.count - 1);
            else
                path += (path.empty() ? "" : ".") + f.key;
        }
        return path;
    }

  private:
    struct Frame {
        bool array;
        std::size_t count;  // elements seen so far (arrays)
        std::string key;    // current key (objects)
        std::set<std::string> keys;
    };
    void next_element() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    }
    // The path of the innermost object, and the key repeated in it.
    std::pair<std::string, std::string> path_and_key() const {
        std::string path;
        for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.array)
                path += fmt::format("[{}]", f.count - 1);
            else
                path += (path.empty() ? "" : ".") + f.key;
        }
        return {path, frames_.back().key};
    }

    const std::string& file_;
    std::vector<Frame> frames_;
    std::optional<std::pair<std::string, std::string>> duplicate_;
};

std::string where(const std::string& path) { return path.empty() ? "top level" : path; }

}  // namespace

std::string read_file(const std::string& path, std::uintmax_t limit) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(fmt::format("{}: is a directory", path));
    const fs::file_status status = fs::status(path, ec);
    if (fs::is_regular_file(status)) {
        const std::uintmax_t size = fs::file_size(path, ec);
        if (!ec && size > limit)
            throw Error(fmt::format("{}: file is larger than {} bytes", path, limit));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open file", path));
    std::string text;
    char block[1 << 16];
    while (in) {
        in.read(block, sizeof block);
        text.append(block, static_cast<std::size_t>(in.gcount()));
        if (text.size() > limit)
            throw Error(fmt::format("{}: file is larger than {} bytes", path, limit));
    }
    if (in.bad()) throw Error(fmt::format("{}: read error", path));
    return text;
}

Json parse(const std::string& text, const std::string& file) {
    DuplicateKeyFinder finder(file);
    Json j;
    try {
        j = Json::parse(text, std::ref(finder), /*allow_exceptions=*/true);
    } catch (const Json::parse_error& e) {
        // e.byte counts the bytes read, the offending one included.
        const auto [line, column] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
        throw Error(
            fmt::format("{}:{}:{}: parse error: {}", file, line, column, parse_reason(e.what())));
    } catch (const Json::out_of_range& e) {
        // nlohmann refuses numbers beyond double range ("1e999") without saying where; the
        // message quotes the number.
        const std::string what = e.what();
        const std::size_t open = what.find('\''), close = what.rfind('\'');
        const std::string number =
            open < close ? " (" + quote(what.substr(open + 1, close - open - 1)) + ")" : "";
        throw Error(fmt::format("{}: {}: number is out of range{}", file,
                                where(finder.current_path()), number));
    } catch (const Json::exception& e) {
        throw Error(fmt::format("{}: parse error: {}", file, parse_reason(e.what())));
    }
    if (const auto& dup = finder.duplicate())
        throw Error(
            fmt::format("{}: {}: duplicate key {}", file, where(dup->first), quote(dup->second)));
    return j;
}

std::string quote(std::string_view s) {
    constexpr std::size_t kMaxShown = 64;
    std::string out = "'";
    for (std::size_t i = 0; i < s.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 || c == 0x7f)
            out += fmt::format("\\x{:02x}", c);
        else
            out += static_cast<char>(c);
    }
    if (s.size() > kMaxShown) out += "...";
    return out + "'";
}

std::string_view type_name(const Json& j) {
    switch (j.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::boolean: return "a boolean";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float: return "a number";
        case Json::value_t::string: return "a string";
        case Json::value_t::array: return "an array";
        case Json::value_t::object: return "an object";
        default: return "an unsupported value";
    }
}

void Value::fail(std::string_view what) const {
    throw Error(fmt::format("{}: {}: {}", *file_, where(path_), what));
}

void Value::expect_object(std::span<const std::string_view> allowed) const {
    if (!json_->is_object()) fail(fmt::format("expected an object, got {}", type_name(*json_)));
    for (const auto& item : json_->items()) {
        if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
            fail(fmt::format("unknown key {} (expected one of: {})", quote(item.key()),
                             fmt::join(allowed, ", ")));
    }
}

bool Value::has(std::string_view key) const {
    return json_->is_object() && json_->find(key) != json_->end();
}

std::optional<Value> Value::find(std::string_view key) const {
    if (!json_->is_object()) return std::nullopt;
    const auto it = json_->find(key);
    if (it == json_->end()) return std::nullopt;
    return Value(*it, path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key), *file_);
}

Value Value::operator[](std::string_view key) const {
    auto v = find(key);
    if (!v) fail(fmt::format("missing key {}", quote(key)));
    return *v;
}

std::size_t Value::array_size() const {
    if (!json_->is_array()) fail(fmt::format("expected an array, got {}", type_name(*json_)));
    return json_->size();
}

Value Value::at(std::size_t i) const {
    return Value((*json_)[i], fmt::format("{}[{}]", path_, i), *file_);
}

float Value::number() const {
    if (!json_->is_number()) fail(fmt::format("expected a number, got {}", type_name(*json_)));
    const double d = json_->get<double>();
    // nlohmann reads 1e999 as infinity; float range is what the pipeline computes in.
    if (!std::isfinite(d) || std::fabs(d) > double{FLT_MAX})
        fail("number is out of range (not a finite single-precision value)");
    return static_cast<float>(d);
}

int Value::integer(int lo, int hi) const {
    if (!json_->is_number()) fail(fmt::format("expected an integer, got {}", type_name(*json_)));
    double d = 0;
    if (json_->is_number_unsigned()) {
        const auto u = json_->get<std::uint64_t>();
        d = u > std::uint64_t{1} << 53 ? 1e300 : static_cast<double>(u);
    } else if (json_->is_number_integer()) {
        const auto i = json_->get<std::int64_t>();
        d = (i > std::int64_t{1} << 53 || i < -(std::int64_t{1} << 53)) ? 1e300
                                                                        : static_cast<double>(i);
    } else {
        d = json_->get<double>();
        if (!std::isfinite(d)) fail("number is out of range (not finite)");
        if (d != std::floor(d)) fail(fmt::format("expected an integer, got {}", json_->dump()));
    }
    if (d < lo || d > hi)
        fail(fmt::format("must be an integer in {}..{}, got {}", lo, hi, json_->dump()));
    return static_cast<int>(d);
}

bool Value::boolean() const {
    if (!json_->is_boolean())
        fail(fmt::format("expected true or false, got {}", type_name(*json_)));
    return json_->get<bool>();
}

const std::string& Value::string() const {
    if (!json_->is_string()) fail(fmt::format("expected a string, got {}", type_name(*json_)));
    return json_->get_ref<const std::string&>();
}

void Value::numbers(float* out, std::size_t n) const {
    const std::string expected = fmt::format("expected an array of {} numbers", n);
    if (!json_->is_array()) fail(fmt::format("{}, got {}", expected, type_name(*json_)));
    if (json_->size() != n)
        fail(fmt::format("{}, got {} element{}", expected, json_->size(),
                         json_->size() == 1 ? "" : "s"));
    for (std::size_t i = 0; i < n; ++i) {
        const Json& e = (*json_)[i];
        if (!e.is_number()) fail(fmt::format("{}, element {} is {}", expected, i, type_name(e)));
        out[i] = at(i).number();
    }
}

glm::vec2 Value::vec2() const {
    float v[2];
    numbers(v, 2);
    return {v[0], v[1]};
}

glm::vec3 Value::vec3() const {
    float v[3];
    numbers(v, 3);
    return {v[0], v[1], v[2]};
}

glm::vec4 Value::rgba() const {
    float v[4] = {0, 0, 0, 1};
    if (json_->is_array() && json_->size() == 4) {
        numbers(v, 4);
    } else {
        if (!json_->is_array() || json_->size() != 3)
            fail(fmt::format("expected an array of 3 or 4 numbers, got {}",
                             json_->is_array() ? fmt::format("{} elements", json_->size())
                                               : std::string(type_name(*json_))));
        numbers(v, 3);
    }
    for (int i = 0; i < 4; ++i)
        if (!(v[i] >= 0.0f && v[i] <= 1.0f))
            fail(fmt::format("colour components must lie in [0, 1], got {}", v[i]));
    return {v[0], v[1], v[2], v[3]};
}

glm::vec3 Value::rgb() const {
    const glm::vec3 c = vec3();
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0.0f && c[i] <= 1.0f))
            fail(fmt::format("colour components must lie in [0, 1], got {}", c[i]));
    return c;
}

glm::vec3 Value::intensity() const {
    const glm::vec3 c = vec3();
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0.0f)) fail(fmt::format("intensities must be >= 0, got {}", c[i]));
    return c;
}

float number_or(const Value& object, std::string_view key, float fallback) {
    const auto v = object.find(key);
    return v ? v->number() : fallback;
}

float positive_or(const Value& object, std::string_view key, float fallback) {
    const auto v = object.find(key);
    if (!v) return fallback;
    const float x = v->number();
    if (!(x > 0.0f)) v->fail(fmt::format("must be greater than 0, got {}", x));
    return x;
}

int integer_or(const Value& object, std::string_view key, int lo, int hi, int fallback) {
    const auto v = object.find(key);
    return v ? v->integer(lo, hi) : fallback;
}

int power_of_two_or(const Value& object, std::string_view key, int lo, int hi, int fallback) {
    const auto v = object.find(key);
    if (!v) return fallback;
    const int x = v->integer(1, hi);
    if (x >= lo && (x & (x - 1)) == 0) return x;
    std::string allowed;
    int count = 0;
    for (int p = lo; p <= hi && p > 0; p *= 2) ++count;
    for (int p = lo, i = 0; p <= hi && p > 0; p *= 2, ++i)
        allowed += fmt::format("{}{}", i == 0 ? "" : i == count - 1 ? " or " : ", ", p);
    v->fail(count <= 6 ? fmt::format("must be {}, got {}", allowed, x)
                       : fmt::format("must be a power of two from {} to {}, got {}", lo, hi, x));
}

bool boolean_or(const Value& object, std::string_view key, bool fallback) {
    const auto v = object.find(key);
    return v ? v->boolean() : fallback;
}

}  // namespace tessera::scene_json
