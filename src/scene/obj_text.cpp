// Scene input, before tinyobjloader: OBJ and MTL text read within a size limit, normalised and
// checked statement by statement. tinyobjloader reads "nan", "abc" and "0x10" as 0, "1abc" as 1,
// wraps face indices past 2^31 and drops short faces silently; here each of those is an error
// naming the file and the line.
#include "scene/obj_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include "scene/json_read.h"
#include "tessera/error.h"

namespace tessera::obj_text {
namespace {

using std::string_view_literals::operator""sv;

// Splits a logical line into whitespace-separated tokens; a token starting with '#' ends it.
std::vector<std::string_view> tokens_of(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i == line.size() || line[i] == '#') break;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// The rest of the line after the keyword, trimmed (names may contain spaces).
std::string_view rest_after(std::string_view line, std::string_view keyword) {
    std::size_t i = line.find(keyword) + keyword.size();
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = line.size();
    while (j > i && (line[j - 1] == ' ' || line[j - 1] == '\t')) --j;
    return line.substr(i, j - i);
}

// One statement being checked: its file, line and the message prefix they make.
class Statement {
  public:
    Statement(const std::string& path, std::uint32_t line, std::vector<std::string_view> tokens)
        : path_(path), line_(line), tokens_(std::move(tokens)) {}

    std::string_view keyword() const { return tokens_[0]; }
    std::size_t args() const { return tokens_.size() - 1; }
    std::string_view arg(std::size_t i) const { return tokens_[i + 1]; }
    std::uint32_t line() const { return line_; }

    [[noreturn]] void fail(std::string_view what) const {
        throw Error(fmt::format("{}:{}: {}", path_, line_, what));
    }

    void expect_args(std::size_t lo, std::size_t hi, std::string_view form) const {
        if (args() < lo || args() > hi)
            fail(fmt::format("'{}' expects {}, got {} value{}", keyword(), form, args(),
                             args() == 1 ? "" : "s"));
    }

    // A decimal number ("1", "-2.", "+.5", "3e-2"), finite and within float range.
    float number(std::size_t i) const {
        std::string_view s = arg(i);
        std::string_view digits = s;
        if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
        double d = 0;
        const bool plain = !digits.empty() && (digits[0] == '-' || digits[0] == '.' ||
                                               (digits[0] >= '0' && digits[0] <= '9'));
        const auto [end, ec] =
            plain ? std::from_chars(digits.data(), digits.data() + digits.size(), d)
                  : std::from_chars_result{digits.data(), std::errc::invalid_argument};
        if (ec == std::errc::result_out_of_range ||
            (ec == std::errc() && std::isfinite(d) && std::fabs(d) > double{FLT_MAX}))
            fail(
                fmt::format("'{}': number {} is out of range (not a finite single-precision "
                            "value)",
                            keyword(), scene_json::quote(s)));
        if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(d))
            fail(fmt::format("'{}': {} is not a number", keyword(), scene_json::quote(s)));
        return static_cast<float>(d);
    }

    float number_in(std::size_t i, float lo, float hi) const {
        const float x = number(i);
        if (!(x >= lo && x <= hi))
            fail(fmt::format("'{}': {} is outside [{}, {}]", keyword(), arg(i), lo, hi));
        return x;
    }

  private:
    const std::string& path_;
    std::uint32_t line_;
    std::vector<std::string_view> tokens_;
};

// An OBJ index ("7", "-1"), resolved against the elements defined so far.
struct IndexChecker {
    const char* what;              // "vertex", ...
    std::int64_t count = 0;        // defined so far
    std::int64_t max_forward = 0;  // the largest positive index seen, checked at the end
    std::uint32_t max_line = 0;

