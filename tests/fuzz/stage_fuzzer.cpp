// libFuzzer target: the stage file parser. Any bytes either parse into a
// stage that writes and re-parses to itself, or throw fur::Error; nothing
// else (crash, hang, other exception, sanitizer report) is allowed.
// Environment files are looked up in a folder that does not exist; an
// absolute path the fuzzer makes up is refused unless it is a regular file
// (loadEnvironment), so /dev/zero cannot hang a run.
#include <fur/base/error.hpp>
#include <fur/lighting/stage_io.hpp>

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const fur::Stage stage = fur::parseStage(text, "fuzz.json", "/nonexistent-stage-folder");
        if (!(fur::parseStage(fur::stageToJson(stage), "round-trip", "/nonexistent-stage-folder") == stage))
            std::abort();
    } catch (const fur::Error&) {
    }
    return 0;
}
