# Libraries, one per layer (ARCHITECTURE.md): each links only the layers below it.
add_library(shadelab_base STATIC
  base/brdf_file.cpp
  base/color.cpp
  base/file.cpp
  base/file_watch.cpp
  base/glsl_text.cpp
  base/image.cpp
  base/image_io.cpp
  base/number.cpp
  base/params.cpp
  base/png_encode.cpp
  base/shader_dialect.cpp
  base/shader_log.cpp
  base/shader_params.cpp
  base/shader_source.cpp
)
# Installed, the headers sit in include/shadelab/<layer>/: users include <shadelab/raster/...>,
# our headers include each other as "base/...".
# The shader folder too: shaders/common/abi.h is the one header C++ and GLSL share (installed
# as include/shadelab/common/abi.h).
target_include_directories(shadelab_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:include/shadelab> $<INSTALL_INTERFACE:include>)
# glm's names every user of our headers must see the same way.
target_compile_definitions(shadelab_base PUBLIC GLM_FORCE_XYZW_ONLY)
target_link_libraries(shadelab_base PUBLIC $<BUILD_INTERFACE:shadelab_flags> glm::glm fmt::fmt PRIVATE PkgConfig::STB ZLIB::ZLIB)

add_library(shadelab_scene STATIC
  scene/camera.cpp
  scene/environment.cpp
  scene/keyboard.cpp
  scene/material.cpp
  scene/mesh.cpp
  scene/motion.cpp
  scene/node.cpp
  scene/orbit.cpp
  scene/plane.cpp
  scene/procedural.cpp
  scene/recipes.cpp
  scene/shapes.cpp
  scene/system_values.cpp
  scene/surface_maps.cpp
  scene/tangents.cpp
  scene/volume.cpp
  scene/teapot.cpp
)
target_link_libraries(shadelab_scene PUBLIC shadelab_base)

# Model files (OBJ, glTF 2.0) into scenes: the importers, above the scene data they fill.
add_library(shadelab_import STATIC
  import/gltf.cpp
  import/gltf_accessors.cpp
  import/gltf_container.cpp
  import/gltf_materials.cpp
  import/model.cpp
  import/obj.cpp
  import/obj_materials.cpp
)
target_link_libraries(shadelab_import PUBLIC shadelab_scene PRIVATE tinyobjloader::tinyobjloader
  PkgConfig::TINYGLTF)

add_library(shadelab_gpu STATIC
  gpu/buffer.cpp
  gpu/context.cpp
  gpu/cube_target.cpp
  gpu/cubemap.cpp
  gpu/debug.cpp
  gpu/framebuffer.cpp
  gpu/program.cpp
  gpu/query.cpp
  gpu/shadow_maps.cpp
  gpu/texture.cpp
)
if(EMSCRIPTEN)
  target_sources(shadelab_gpu PRIVATE gpu/context_web.cpp)
  target_link_libraries(shadelab_gpu PUBLIC shadelab_base)
else()
  target_sources(shadelab_gpu PRIVATE gpu/context_egl.cpp gpu/context_glfw.cpp)
  target_link_libraries(shadelab_gpu PUBLIC shadelab_base PkgConfig::EPOXY PRIVATE glfw)
endif()

add_library(shadelab_raster STATIC
  raster/blocks.cpp
  raster/gpu_mesh.cpp
  raster/dialect_names.cpp
  raster/feed_values.cpp
  raster/feeds.cpp
  raster/frame_targets.cpp
  raster/pass_fur.cpp
  raster/pass_mirrors.cpp
  raster/pass_records.cpp
  raster/pass_screen.cpp
  raster/pass_screen_inputs.cpp
  raster/pass_shadow_debug.cpp
  raster/pass_shadows.cpp
  raster/pass_sky.cpp
  raster/record_shader.cpp
  raster/renderer.cpp
  raster/scene_gpu.cpp
  raster/scene_gpu_draw.cpp
  raster/scene_gpu_programs.cpp
  raster/techniques.cpp
)
target_link_libraries(shadelab_raster PUBLIC shadelab_scene shadelab_gpu)

