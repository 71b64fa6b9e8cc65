// libFuzzer target: the glTF importer through its .gltf (JSON) entry point,
// or its .glb (binary) one when built with FUR_FUZZ_GLB. A valid result must
// be a mesh validateMesh accepts; bad input must throw fur::Error.
#include "file_input.hpp"

#include <fur/base/error.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh.hpp>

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
    } catch (const fur::Error&) {
    }
    return 0;
}
