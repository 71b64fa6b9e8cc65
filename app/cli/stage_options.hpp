#pragma once
// The light stage flags of `fur render`: --stage FILE, then
// --light (repeatable: replaces the file's or the default lights) and
// --environment (replaces the ambient) and --environment-rotation,
// --backdrop, --exposure and --tone-mapping (the lit frame's look), and
// --shadows and --shadow-map-size (the body's shadows).
// docs/cli.md, docs/shading.md.

#include <CLI/CLI.hpp>

#include <fur/lighting/stage.hpp>

#include <optional>
#include <string>
#include <vector>

namespace furcli {

struct StageOptions {
    std::string stageFile;
    std::vector<std::string> lights;
    std::string environment;
    std::optional<double> environmentRotation; // degrees about +Z
    std::optional<std::string> backdrop;       // "colour", "environment" or "blurred"
    std::optional<double> exposure;            // stops
    std::optional<std::string> toneMapping;    // "none" or "filmic"
    std::optional<std::string> shadows;        // "on" or "off": every light's
    std::optional<int> shadowMapSize;          // texels on a side
    std::optional<fur::Stage> base; // a scene's stage, in place of the default (--stage replaces it)

    // Whether any of the flags was given.
    bool given() const
    {
        return !stageFile.empty() || !lights.empty() || !environment.empty() || environmentRotation ||
               backdrop || exposure || toneMapping || shadows || shadowMapSize;
    }

    // The default stage (or `base`) with the flags applied; warnings go to stderr.
    // Throws fur::Error for a bad file or flag.
    fur::Stage build() const;
};

void addStageOptions(CLI::App& app, StageOptions& options);

} // namespace furcli
