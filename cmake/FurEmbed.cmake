# fur_embed_files(TARGET SYMBOL OUTPUT FILE...): an object library, linked
# into fur_core, whose one generated source defines
# std::span<const fur::EmbeddedFile> fur::SYMBOL() over the files' exact bytes
# (cmake/embed_files.cmake). Regenerated when a file changes.
function(fur_embed_files target symbol output)
    set(files ${ARGN})
    add_custom_command(OUTPUT ${output}
        COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DSYMBOL=${symbol} "-DINPUTS=${files}"
                -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
        DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
        COMMENT "Embedding ${symbol}" VERBATIM)
    add_library(${target} OBJECT ${output})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
endfunction()
