// libFuzzer target: the image loader (OpenImageIO underneath) as the
// texture slots use it. The first byte picks the file extension, so every
// reader OIIO chooses by name is reached; the rest is the file. A loaded
// image must be finite with the channel count asked for.
#include "file_input.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    static const char* const kSuffixes[] = {".png", ".jpg", ".tga", ".bmp", ".tif", ".exr", ".hdr"};
    const char* suffix = kSuffixes[data[0] % std::size(kSuffixes)];
    const std::string path = furfuzz::writeInput(data + 1, size - 1, suffix);
    try {
        // 512: large enough for every seed; anything larger is downscaled
        // while it is read, so a header claiming a huge image costs a band
        // of rows and a 512-pixel texture, not the image it claims.
        const fur::LoadedImage diffuse = fur::loadDiffuseMap(path, 512);
        if (diffuse.image.channels != 4)
            std::abort();
        for (float v : diffuse.image.pixels)
            if (!std::isfinite(v))
                std::abort();
        const fur::LoadedImage mask = fur::loadMaskMap(path, fur::MaskChannel::Auto, 512);
        if (mask.image.channels != 1)
            std::abort();
    } catch (const fur::Error&) {
    }
    return 0;
}
