// Scene files, first step: JSON text -> checked values. Wraps nlohmann::json values with the path
// they were reached by, so that every message names the file and the key ("scene.json:
// objects[2].mesh.radius: expected a number, got a string").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tessera::scene_json {

using Json = nlohmann::json;

// Parses JSON text. Syntax errors throw tessera::Error "<file>:<line>:<column>: parse error:
// <reason>"; an object with a key given twice throws "<file>: <path>: duplicate key 'k'".
Json parse(const std::string& text, const std::string& file);

// The whole of the file at `path`, refused if it is a folder or larger than `limit` bytes (the
// size is checked before anything is read, and a pipe or device is read only up to the limit).
// Throws tessera::Error "PATH: why".
std::string read_file(const std::string& path, std::uintmax_t limit);

// A user string made safe for a one-line message: control characters escaped, long ones cut.
std::string quote(std::string_view);

// One JSON value and where it sits. Accessors check the type and throw tessera::Error naming
// file and path. The referenced json and file name must outlive the Value.
class Value {
  public:
    Value(const Json& json, std::string path, const std::string& file)
        : json_(&json), path_(std::move(path)), file_(&file) {}

    const Json& json() const { return *json_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }
    [[noreturn]] void fail(std::string_view what) const;

    // Objects. expect_object checks the type and that every key is one of `allowed`.
    void expect_object(std::span<const std::string_view> allowed) const;
    template <std::size_t N>
    void expect_object(const std::array<std::string_view, N>& allowed) const {
        expect_object(std::span<const std::string_view>(allowed.data(), N));
    }
    bool is_object() const { return json_->is_object(); }
    bool has(std::string_view key) const;
    std::optional<Value> find(std::string_view key) const;
    Value operator[](std::string_view key) const;  // fails if the key is missing

    // Arrays.
    std::size_t array_size() const;  // fails if not an array
    Value at(std::size_t i) const;

    // Scalars. number() is finite and within float range; integer() within [lo, hi].
    float number() const;
    int integer(int lo, int hi) const;
    bool boolean() const;
    const std::string& string() const;
    bool is_string() const { return json_->is_string(); }
    bool is_number() const { return json_->is_number(); }

    // Fixed-length number arrays.
    glm::vec2 vec2() const;
    glm::vec3 vec3() const;
    // An RGB or RGBA colour, each component in [0, 1]; alpha 1 when three are given.
    glm::vec4 rgba() const;
    // An RGB colour, each component in [0, 1].
    glm::vec3 rgb() const;
    // An RGB intensity (lights): components >= 0, unbounded above.
    glm::vec3 intensity() const;
    void numbers(float* out, std::size_t n) const;  // exactly n numbers

  private:
    const Json* json_;
    std::string path_;
    const std::string* file_;
};

// Optional members with defaults.
float number_or(const Value& object, std::string_view key, float fallback);
// A number greater than 0 (a length, a distance); 0, below or NaN fails.
float positive_or(const Value& object, std::string_view key, float fallback);
int integer_or(const Value& object, std::string_view key, int lo, int hi, int fallback);
bool boolean_or(const Value& object, std::string_view key, bool fallback);
// A power of two in [lo, hi]; the error lists the allowed values when they are few.
int power_of_two_or(const Value& object, std::string_view key, int lo, int hi, int fallback);

// An enum-valued key: `field` set from the name at obj[key] when present; an unknown name fails,
// listing the `expected` ones.
template <typename Parse, typename T>
void enum_or(const Value& obj, std::string_view key, Parse parse, T& field,
             std::string_view expected);

// "a string", "an array", ...: the JSON type as a message names it.
std::string_view type_name(const Json&);

template <typename Parse, typename T>
void enum_or(const Value& obj, std::string_view key, Parse parse, T& field,
             std::string_view expected) {
    const auto v = obj.find(key);
    if (!v) return;
    const auto parsed = parse(v->string());
    if (!parsed)
        v->fail("unknown value " + quote(v->string()) + " (expected " + std::string(expected) +
                ")");
    field = *parsed;
}

}  // namespace tessera::scene_json