    // Returns the index resolved to 1..count (or past count, checked at the end).
    std::int64_t check(const Statement& st, std::string_view s) {
        std::int64_t value = 0;
        std::string_view digits = s;
        if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (ec == std::errc::result_out_of_range ||
            (ec == std::errc() && end == digits.data() + digits.size() &&
             (value > INT32_MAX || value < -INT32_MAX)))
            st.fail(fmt::format("'{}': {} index {} is out of range", st.keyword(), what,
                                scene_json::quote(s)));
        if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
            st.fail(fmt::format("'{}': {} index {} is not an integer", st.keyword(), what,
                                scene_json::quote(s)));
        if (value == 0)
            st.fail(fmt::format("'{}': {} index 0 (OBJ counts from 1)", st.keyword(), what));
        if (value < 0 && -value > count)
            st.fail(fmt::format("'{}': relative {} index {} but only {} are defined before it",
                                st.keyword(), what, value, count));
        if (value > max_forward) {
            max_forward = value;
            max_line = st.line();
        }
        return value < 0 ? count + 1 + value : value;
    }
    void check_end(const std::string& path) const {
        if (max_forward > count)
            throw Error(fmt::format("{}:{}: a face or line refers to {} {} but the file has {}",
                                    path, max_line, what, max_forward, count));
    }
};

// Statements tinyobjloader skips and tessera does not draw (free-form geometry, display
// attributes, tinyobjloader's extensions): accepted unchecked.
constexpr std::array kIgnoredObj{"vp"sv,     "cstype"sv, "deg"sv,        "bmat"sv,      "step"sv,
                                 "curv"sv,   "curv2"sv,  "surf"sv,       "parm"sv,      "trim"sv,
                                 "hole"sv,   "scrv"sv,   "sp"sv,         "end"sv,       "con"sv,
                                 "mg"sv,     "bevel"sv,  "c_interp"sv,   "d_interp"sv,  "lod"sv,
                                 "maplib"sv, "usemap"sv, "shadow_obj"sv, "trace_obj"sv, "ctech"sv,
                                 "stech"sv,  "call"sv,   "csh"sv,        "vw"sv,        "t"sv};

// tinyobjloader's ear clipping takes up to O(n^3) steps for an n-cornered face; a hostile file
// with one face of 100,000 corners would never finish. Real models stay far below this.
constexpr std::size_t kMaxFaceCorners = 1024;

template <std::size_t N>
bool one_of(const std::array<std::string_view, N>& set, std::string_view s) {
    for (std::string_view x : set)
        if (x == s) return true;
    return false;
}

// The normals that are zero (by index, ascending) and their lines: an error only where a face
// uses one, since exporters write them for faces they then leave out.
struct ZeroNormals {
    std::vector<std::pair<std::int64_t, std::uint32_t>> list;
    void check(const Statement& st, std::int64_t index) const {
        const auto it = std::lower_bound(list.begin(), list.end(), std::pair{index, 0u});
        if (it != list.end() && it->first == index)
            st.fail(fmt::format("'f': normal {} (line {}) is zero and cannot light the face", index,
                                it->second));
    }
};

void check_corners(const Statement& st, std::size_t min_corners, IndexChecker& v, IndexChecker& vt,
                   IndexChecker& vn, const ZeroNormals& zero) {
    if (st.args() < min_corners)
        st.fail(fmt::format("'{}' needs at least {} corners, got {}", st.keyword(), min_corners,
                            st.args()));
    for (std::size_t i = 0; i < st.args(); ++i) {
        const std::string_view corner = st.arg(i);
        const std::size_t s1 = corner.find('/');
        if (s1 == std::string_view::npos) {
            v.check(st, corner);
            continue;
        }
        v.check(st, corner.substr(0, s1));
        const std::string_view tail = corner.substr(s1 + 1);
        const std::size_t s2 = tail.find('/');
        const std::string_view t = tail.substr(0, s2);
        if (s2 == std::string_view::npos) {
            vt.check(st, t);
            continue;
        }
        if (st.keyword() != "f")
            st.fail(fmt::format("'{}': corner {} has a normal index", st.keyword(),
                                scene_json::quote(corner)));
        if (!t.empty()) vt.check(st, t);
        const std::string_view n = tail.substr(s2 + 1);
        if (n.find('/') != std::string_view::npos)
            st.fail(fmt::format("'f': corner {} has more than three indices",
                                scene_json::quote(corner)));
        zero.check(st, vn.check(st, n));
    }
}

// Each logical line's tokens with its source line number; control characters are refused
// (a UTF-16 file shows up here as NUL bytes).
template <typename Fn>
void for_each_statement(const Text& t, const std::string& path, Fn fn) {
    std::size_t start = 0;
    for (std::size_t i = 0; i < t.first_line.size(); ++i) {
        const std::size_t end = t.text.find('\n', start);
        const std::string_view line(t.text.data() + start, end - start);
        start = end + 1;
        for (const char c : line) {
            const auto u = static_cast<unsigned char>(c);
            if ((u < 0x20 && c != '\t') || u == 0x7f)
                throw Error(
                    fmt::format("{}:{}: control character 0x{:02x} (not a text file, or "
                                "not UTF-8)",
                                path, t.first_line[i], u));
        }
        std::vector<std::string_view> tokens = tokens_of(line);
        if (tokens.empty()) continue;
        fn(Statement(path, t.first_line[i], std::move(tokens)), line);
    }
}

}  // namespace

