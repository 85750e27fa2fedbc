// OBJ and MTL input checked strictly: every malformed number, index or face is an error naming
// the file (the .mtl for MTL values) and the line, while the leniencies real files rely on (no
// final newline, long lines, runs of spaces, '\' continuations, CRLF, a UTF-8 BOM) keep working.
// Real files made by others: Debian's assimp-testmodels.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tessera/error.h"
#include "tessera/loaders.h"
#include "test_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// The message of loading `obj` (with `mtl` beside it as m.mtl when given), which must be one
// line starting with "<file>:<line>: ".
std::string obj_error(const std::string& obj, const std::string& mtl = "",
                      const std::string& expect_file = "obj", int expect_line = 0) {
    const std::string dir = make_temp_dir();
    const std::string path = write_file(dir, "m.obj", obj);
    const std::string mtl_path = mtl.empty() ? "" : write_file(dir, "m.mtl", mtl);
    const std::string message = error_message([&] { load_obj(path); });
    const std::string file = expect_file == "obj" ? path : mtl_path;
    const std::string prefix =
        expect_line > 0 ? file + ":" + std::to_string(expect_line) + ": " : file + ":";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
}

TEST(ObjStrictTest, NumbersTinyobjloaderWouldMisreadAreErrors) {
    const std::pair<std::string, std::string> cases[] = {
        {"nan", "not a number"},    {"abc", "not a number"},   {"-", "not a number"},
        {"0x10", "not a number"},   {"1abc", "not a number"},  {"inf", "not a number"},
        {"1e39", "out of range"},   {"-1e39", "out of range"}, {"1e999", "out of range"},
        {"3.1+e2", "not a number"}, {"", "expects"},
    };
    for (const auto& [x, says] : cases) {
        SCOPED_TRACE(x);
        EXPECT_NE(
            obj_error("v 0 0 0\nv " + x + " 0 0\nv 0 1 0\nf 1 2 3\n", "", "obj", 2).find(says),
            std::string::npos);
        if (!x.empty())  // "vt 0.5" alone is a u coordinate
            EXPECT_NE(
                obj_error(kTriangle + "vt 0.5 " + x + "\nf 1/1 2/1 3/1\n", "", "obj", 4).find(says),
                std::string::npos);
        EXPECT_NE(
            obj_error(kTriangle + "vn 0 " + x + " 1\nf 1//1 2//1 3//1\n", "", "obj", 4).find(says),
            std::string::npos);
    }
    // The forms real files use are numbers.
    const LoadedModel m =
        load_obj(write_temp_file("ok.obj", "v +1 -2. .5\nv 1e2 2.E1 -3.1e-2\nv 0 0 +0\nf 1 2 3\n"));
    EXPECT_EQ(m.parts[0]->positions[0], glm::vec3(1.0f, -2.0f, 0.5f));
    EXPECT_EQ(m.parts[0]->positions[1], glm::vec3(100.0f, 20.0f, -0.031f));
}

