# my-app: an application of your own on the installed shadelab framework.
#   cmake -S examples/my-app -B build/my-app -DCMAKE_PREFIX_PATH=<where shadelab is installed>
#   cmake --build build/my-app && build/my-app/my-app
cmake_minimum_required(VERSION 3.25)
project(my-app CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(shadelab 0.2 REQUIRED)  # shadelab::raster, ::scenefile, ...; SHADELAB_SHADER_DIR

add_executable(my-app main.cpp)
target_link_libraries(my-app PRIVATE shadelab::raster shadelab::scenefile glfw)
target_compile_definitions(my-app PRIVATE
  SHADELAB_SHADER_DIR="${SHADELAB_SHADER_DIR}"
  MY_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