Text read(const std::string& path, std::uintmax_t max_bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::is_regular_file(status)) throw Error(fmt::format("{}: cannot open file", path));
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw Error(fmt::format("{}: cannot open file", path));
    if (size > max_bytes)
        throw Error(fmt::format("{}: file is larger than {} bytes", path, max_bytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open file", path));
    std::string raw(static_cast<std::size_t>(size), '\0');
    in.read(raw.data(), static_cast<std::streamsize>(size));
    raw.resize(static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw Error(fmt::format("{}: read error", path));

    Text t;
    std::size_t i = raw.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    t.text.reserve(raw.size() + 1);
    std::uint32_t line = 1;
    bool open = false;  // a logical line has started
    while (i < raw.size()) {
        std::size_t end = raw.find('\n', i);
        const bool last = end == std::string::npos;
        if (last) end = raw.size();
        std::size_t stop = end;
        if (stop > i && raw[stop - 1] == '\r') --stop;
        const bool continued = stop > i && raw[stop - 1] == '\\';
        if (!open) {
            t.first_line.push_back(line);
            open = true;
        }
        t.text.append(raw, i, (continued ? stop - 1 : stop) - i);
        if (continued) {
            t.text += ' ';
        } else {
            t.text += '\n';
            open = false;
        }
        ++line;
        i = end + 1;
    }
    if (open) t.text += '\n';
    return t;
}

ObjCounts check_obj(const Text& obj, const std::string& path) {
    ObjCounts counts;
    IndexChecker v{"vertex"}, vt{"texture coordinate"}, vn{"normal"};
    ZeroNormals zero;
    for_each_statement(obj, path, [&](const Statement& st, std::string_view line) {
        const std::string_view k = st.keyword();
        if (k == "v") {
            st.expect_args(3, 6, "x y z, x y z w or x y z r g b");
            if (st.args() == 5) st.expect_args(3, 4, "x y z, x y z w or x y z r g b");
            for (std::size_t i = 0; i < 3; ++i) st.number(i);
            if (st.args() == 4 && st.number(3) != 1.0f)
                st.fail("'v': a weight w other than 1 is not supported");
            if (st.args() == 6)
                for (std::size_t i = 3; i < 6; ++i) st.number_in(i, 0.0f, 1.0f);
            ++v.count;
        } else if (k == "vt") {
            st.expect_args(1, 3, "u, u v or u v w");
            for (std::size_t i = 0; i < st.args(); ++i) st.number(i);
            ++vt.count;
        } else if (k == "vn") {
            st.expect_args(3, 3, "x y z");
            const float x = st.number(0), y = st.number(1), z = st.number(2);
            ++vn.count;
            if (x == 0.0f && y == 0.0f && z == 0.0f) zero.list.emplace_back(vn.count, st.line());
        } else if (k == "f") {
            if (st.args() > kMaxFaceCorners)
                st.fail(fmt::format("a face with {} corners; at most {} are supported", st.args(),
                                    kMaxFaceCorners));
            check_corners(st, 3, v, vt, vn, zero);
            ++counts.faces;
        } else if (k == "l") {
            check_corners(st, 2, v, vt, vn, zero);
            ++counts.lines;
        } else if (k == "p") {
            check_corners(st, 1, v, vt, vn, zero);
            ++counts.points;
        } else if (k == "s") {
            if (st.args() != 1) st.expect_args(1, 1, "off, on or a group number");
            const std::string_view a = st.arg(0);
            if (a != "off" && a != "on") {
                std::uint64_t group = 0;
                const auto [end, ec] = std::from_chars(a.data(), a.data() + a.size(), group);
                if (ec != std::errc() || end != a.data() + a.size())
                    st.fail(fmt::format("'s': {} is not off, on or a group number",
                                        scene_json::quote(a)));
            }
        } else if (k == "mtllib") {
            if (rest_after(line, k).empty()) st.fail("'mtllib' needs a file name");
        } else if (k == "usemtl") {  // without a name: the default material, as exporters mean
        } else if (k == "g" || k == "o" || one_of(kIgnoredObj, k)) {
        } else {
            st.fail(fmt::format("unknown statement {}", scene_json::quote(k)));
        }
    });
    v.check_end(path);
    vt.check_end(path);
    vn.check_end(path);
    return counts;
}

std::string check_mtl(const Text& mtl, const std::string& path) {
    bool in_material = false;
    std::string out;
    out.reserve(mtl.text.size());
    for_each_statement(mtl, path, [&](const Statement& st, std::string_view line) {
        const std::string_view k = st.keyword();
        if (k == "newmtl") {  // Blender writes "newmtl" without a name for an unnamed material
            in_material = true;
            out.append(line) += '\n';
            return;
        }
        if (!in_material)
            st.fail(fmt::format("{} comes before any 'newmtl'", scene_json::quote(k)));
        if (k == "Ka" || k == "Kd" || k == "Ks" || k == "Ke" || k == "Tf") {
            if (st.args() >= 1 && (st.arg(0) == "spectral" || st.arg(0) == "xyz"))
                st.fail(
                    fmt::format("'{} {}' colours are not supported (write r g b)", k, st.arg(0)));
            if (st.args() != 1) st.expect_args(3, 3, "r g b or one number for all three");
            // Ke (emission) is not drawn; an intensity, so only >= 0.
            const float hi = k == "Ke" ? FLT_MAX : 1.0f;
            for (std::size_t i = 0; i < st.args(); ++i) st.number_in(i, 0.0f, hi);
            // "Kd 0.8" means 0.8 0.8 0.8; tinyobjloader would read 0.8 0 0.
            if (st.args() == 1) {
                out += fmt::format("{} {} {} {}\n", k, st.arg(0), st.arg(0), st.arg(0));
                return;
            }
        } else if (k == "d" || k == "Tr") {
            if (st.args() >= 1 && st.arg(0) == "-halo")
                st.fail(fmt::format("'{} -halo' is not supported", k));
            st.expect_args(1, 1, "a number in [0, 1]");
            st.number_in(0, 0.0f, 1.0f);
        } else if (k == "Ns") {
            st.expect_args(1, 1, "a number >= 0");
            st.number_in(0, 0.0f, FLT_MAX);
        } else if (k == "Ni" || k == "sharpness" || k == "Km" || k == "Pr" || k == "Pm" ||
                   k == "Ps" || k == "Pc" || k == "Pcr" || k == "aniso" || k == "anisor") {
            st.expect_args(1, 1, "a number");
            st.number(0);
        } else if (k == "illum") {
            st.expect_args(1, 1, "an integer 0..10");
            const float x = st.number_in(0, 0.0f, 10.0f);
            if (x != std::floor(x))
                st.fail(fmt::format("'illum': {} is not an integer", st.arg(0)));
        } else if (k.rfind("map_", 0) == 0 || k == "bump" || k == "disp" || k == "decal" ||
                   k == "refl" || k == "norm") {
            if (rest_after(line, k).empty()) st.fail(fmt::format("'{}' needs a file name", k));
        } else {
            st.fail(fmt::format("unknown statement {}", scene_json::quote(k)));
        }
        out.append(line) += '\n';
    });
    return out;
}

}  // namespace tessera::obj_text
