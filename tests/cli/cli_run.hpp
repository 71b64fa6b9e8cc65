#pragma once
// Running the fur command-line tool as a user would, for the CLI tests.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace furtest {

struct CliRun {
    int exitCode = -1;
    std::string output; // stdout and stderr together
};

// A shell command in `workingDir`, its output and exit code.
inline CliRun runCommand(const std::string& shellCommand, const std::filesystem::path& workingDir)
{
    const std::string command = "cd '" + workingDir.string() + "' && " + shellCommand + " 2>&1";
    CliRun r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), int(buffer.size()), pipe))
        r.output += buffer.data();
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CliRun runFur(const std::string& arguments, const std::filesystem::path& workingDir)
{
    return runCommand("'" FUR_CLI "' " + arguments, workingDir);
}

// Runs `arguments`, which must fail with `exitCode` and say `text`.
inline void expectFailure(const std::string& arguments, const std::filesystem::path& dir, int exitCode,
                          const std::string& text)
{
    const CliRun r = runFur(arguments, dir);
    EXPECT_EQ(r.exitCode, exitCode) << arguments;
    EXPECT_THAT(r.output, testing::HasSubstr(text)) << arguments;
}

} // namespace furtest
