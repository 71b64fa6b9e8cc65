// The entry shaders and their modules (gl/shader_program.hpp, assembleShader):
// each module once, every line of the driver's log in the file it names,
// a missing module named where it is included; every pass's entry embedded.

#include "render/gl/shader_program.hpp"
#include "render/gl/shell_programs.hpp"

#include <furtest/gl_fixture.hpp>

#include <fur/base/error.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>

using furtest::GlTest;

namespace {

using Files = std::map<std::string, std::string, std::less<>>;

fur::gl::ShaderFiles from(const Files& files)
{
    return [&files](std::string_view name) -> std::optional<std::string_view> {
        const auto found = files.find(name);
        if (found == files.end())
            return std::nullopt;
        return std::string_view(found->second);
    };
}

int occurrences(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

const Files kFiles = {
    {"entry.vert", "#version 330 core\n#include \"b.glsl\"\n#include \"a.glsl\"\nvoid main() { gl_Position = "
                   "vec4(a() + b()); }\n"},
    {"a.glsl", "#include \"b.glsl\"\nfloat a() { return b() * 2.0; }\n"},
    {"b.glsl", "// b, once\nfloat b() { return 1.0; }\n"},
    // Line 3 of c.glsl is missing its semicolon.
    {"broken.vert", "#version 330 core\n#include \"c.glsl\"\nvoid main() { gl_Position = vec4(c()); }\n"},
    {"c.glsl", "float c()\n{\n    return 1.0\n}\n"},
    {"missing.vert", "#version 330 core\n\n#include \"nowhere.glsl\"\nvoid main() {}\n"},
};

} // namespace

TEST(ShaderAssembly, EachModuleComesOnceWhereItIsFirstIncluded)
{
    const std::string text = fur::gl::assembleShader("entry.vert", from(kFiles));
    EXPECT_EQ(occurrences(text, "float b()"), 1) << text;
    EXPECT_EQ(occurrences(text, "float a()"), 1) << text;
    EXPECT_LT(text.find("float b()"), text.find("float a()")) << "b is included first, by the entry";
    EXPECT_EQ(text.rfind("#version 330 core\n", 0), 0u) << "the #version line stays first";
    // The entry is source string 0, its modules 1 and 2 in the order they come.
    EXPECT_THAT(text, testing::HasSubstr("#line 1 1\n// b, once"));
    EXPECT_THAT(text, testing::HasSubstr("#line 1 2\n"));
    EXPECT_THAT(text, testing::HasSubstr("// source strings: 0 entry.vert, 1 b.glsl, 2 a.glsl"));
}

TEST(ShaderAssembly, AMissingModuleIsNamedWithTheLineThatIncludesIt)
{
    try {
        fur::gl::assembleShader("missing.vert", from(kFiles));
        FAIL() << "a missing module was assembled";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("missing.vert"));
        EXPECT_THAT(e.what(), testing::HasSubstr("line 3"));
        EXPECT_THAT(e.what(), testing::HasSubstr("nowhere.glsl"));
    }
}

TEST_F(GlTest, ACompileErrorInAModuleNamesItsOwnLineAndFile)
{
    try {
        fur::gl::buildProgram("assembly test shader", fur::gl::assembleShader("broken.vert", from(kFiles)),
                              "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
                              {"FUR_ONE", "FUR_TWO"});
        FAIL() << "a broken module compiled";
    } catch (const fur::Error& e) {
        const std::string what = e.what();
        // Mesa writes "source:line(column)": c.glsl is source 1, and the
        // error shows on its line 3 or 4 (where the statement ends), not at
        // a line of the assembled text with the defines before it.
        EXPECT_TRUE(std::regex_search(what, std::regex("\\b1:[34]\\(")))
            << "the log places the error in source 1 at its own line: " << what;
        EXPECT_THAT(what, testing::HasSubstr("0 broken.vert, 1 c.glsl"));
    }
}

TEST_F(GlTest, EveryPassHasItsEntryShaderAndItAssembles)
{
    fur::gl::ShellFeatures f;
    std::vector<std::string> entries;
    entries.emplace_back(f.vertexEntry());
    f.shells = true;
    entries.emplace_back(f.vertexEntry());
    f.shellGroups = true;
    entries.emplace_back(f.vertexEntry());
    f.shellGroups = false;
    f.prefiltered = true;
    entries.emplace_back(f.vertexEntry());
    f.stackedLayers = 4;
    entries.emplace_back(f.vertexEntry());
    f = {};
    f.shells = f.fins = true;
    entries.emplace_back(f.vertexEntry());
    EXPECT_EQ(entries, (std::vector<std::string>{"base.vert", "shells.vert", "grouped.vert",
                                                 "prefiltered.vert", "stacked.vert", "fins.vert"}));
    for (const std::string& entry : entries) {
        const std::string text = fur::gl::assembleShader(entry);
        EXPECT_EQ(text.find("#include"), std::string::npos) << entry;
        EXPECT_EQ(occurrences(text, "vec3 safeNormalize("), 1) << entry << ": the common module once";
    }
}