# The built-in scenes.
add_library(shadelab_builtin STATIC
  builtin/common.cpp
  builtin/diffuse.cpp
  builtin/envmap.cpp
  builtin/fur.cpp
  builtin/mirror.cpp
  builtin/normalmap.cpp
  builtin/phong.cpp
  builtin/registry.cpp
  builtin/scene_spec.cpp
  builtin/scenegraph.cpp
)
target_link_libraries(shadelab_builtin PUBLIC shadelab_import)

# The scene-file format (docs/scene-format.md), above the scenes: a file loads as a SceneSpec, and a
# SceneSpec exports as a file. nlohmann stays inside (its headers are not installed).
add_library(shadelab_scenefile STATIC
  scenefile/animation.cpp
  scenefile/animation_parse.cpp
  scenefile/build.cpp
  scenefile/export.cpp
  scenefile/exporter.cpp
  scenefile/file_params.cpp
  scenefile/parts.cpp
  scenefile/pass_channels.cpp
  scenefile/recipe_json.cpp
  scenefile/scene_file.cpp
  scenefile/shadertoy_directives.cpp
  scenefile/shadertoy_export.cpp
  scenefile/shadertoy_json.cpp
  scenefile/values.cpp
)
target_link_libraries(shadelab_scenefile PUBLIC shadelab_builtin PRIVATE nlohmann_json::nlohmann_json)

# A scene on screen while a person edits it (the viewer's and the web page's): the renderer, the
# scenes and scene files together.
add_library(shadelab_live STATIC live/camera_input.cpp live/live_probe.cpp live/live_scene.cpp live/live_view.cpp)
target_link_libraries(shadelab_live PUBLIC shadelab_raster shadelab_scenefile shadelab_explain
  shadelab_trace shadelab_compare)

# Image metrics; no OpenGL.
add_library(shadelab_compare STATIC
  compare/flip.cpp
  compare/psnr_ssim.cpp
)
target_link_libraries(shadelab_compare PUBLIC shadelab_base)

# The CPU side of the contrast: no OpenGL here. Embree finds the hits; on the web, without it and
# without threads, our BVH does (trace/bvh.h), and there is no live reference (a worker thread).
add_library(shadelab_trace STATIC
  trace/bvh.cpp
  trace/golf.cpp
  trace/shading.cpp
  trace/tracer.cpp
  trace/probe.cpp
  trace/record_queue.cpp
  trace/records.cpp
  trace/shading_records.cpp
  trace/stepped.cpp
  trace/world.cpp
)
target_link_libraries(shadelab_trace PUBLIC shadelab_scene PRIVATE nlohmann_json::nlohmann_json)
if(NOT EMSCRIPTEN)
  find_package(embree 3 REQUIRED)
  find_package(Threads REQUIRED)
  target_sources(shadelab_trace PRIVATE trace/progressive.cpp)
  target_link_libraries(shadelab_trace PRIVATE embree Threads::Threads)
  target_compile_definitions(shadelab_trace PRIVATE SHADELAB_EMBREE)
endif()

