# The built-in presets are compiled into fur_core the same way as the
# shaders: fur::builtinPresets() needs no files at run time.
file(GLOB FUR_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
fur_embed_files(fur_embedded_presets embeddedPresets ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp
                ${FUR_PRESET_FILES})
