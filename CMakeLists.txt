# shadelab: a real-time shading lab (OpenGL 3.3 core, headless EGL or GLFW window).
cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADELAB_ASSERTS "Keep assert() on in optimized builds" OFF)
option(SHADELAB_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SHADELAB_TESTS "Build the tests" ON)
option(SHADELAB_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz)" OFF)

if(EMSCRIPTEN)
  # The WebGL2 build (scripts/web): the same targets from the same Debian headers (cmake/web.cmake).
  include(cmake/web.cmake)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)
  # Clips (src/base/clip.h): Debian's FFmpeg libraries.
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  find_package(glfw3 REQUIRED)
  find_package(glm REQUIRED)
  find_package(fmt REQUIRED)
  find_package(tinyobjloader REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
endif()

# Flags for our own targets only; third-party headers come in as SYSTEM.
add_library(shadelab_flags INTERFACE)
# Designated initializers that leave defaulted fields out are the style (Desc structs), so GCC's
# -Wmissing-field-initializers (part of -Wextra) is turned off.
target_compile_options(shadelab_flags INTERFACE -Wall -Wextra -Werror -Wno-missing-field-initializers)
# The source folder is compiled into the two files that need it (the shader folder's last
# fallback, the tests' data paths) and nowhere else: a compile command that carries an absolute
# path misses ccache from a clone in another folder (scripts/build).
set(SHADELAB_SOURCE_DIR_DEFINE SHADELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(SHADELAB_ASSERTS)
  target_compile_options(shadelab_flags INTERFACE -UNDEBUG)
endif()
if(SHADELAB_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ under the sanitizers.
  target_compile_options(shadelab_flags INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  target_link_options(shadelab_flags INTERFACE -fsanitize=address,undefined)
endif()

if(SHADELAB_FUZZ)
  # Everything of ours gets coverage and the sanitizers; fuzz/ links libFuzzer's main.
  target_compile_options(shadelab_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(shadelab_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(EMSCRIPTEN)
  return()
endif()
include(cmake/package.cmake)
if(SHADELAB_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
if(SHADELAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