# What explains a picture (src/explain/, above the rasterizer, the tracer and the metrics):
# `check`'s properties by family (the technique's physics against any shader, the rasterizer
# against the tracer on scenes made for each class of mistake), the shader instrumentation and
# the watch and NaN map on it, the probe's report, a scene's headless frames, grade's submission
# and its report.
add_library(shadelab_explain STATIC
  explain/brdf_analysis.cpp
  explain/brdf_eval.cpp
  explain/brdf_plots.cpp
  explain/brdf_report.cpp
  explain/brdf_sheet.cpp
  explain/brdf_views.cpp
  explain/check.cpp
  explain/check_frame.cpp
  explain/check_scenes.cpp
  explain/frames.cpp
  explain/grade_feedback.cpp
  explain/grade_outputs.cpp
  explain/grade_plots.cpp
  explain/grade_probe.cpp
  explain/grade_report.cpp
  explain/grade_rubric.cpp
  explain/grade_submission.cpp
  explain/instrument.cpp
  explain/page_template.cpp
  explain/plot_canvas.cpp
  explain/probe_report.cpp
  explain/probe_shaded.cpp
  explain/properties_environment.cpp
  explain/properties_fur.cpp
  explain/properties_lighting.cpp
  explain/properties_normal_map.cpp
  explain/shaded_trace.cpp
  explain/watch.cpp
)
# grade's report template (explain/grade_report.html) compiled in: the page is that file.
set(grade_template ${CMAKE_CURRENT_SOURCE_DIR}/explain/grade_report.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${grade_template})
file(READ ${grade_template} SHADELAB_GRADE_TEMPLATE)
configure_file(explain/grade_report_template.cpp.in grade_report_template.cpp @ONLY)
target_sources(shadelab_explain PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/grade_report_template.cpp)
# The student's feedback page (explain/feedback.html), compiled in the same way.
set(feedback_template ${CMAKE_CURRENT_SOURCE_DIR}/explain/feedback.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${feedback_template})
file(READ ${feedback_template} SHADELAB_FEEDBACK_TEMPLATE)
configure_file(explain/feedback_template.cpp.in feedback_template.cpp @ONLY)
target_sources(shadelab_explain PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/feedback_template.cpp)
target_link_libraries(shadelab_explain PUBLIC shadelab_raster shadelab_trace shadelab_compare
  shadelab_scenefile nlohmann_json::nlohmann_json PRIVATE PkgConfig::STB)

if(EMSCRIPTEN)
  # The page's program (web/): the rasterizer, the scenes and scene files, the tracer over our
  # BVH (the probe's), FLIP, check; no CLI.
  add_executable(shadelab_web page/main.cpp page/explain.cpp page/brdf.cpp ${shadelab_web_third_party})
  target_link_libraries(shadelab_web PRIVATE shadelab_live shadelab_trace shadelab_compare
    shadelab_explain)
  shadelab_web_link_options(shadelab_web)
  return()
endif()


# Clips (base/clip.h: .mp4, .webm, .gif) through FFmpeg's libraries: `render -o clip.mp4`, the
# viewer's recording, grade's feedback. A library of its own, above base; not on the web.
add_library(shadelab_clip STATIC base/clip.cpp base/clip_palette.cpp base/clip_read.cpp)
target_link_libraries(shadelab_clip PUBLIC shadelab_base PRIVATE PkgConfig::FFMPEG)

# The commands and the viewer, as a library so the window tests can drive the viewer.
add_library(shadelab_app STATIC
  app/bench_fur.cpp
  app/bench_json.cpp
  app/bench_print.cpp
  app/cmd_bench.cpp
  app/cmd_bench_trace.cpp
  app/cmd_brdf.cpp
  app/cmd_check.cpp
  app/cmd_compare.cpp
  app/cmd_grade.cpp
  app/grade_worker.cpp
  app/cmd_golf.cpp
  app/cmd_list.cpp
  app/cmd_export.cpp
  app/cmd_info.cpp
  app/cmd_new_shader.cpp
  app/exercises.cpp
  app/cmd_render.cpp
  app/cmd_trace.cpp
  app/cmd_probe.cpp
  app/contact_sheet.cpp
  app/options.cpp
  app/param_panel.cpp
  app/progress.cpp
  app/shader_dir.cpp
  app/viewer.cpp
  app/viewer_input.cpp
  app/viewer_keys.cpp
  app/viewer_panel.cpp
  app/viewer_record.cpp
  app/viewer_reference.cpp
)
target_link_libraries(shadelab_app PUBLIC shadelab_bench shadelab_live shadelab_explain shadelab_trace shadelab_compare shadelab_clip PRIVATE PkgConfig::IMGUI glfw PkgConfig::STB
  nlohmann_json::nlohmann_json)

add_executable(shadelab app/main.cpp app/cli_scene_commands.cpp app/cli_other_commands.cpp)
target_link_libraries(shadelab PRIVATE shadelab_app CLI11::CLI11)

# `cmake --install`: the binary finds ../share/shadelab/shaders next to itself; the framework's
# libraries, headers and CMake package: cmake/package.cmake.
install(TARGETS shadelab RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders/ DESTINATION share/shadelab/shaders)

set_source_files_properties(app/shader_dir.cpp PROPERTIES COMPILE_DEFINITIONS "${SHADELAB_SOURCE_DIR_DEFINE}")