TEST(ObjStrictTest, VertexColoursAndNormalsAreChecked) {
    EXPECT_NE(obj_error("v 0 0 0 1e30 0 0\nv 1 0 0 0 0 0\nv 0 1 0 0 0 0\nf 1 2 3\n", "", "obj", 1)
                  .find("outside [0, 1]"),
              std::string::npos);
    EXPECT_NE(obj_error("v 0 0 0 0.5 -1 0\n" + kTriangle + "f 2 3 4\n", "", "obj", 1)
                  .find("outside [0, 1]"),
              std::string::npos);
    // A zero normal is an error where a face uses it (at the face's line, naming its own).
    EXPECT_NE(obj_error(kTriangle + "vn 0 0 0\nvn 0 0 1\nf 1//2 2//2 3//2\nf 1//2 2//-2 3//2\n", "",
                        "obj", 7)
                  .find("normal 1 (line 4) is zero"),
              std::string::npos);
    EXPECT_NE(obj_error("v 0 0 0 2\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "", "obj", 1).find("weight"),
              std::string::npos);
    // A huge but finite normal is a direction like any other: normalised, not refused.
    const LoadedModel m =
        load_obj(write_temp_file("n.obj", kTriangle + "vn 0 0 1e20\nf 1//1 2//1 3//1\n"));
    for (const glm::vec3& n : m.parts[0]->normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(ObjStrictTest, FaceIndicesAreCheckedNotWrapped) {
    const std::pair<std::string, std::string> cases[] = {
        {"f 1 2 4294967299", "out of range"},  // wrapped to 3 by a 32-bit reader
        {"f 1 2 4000000000", "out of range"},  // wrapped to a negative one
        {"f 1 2 2147483648", "out of range"},
        {"f 1 2 -4", "relative vertex index -4 but only 3 are defined"},
        {"f 1 2 0", "index 0"},
        {"f 1 2 3x", "not an integer"},
        {"f 1 2 3.0", "not an integer"},
        {"f 1 2 +", "not an integer"},
        {"f 1/1 2/1 3/1", "refers to texture coordinate 1 but the file has 0"},
        {"f 1//1 2//1 3//1", "refers to normal 1 but the file has 0"},
        {"f 1/1/1/1 2 3", "more than three indices"},
        {"f 1 2", "at least 3 corners"},
        {"f 1", "at least 3 corners"},
        {"f", "at least 3 corners"},
        {"l 1", "at least 2 corners"},
    };
    for (const auto& [face, says] : cases) {
        SCOPED_TRACE(face);
        EXPECT_NE(obj_error(kTriangle + "f 1 2 3\n" + face + "\n", "", "obj", 5).find(says),
                  std::string::npos);
    }
    // Relative indices count back from the vertices defined so far.
    const LoadedModel m = load_obj(write_temp_file("rel.obj", kTriangle + "f -3 -2 -1\n"));
    EXPECT_EQ(m.parts[0]->triangles.size(), 1u);
}

TEST(ObjStrictTest, UnknownStatementsAndBinaryAreErrors) {
    EXPECT_NE(
        obj_error(kTriangle + "f 1 2 3\nfoo 1 2\n", "", "obj", 5).find("unknown statement 'foo'"),
        std::string::npos);
    EXPECT_NE(obj_error(kTriangle + "s maybe\nf 1 2 3\n", "", "obj", 4).find("'s'"),
              std::string::npos);
    EXPECT_NE(obj_error(std::string("v 0 0 0\n\0v", 10), "", "obj", 2).find("control character"),
              std::string::npos);
    EXPECT_NE(
        obj_error("mtllib\n" + kTriangle + "f 1 2 3\n", "", "obj", 1).find("needs a file name"),
        std::string::npos);
}

TEST(ObjStrictTest, MtlValuesAreCheckedAndNameTheMtl) {
    const std::string obj = "mtllib m.mtl\n" + kTriangle + "usemtl a\nf 1 2 3\n";
    const std::pair<std::string, std::string> cases[] = {
        {"Kd abc 0 0", "not a number"},
        {"Ns nan", "not a number"},
        {"Kd 1e30 -5 2", "outside [0, 1]"},
        {"Kd 0.5 0.5 1.5", "outside [0, 1]"},
        {"Ka -0.1 0 0", "outside [0, 1]"},
        {"Ks 0 0 2", "outside [0, 1]"},
        {"d 7", "outside [0, 1]"},
        {"Tr -1", "outside [0, 1]"},
        {"Ns -3", "outside"},
        {"Kd 0.5 0.5", "expects r g b"},
        {"Kd spectral x.rfl", "not supported"},
        {"Kd xyz 1 1 1", "not supported"},
        {"illum 2.5", "not an integer"},
        {"map_Kd", "needs a file name"},
        {"Kx 1 2 3", "unknown statement 'Kx'"},
    };
    for (const auto& [line, says] : cases) {
        SCOPED_TRACE(line);
        const std::string message = obj_error(obj, "newmtl a\nKd 1 1 1\n" + line + "\n", "mtl", 3);
        EXPECT_NE(message.find(says), std::string::npos) << message;
    }
    EXPECT_NE(obj_error(obj, "Kd 1 1 1\nnewmtl a\n", "mtl", 1).find("before any 'newmtl'"),
              std::string::npos);
}

TEST(ObjStrictTest, LeniencyThatRealFilesRelyOnKeepsWorking) {
    const std::string plain =
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\n"
        "usemtl red\nf 1/1 2/1 3/1\nf 2/1 4/1 3/1\n";
    // "Ks 0.25" is one number for all three (tinyobjloader alone would read 0.25 0 0).
    const std::string mtl = "newmtl red\nKd 1 0 0\nKs 0.25\nd 0.5\n";
    const auto load = [](const std::string& obj_text, const std::string& mtl_text) {
        const std::string dir = make_temp_dir();
        write_file(dir, "m.mtl", mtl_text);
        return load_obj(write_file(dir, "m.obj", obj_text));
    };
    const LoadedModel reference = load(plain, mtl);
    ASSERT_EQ(reference.parts.size(), 1u);
    ASSERT_EQ(reference.parts[0]->triangles.size(), 2u);
    const auto crlf = [](std::string s) {
        for (std::size_t i = 0; (i = s.find('\n', i)) != std::string::npos; i += 2)
            s.insert(i, "\r");
        return s;
    };
    std::string spaced;
    for (char c : plain) spaced += c == ' ' ? std::string(" \t  ") : std::string(1, c);
    std::string continued = plain;
    continued.replace(continued.find("f 1/1 2/1"), 9, "f 1/1 \\\n2/1");
    const std::string long_comment = "# " + std::string(100000, 'x') + "\n";
    const std::pair<std::string, std::pair<std::string, std::string>> variants[] = {
        {"no final newline", {plain.substr(0, plain.size() - 1), mtl.substr(0, mtl.size() - 1)}},
        {"CRLF", {crlf(plain), crlf(mtl)}},
        {"BOM", {"\xEF\xBB\xBF" + plain, "\xEF\xBB\xBF" + mtl}},
        {"runs of spaces and tabs", {spaced, mtl}},
        {"continuation", {continued, mtl}},
        {"long lines", {long_comment + plain, long_comment + mtl}},
        {"trailing comments",
         {"mtllib m.mtl # materials\nv 0 0 0 # origin\n" + plain.substr(plain.find("v 1")), mtl}},
    };
    for (const auto& [what, texts] : variants) {
        SCOPED_TRACE(what);
        const LoadedModel m = load(texts.first, texts.second);
        ASSERT_EQ(m.parts.size(), 1u);
        EXPECT_EQ(m.parts[0]->positions, reference.parts[0]->positions);
        ASSERT_EQ(m.parts[0]->triangles.size(), 2u);
        ASSERT_EQ(m.materials.size(), 1u);
        EXPECT_EQ(m.materials[0].name, "red");
        EXPECT_EQ(m.materials[0].od, glm::vec3(1, 0, 0));
        EXPECT_EQ(m.materials[0].alpha, 0.5f);
        EXPECT_EQ(m.materials[0].ks, 0.25f);
        EXPECT_EQ(m.materials[0].os, glm::vec3(1.0f));
    }
    // A continuation keeps the lines after it numbered as in the file.
    EXPECT_NE(obj_error("v 0 0 \\\n0\nv 1 0 0\nv x 1 0\nf 1 2 3\n", "", "obj", 4).find("'x'"),
              std::string::npos);
}

// Debian's assimp-testmodels: OBJ files exported by many tools, and broken ones.
const fs::path kAssimp = "/usr/share/assimp/models";

TEST(ObjStrictTest, RealModelsLoadAndBrokenOnesGiveTheirLine) {
    ASSERT_TRUE(fs::is_directory(kAssimp / "OBJ"))
        << "assimp-testmodels is missing: run scripts/setup-debian.sh";
    // Files that must load, with their triangle counts (faces triangulated).
    const std::pair<const char*, std::size_t> good[] = {
        {"box.obj", 12},
        {"box_longline.obj", 0},  // one face of many repeated corners
        {"box_mat_with_spaces.obj", 12},
        {"box_without_lineending.obj", 12},
        {"concave_polygon.obj", 0},
        {"cube_mtllib_after_g.obj", 12},
        {"cube_usemtl.obj", 12},
        {"cube_with_vertexcolors.obj", 12},
        {"cube_with_vertexcolors_uni.obj", 12},
        {"empty_mat.obj", 0},  // "usemtl" without a name: the default material
        {"multiple_spaces.obj", 1},
        {"regr01.obj", 0},
        {"regr_3429812.obj", 0},
        {"space_in_material_name.obj", 0},
        {"testmixed.obj", 0},
        {"WusonOBJ.obj", 0},
    };
    for (const auto& [name, triangles] : good) {
        SCOPED_TRACE(name);
        const std::string path = (kAssimp / "OBJ" / name).string();
        try {
            const LoadedModel m = load_obj(path);
            std::size_t n = 0;
            for (const auto& part : m.parts) n += part->triangles.size();
            if (triangles > 0) EXPECT_EQ(n, triangles);
            EXPECT_GT(n, 0u);
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
        }
    }
    // Lines and points alone: a wireframe cube of 6 polylines of 4 corners each (18 segments),
    // and 6 `p` statements of 4 corners each (24 points).
    const LoadedModel lines = load_obj((kAssimp / "OBJ" / "testline.obj").string());
    ASSERT_EQ(lines.parts.size(), 1u);
    EXPECT_EQ(lines.parts[0]->lines.size(), 18u);
    const LoadedModel points = load_obj((kAssimp / "OBJ" / "testpoints.obj").string());
    ASSERT_EQ(points.parts.size(), 1u);
    EXPECT_EQ(points.parts[0]->points.size(), 24u);
    // Broken files: each message names the file and the line at fault.
    const std::pair<std::string, std::string> bad[] = {
        {"OBJ/box_UTF16BE.obj", ":1: control character"},
        {"OBJ/spider.obj", ":2902: 'f': normal 488 (line 1560) is zero"},
        {"OBJ/number_formats.obj", ":11: 'v': '3.1+e2' is not a number"},
        {"OBJ/point_cloud.obj", ": nothing to draw"},  // vertices, and no `p` naming them
        {"invalid/empty.obj", ": nothing to draw"},
        {"invalid/malformed.obj", ":"},
        {"invalid/malformed2.obj", ":"},
    };
    for (const auto& [name, says] : bad) {
        SCOPED_TRACE(name);
        const std::string path = (kAssimp / name).string();
        const std::string message = error_message([&] { load_obj(path); });
        EXPECT_EQ(message.rfind(path + says, 0), 0u) << message;
    }
}

}  // namespace
}  // namespace tessera
