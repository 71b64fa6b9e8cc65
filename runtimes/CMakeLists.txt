# The web runtime as `fur export --web` copies it (docs/web-runtime.md):
# build/<preset>/web-runtime/ holds the three.js runtime (runtimes/three/src,
# its shaders.js bundled from the core's shaders/ by node), the preview page
# (runtimes/three/preview) and the files of three.js it loads, from the
# pinned npm package scripts/install-deps puts into build/npm/three-runtime.
set(FUR_NPM_DIR "${PROJECT_SOURCE_DIR}/build/npm" CACHE PATH "where scripts/install-deps puts the npm packages")
set(FUR_THREE_DIR "${FUR_NPM_DIR}/three-runtime/node_modules/three")
find_program(FUR_NODE node)
if(NOT FUR_NODE OR NOT EXISTS "${FUR_THREE_DIR}/build/three.module.js")
    message(FATAL_ERROR "The web runtime needs node and three.js from npm (${FUR_THREE_DIR}): "
                        "run scripts/install-deps")
endif()

set(FUR_WEB_RUNTIME_DIR "${CMAKE_BINARY_DIR}/web-runtime" PARENT_SCOPE)
set(out "${CMAKE_BINARY_DIR}/web-runtime")
set(three_src "${CMAKE_CURRENT_SOURCE_DIR}/three")
file(GLOB runtime_sources CONFIGURE_DEPENDS ${three_src}/src/*.js ${three_src}/preview/*)
list(FILTER runtime_sources EXCLUDE REGEX "/shaders\\.js$")
file(GLOB shader_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
     ${PROJECT_SOURCE_DIR}/shaders/modules/*.glsl)
# three.js's files the preview loads: the library, the loader and what it
# imports, the orbit controls, and its licence.
set(three_files build/three.module.js build/three.core.js examples/jsm/loaders/GLTFLoader.js
    examples/jsm/utils/BufferGeometryUtils.js examples/jsm/utils/SkeletonUtils.js
    examples/jsm/controls/OrbitControls.js LICENSE)
set(copies "")
set(outputs "${out}/fur/shaders.js")
foreach(file IN LISTS runtime_sources)
    get_filename_component(name "${file}" NAME)
    string(FIND "${file}" "/preview/" preview)
    if(preview GREATER -1)
        set(to "${out}/${name}")
    else()
        set(to "${out}/fur/${name}")
    endif()
    list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different "${file}" "${to}")
    list(APPEND outputs "${to}")
endforeach()
foreach(file IN LISTS three_files)
    string(REGEX REPLACE "^build/" "" to "${file}")
    string(REGEX REPLACE "^examples/jsm/" "addons/" to "${to}")
    list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different "${FUR_THREE_DIR}/${file}" "${out}/three/${to}")
    list(APPEND outputs "${out}/three/${to}")
    list(APPEND three_inputs "${FUR_THREE_DIR}/${file}")
endforeach()
add_custom_command(OUTPUT ${outputs}
    COMMAND ${FUR_NODE} ${three_src}/tools/bundle-shaders.mjs ${PROJECT_SOURCE_DIR}/shaders ${out}/fur/shaders.js
    ${copies}
    DEPENDS ${runtime_sources} ${shader_sources} ${three_inputs} ${three_src}/tools/bundle-shaders.mjs
    COMMENT "Assembling the web runtime in ${out}" VERBATIM)
add_custom_target(fur_web_runtime ALL DEPENDS ${outputs})
