# The framework as an installed package: static libraries, public headers under
# include/shadelab/, shaders, and a CMake package (find_package(shadelab) -> shadelab::raster,
# shadelab::trace, ...), plus a pkg-config file and a .deb (cpack -G DEB). docs/api.md says what
# is public.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(shadelab_layers base scene import gpu raster trace compare builtin scenefile)
# Headers that stay inside: they name third-party internals (tinygltf, Embree) or are data.
set(shadelab_internal_headers
  import/gltf_container.h import/gltf_converter.h import/obj_materials.h scene/teapot_data.h trace/shading.h trace/world.h
  scenefile/document.h scenefile/recipe_json.h scenefile/values.h)

foreach(layer ${shadelab_layers})
  set_target_properties(shadelab_${layer} PROPERTIES EXPORT_NAME ${layer})
  file(GLOB headers RELATIVE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/${layer}/*.h)
  list(REMOVE_ITEM headers ${shadelab_internal_headers})
  list(TRANSFORM headers PREPEND ${CMAKE_SOURCE_DIR}/src/)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadelab/${layer})
endforeach()
# The header C++ and the shaders share (base/shader_abi.h includes it as "common/abi.h").
install(FILES ${CMAKE_SOURCE_DIR}/shaders/common/abi.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadelab/common)
list(TRANSFORM shadelab_layers PREPEND shadelab_ OUTPUT_VARIABLE shadelab_targets)
install(TARGETS ${shadelab_targets} EXPORT shadelabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadelab ${CMAKE_INSTALL_INCLUDEDIR})

set(shadelab_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/shadelab)
install(EXPORT shadelabTargets NAMESPACE shadelab:: DESTINATION ${shadelab_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/shadelabConfig.cmake.in
  ${CMAKE_BINARY_DIR}/shadelabConfig.cmake INSTALL_DESTINATION ${shadelab_cmake_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/shadelabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/shadelabConfig.cmake
  ${CMAKE_BINARY_DIR}/shadelabConfigVersion.cmake DESTINATION ${shadelab_cmake_dir})

# pkg-config: the libraries in link order, the Debian packages' own .pc files as requirements.
configure_file(${CMAKE_SOURCE_DIR}/cmake/shadelab.pc.in ${CMAKE_BINARY_DIR}/shadelab.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/shadelab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The .deb: the tool and the framework; its dependencies are the Debian packages we build with.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shadelab)
set(CPACK_PACKAGE_VENDOR "shadelab")
set(CPACK_PACKAGE_CONTACT "shadelab developers <shadelab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "real-time shading lab: OpenGL 3.3 framework, reference ray tracer, image metrics")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libepoxy-dev, libegl-dev, libegl-mesa0, libgl1-mesa-dri, libglfw3-dev, libglm-dev, libstb-dev, libtinyobjloader-dev, libtinygltf-dev, libfmt-dev, zlib1g-dev, libembree-dev, pkg-config")
include(CPack)
