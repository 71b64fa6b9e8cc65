// libFuzzer target: the preset parser. Any bytes either parse into a preset
// that writes and re-parses to itself, or throw fur::Error; nothing else
// (crash, hang, other exception, sanitizer report) is allowed.
#include <fur/base/error.hpp>
#include <fur/preset/preset_io.hpp>

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const fur::Preset preset = fur::parsePreset(text, "fuzz.json");
        // What was read writes back to text that reads the same.
        if (!(fur::parsePreset(fur::presetToJson(preset), "round-trip") == preset))
            std::abort();
    } catch (const fur::Error&) {
    }
    return 0;
}
