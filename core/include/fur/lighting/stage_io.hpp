#pragma once
// Stage files (docs/shading.md, "Stage files"), the CLI's quick --light
// flag, and environment images. Every reader throws one fur::Error naming
// the file, the JSON path or flag, the value and the rule; nothing is
// changed when it throws.

#include <fur/lighting/stage.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

constexpr std::string_view kStageFormat = "fur-studio-stage";
constexpr int kStageVersion = 1;

// Environment images larger than this on a side are area-downscaled before
// the SH projection: 9 coefficients cannot tell the difference (bands 0-2
// vary over tens of degrees; a 512-texel-wide map has 0.7 degree texels).
inline constexpr int kEnvironmentProjectionSize = 512;

struct LoadedEnvironment {
    IrradianceSH irradiance;       // of the values as stored
    IrradianceSH linearIrradiance; // of the values in linear light (an LDR image decoded from sRGB)
    std::shared_ptr<const EnvironmentPicture> picture; // for the backdrop
    std::vector<std::string> warnings;                 // NaN or infinite texels replaced, downscaled
};

// An equirectangular image (HDR, EXR or anything OpenImageIO reads; twice as
// wide as tall) reduced to irradiance and kept for the backdrop (at most
// kBackdropMaxWidth wide). NaN texels become 0 and infinities +-65504 (the
// float-texture rule of loadImage), then negative radiance 0.
LoadedEnvironment loadEnvironment(const std::string& path);
// `ambient` made the environment `file` (as the stage should hold its
// path) that `loaded` read; its intensity and rotation kept.
void useEnvironment(Ambient& ambient, const std::string& file, const LoadedEnvironment& loaded);

// `source` names the text in messages; a relative environment file is read
// relative to `baseDirectory`. Environment files are read and projected here.
Stage parseStage(std::string_view jsonText, std::string_view source, const std::string& baseDirectory,
                 std::vector<std::string>* warnings = nullptr);
// The environment file stays as written (relative to the file's folder).
Stage loadStageFile(const std::string& path, std::vector<std::string>* warnings = nullptr);
std::string stageToJson(const Stage& stage);
// Atomic; the environment file as the stage has it (see below).
void saveStageFile(const Stage& stage, const std::string& path);

// The environment file (of an environment ambient; others are returned as
// they are) taken from `folder` to absolute, or back, for writing into a
// file in `folder`: relative where that needs no more than climbing out of
// it. Scene files and the editor keep it absolute in memory.
Stage withEnvironmentAbsolute(Stage stage, const std::string& folder);
Stage withEnvironmentRelative(Stage stage, const std::string& folder);

// "AZIMUTH,ELEVATION,INTENSITY[,R,G,B]", degrees, a world-fixed light (the
// CLI's --light). Throws fur::Error naming `flag` and what is wrong.
DirectionalLight parseLightFlag(std::string_view text, std::string_view flag = "--light");

} // namespace fur
