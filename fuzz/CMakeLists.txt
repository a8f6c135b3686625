# libFuzzer targets (clang only: cmake -DCMAKE_CXX_COMPILER=clang++-14 -DSHADELAB_FUZZ=ON).
# scripts/fuzz builds and runs them.
# An object library: its definitions go into every fuzz binary and win over the packages' shared
# libraries (a static archive would be searched too early and lose to them).
add_library(shadelab_fuzz_third_party OBJECT impl_stb.cpp impl_tinygltf.cpp impl_tinyobj.cpp)
target_link_libraries(shadelab_fuzz_third_party PRIVATE PkgConfig::STB PkgConfig::TINYGLTF
  tinyobjloader::tinyobjloader)
# AddressSanitizer and coverage inside the packages' code too (UBSan there would stop at their
# deliberate integer tricks, which are not ours to change).
target_compile_options(shadelab_fuzz_third_party PRIVATE -w -g -fsanitize=fuzzer-no-link,address)

foreach(target obj gltf image shader brdf)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE shadelab_flags shadelab_fuzz_third_party
    shadelab_import shadelab_scene shadelab_base)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The scene-file parser: the scenefile layer, with nlohmann's JSON.
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE shadelab_flags shadelab_fuzz_third_party
  shadelab_scenefile nlohmann_json::nlohmann_json shadelab_import shadelab_scene shadelab_base)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
