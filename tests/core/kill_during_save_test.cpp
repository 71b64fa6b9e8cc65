// Data safety: a process killed (SIGKILL, no chance to clean up) while it
// saves a preset over and over leaves the file either the old or the new
// complete preset, never a mix or a truncated one.
#include <furtest/test_support.hpp>

#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

TEST(DataSafety, KillingASaveLeavesTheOldOrTheNewPreset)
{
    furtest::TempDir dir;
    const std::string path = dir.file("preset.json");
    const fur::Preset a = *fur::findBuiltinPreset("leopard");
    fur::Preset b = *fur::findBuiltinPreset("moss");
    b.name = std::string(20000, 'm'); // a larger file: more time spent mid-write
    fur::savePresetFile(a, path);

    std::mt19937 random(12345);
    std::uniform_int_distribution<int> savesBeforeKill(1, 4);
    std::uniform_int_distribution<int> delayMicroseconds(0, 3000);
    int sawA = 0, sawB = 0;
    constexpr int kRounds = 40;
    for (int round = 0; round < kRounds; ++round) {
        // The child reports each finished save through a pipe, so the kill
        // lands a random time after a random number of saves however fast
        // or slow this machine is at the moment.
        int pipeEnds[2];
        ASSERT_EQ(::pipe(pipeEnds), 0);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::close(pipeEnds[0]);
            // Saves alternate between the two presets until killed.
            for (unsigned i = 0;; ++i) {
                fur::savePresetFile(i % 2 ? a : b, path);
                const char done = 'x';
                if (::write(pipeEnds[1], &done, 1) != 1)
                    ::_exit(3);
            }
        }
        ::close(pipeEnds[1]);
        for (int saves = savesBeforeKill(random); saves > 0; --saves) {
            char done = 0;
            ASSERT_EQ(::read(pipeEnds[0], &done, 1), 1) << "the child stopped saving";
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delayMicroseconds(random)));
        ASSERT_EQ(::kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ::close(pipeEnds[0]);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the child must have died of the signal, not returned";

        const fur::Preset onDisk = fur::loadPresetFile(path); // throws on a truncated or mixed file
        if (onDisk == a)
            ++sawA;
        else if (onDisk == b)
            ++sawB;
        else
            FAIL() << "round " << round << ": the file holds neither preset";
    }
    // Both outcomes occurred, so the kills really landed between and during saves.
    EXPECT_GT(sawA, 0);
    EXPECT_GT(sawB, 0);
    // A killed save can leave its temporary file behind (hidden, named after
    // the target); it never replaces the preset itself.
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(name == "preset.json" || name.rfind(".preset.json.tmp-", 0) == 0) << name;
    }
}
