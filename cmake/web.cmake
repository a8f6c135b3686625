# The WebGL2 build (scripts/web runs `emcmake cmake`; Debian's emscripten 3.1.6). The libraries the
# desktop build finds as packages are header-only or have header-only forms, so here they are
# Debian's own headers, seen through a folder of links (all of /usr/include would put glibc's
# headers in front of emscripten's), under the targets' desktop names.
set(web_include ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${web_include})
foreach(header glm nlohmann fmt stb tiny_obj_loader.h tiny_gltf.h)
  if(NOT EXISTS /usr/include/${header})
    message(FATAL_ERROR "/usr/include/${header} is missing (scripts/bootstrap installs it)")
  endif()
  file(CREATE_LINK /usr/include/${header} ${web_include}/${header} SYMBOLIC)
endforeach()
add_library(shadelab_web_headers INTERFACE)
target_include_directories(shadelab_web_headers SYSTEM INTERFACE ${web_include}
  ${web_include}/stb)
# tinygltf without its image writer: glTF images are never written (the desktop links libstb's).
target_compile_definitions(shadelab_web_headers INTERFACE FMT_HEADER_ONLY
  TINYGLTF_NO_STB_IMAGE_WRITE)
foreach(name glm::glm fmt::fmt PkgConfig::STB PkgConfig::TINYGLTF tinyobjloader::tinyobjloader
    nlohmann_json::nlohmann_json)
  add_library(${name} ALIAS shadelab_web_headers)
endforeach()
add_library(ZLIB::ZLIB INTERFACE IMPORTED)  # PNGs are written by stb's own deflate here

# The packages' implementations, compiled from their headers (as the fuzz build does).
set(shadelab_web_third_party ${CMAKE_SOURCE_DIR}/fuzz/impl_stb.cpp
  ${CMAKE_SOURCE_DIR}/fuzz/impl_tinygltf.cpp ${CMAKE_SOURCE_DIR}/fuzz/impl_tinyobj.cpp)

# WebGL2 only (no WebGL1 fallback), a growable heap, the shaders and examples preloaded into the
# page's file system at /shadelab, the functions web/app.js calls.
function(shadelab_web_link_options target)
  # (Source properties are per directory: set here, in the directory of the target.)
  set_source_files_properties(${shadelab_web_third_party} PROPERTIES COMPILE_OPTIONS -w)
  target_link_options(${target} PRIVATE -sUSE_WEBGL2=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
    -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sEXPORT_NAME=createShadelab
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,FS,UTF8ToString,HEAPU8
    "--preload-file=${CMAKE_SOURCE_DIR}/shaders@/shadelab/shaders"
    "--preload-file=${CMAKE_SOURCE_DIR}/examples@/shadelab/examples")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME shadelab SUFFIX .js)
  # The package is made at link time: link again when a shader or an example changes or is added.
  file(GLOB_RECURSE data CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*
       ${CMAKE_SOURCE_DIR}/examples/*)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${data})
endfunction()
