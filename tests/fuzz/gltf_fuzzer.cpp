// libFuzzer target: the glTF importer through its .gltf (JSON) entry point,
// or its .glb (binary) one when built with FUR_FUZZ_GLB. A valid result must
// be a mesh validateMesh accepts, and its materials' images decode or throw;
// bad input must throw fur::Error.
#include "file_input.hpp"

#include <fur/base/error.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/pose.hpp>
#include <fur/mesh/rig.hpp>

#include <cstdint>

#ifdef FUR_FUZZ_GLB
constexpr const char* kSuffix = ".glb";
#else
constexpr const char* kSuffix = ".gltf";
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = furfuzz::writeInput(data, size, kSuffix);
    try {
        const fur::ImportedMesh imported = fur::importGltf(path);
        fur::validateMesh(imported.mesh, path); // what import returns is always renderable
        // And every pose it can give fits the mesh: the rest pose and each
        // clip at its start, inside and past its end, looped and held.
        const fur::DeformationBounds bounds(imported.mesh);
        const auto check = [&](const fur::Pose& pose) {
            if (imported.mesh.deformation.any())
                fur::validatePose(imported.mesh, pose, path.c_str());
            bounds.at(pose);
        };
        check(imported.rig.pose(-1, 0.0));
        for (std::size_t c = 0; c < imported.rig.clips.size() && c < 8; ++c)
            for (const double t : {0.0, 0.37, 1e9})
                for (const auto playback : {fur::Rig::Playback::Loop, fur::Rig::Playback::Hold})
                    check(imported.rig.pose(int(c), t * imported.rig.clips[c].duration, playback));
        // The materials' images, decoded as a frame showing them would
        // (small: the size rule downscales), each failure a fur::Error.
        try {
            fur::loadBaseColours(imported.mesh, std::vector<char>(imported.mesh.materials.size(), 1), 64);
        } catch (const fur::Error&) {
        }
    } catch (const fur::Error&) {
    }
    return 0;
}
