# Tests: unit (no GL), gl (one headless EGL context per process), window (under xvfb-run), cli.
find_package(GTest REQUIRED)
include(GoogleTest)
set_source_files_properties(test_support.cpp PROPERTIES COMPILE_DEFINITIONS "${SHADELAB_SOURCE_DIR_DEFINE}")

add_executable(unit_tests
  test_support.cpp
  unit/test_brdf_analysis.cpp
  unit/test_brdf_file.cpp
  unit/test_fuzz_replay.cpp
  unit/test_gltf.cpp
  unit/test_gltf_errors.cpp
  unit/test_golf.cpp
  unit/test_image_io.cpp
  unit/test_environment.cpp
  unit/test_lecture_matrices.cpp
  unit/test_metrics.cpp
  unit/test_obj.cpp
  unit/test_keyboard.cpp
  unit/test_volume.cpp
  unit/test_orbit.cpp
  unit/test_params.cpp
  unit/test_plane.cpp
  unit/test_pcg.cpp
  unit/test_procedural.cpp
  unit/test_scene_export.cpp
  unit/test_scene_file.cpp
  unit/test_scene_graph.cpp
  unit/test_system_values.cpp
  unit/test_instrument.cpp
  unit/test_shader_dialect.cpp
  unit/test_shader_log.cpp
  unit/test_shader_source.cpp
  unit/test_shapes.cpp
  unit/test_tangents.cpp
  unit/test_teapot.cpp
)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/fuzz)
# stb (its writers) only to make test files in formats shadelab reads but does not write.
# nlohmann: the scene-file tests read the format's internal headers.
target_link_libraries(unit_tests PRIVATE shadelab_import shadelab_explain shadelab_trace shadelab_compare shadelab_scenefile nlohmann_json::nlohmann_json PkgConfig::STB GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# One process, one context: shaders compile at the first draw (tens of ms), so the GL tests share it.
add_executable(gl_tests
  test_support.cpp
  gl/floor_physics.cpp
  gl/gl_environment.cpp
  gl/scene_draw.cpp
  gl/test_gl_blocks.cpp
  gl/test_gl_brdf_lab.cpp
  gl/test_gl_diffuse.cpp
  gl/test_gl_entry.cpp
  gl/test_gl_foreign.cpp
  gl/test_gl_screen.cpp
  gl/test_gl_channels.cpp
  gl/test_gl_keyboard.cpp
  gl/test_gl_shadertoy_cube.cpp
  gl/test_gl_shadertoy_json.cpp
  gl/test_gl_wild.cpp
  gl/test_gl_directives.cpp
  gl/test_gl_envmap.cpp
  gl/test_gl_lower_bound.cpp
  gl/test_gl_fur.cpp
  gl/test_gl_gltf.cpp
  gl/test_gl_model_materials.cpp
  gl/test_gl_lights.cpp
  gl/test_gl_live.cpp
  gl/test_gl_shadows.cpp
  gl/test_gl_soft_shadows.cpp
  gl/test_gl_transformed.cpp
  gl/test_gl_mirror.cpp
  gl/test_gl_normalmap.cpp
  gl/test_gl_phong.cpp
  gl/test_gl_objects.cpp
  gl/test_gl_program.cpp
  gl/test_gl_raw.cpp
  gl/test_gl_scene_file.cpp
  gl/test_gl_trace.cpp
  gl/test_gl_trace_records.cpp
  gl/test_gl_brdf_file.cpp
  gl/test_gl_tracer.cpp
  gl/test_gl_check.cpp
)
target_include_directories(gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gl_tests PRIVATE shadelab_bench shadelab_live shadelab_explain shadelab_trace shadelab_compare GTest::gtest)
add_test(NAME gl_tests COMMAND gl_tests)
# The GL suite again on a second driver, Mesa's softpipe (another rasterizer and texture unit, no
# MSAA): the goldens by the calibrated FLIP rule (tests/gl/gl_environment.cpp), every physics and
# behaviour test as on llvmpipe. Not under the sanitizers: it is the same code, 4x slower.
if(NOT SHADELAB_SANITIZE)
  add_test(NAME gl_tests_softpipe COMMAND gl_tests)
  set_tests_properties(gl_tests_softpipe PROPERTIES
    ENVIRONMENT "GALLIUM_DRIVER=softpipe;SHADELAB_EXPECT_RENDERER=softpipe")
endif()

add_executable(window_tests test_support.cpp gl/test_window.cpp gl/test_viewer.cpp
  gl/test_viewer_reference.cpp)
target_include_directories(window_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(window_tests PRIVATE shadelab_app GTest::gtest_main)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # -noreset: by default the X server resets when its last client leaves, and a window opened in
  # that moment fails (the viewer tests open and close one per scene).
  add_test(NAME window_tests COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:window_tests>)
else()
  message(WARNING "xvfb-run not found: the window tests will not run (scripts/bootstrap installs xvfb)")
endif()
add_test(NAME window_no_display COMMAND env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:window_tests>
  --gtest_filter=NoDisplay.*:Viewer.BadOptions*)

add_test(NAME cli_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:shadelab>)
add_test(NAME cli_explain_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli_explain.sh
  $<TARGET_FILE:shadelab>)
add_test(NAME cli_trace_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli_trace.sh
  $<TARGET_FILE:shadelab>)
add_test(NAME cli_brdf_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli_brdf.sh
  $<TARGET_FILE:shadelab>)
# grade's points, JUnit and Gradescope, and --as brdf (grade's memory limit leaves no room for
# the sanitizers' shadow memory: not under them).
if(NOT SHADELAB_SANITIZE)
  add_test(NAME grade_outputs_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_grade_outputs.sh
    $<TARGET_FILE:shadelab> $<TARGET_FILE:clip_frame>)
endif()
# Clips: `render -o clip.mp4|webm|gif` decoded back (tools/clip_frame.cpp) frame by frame against
# `render --time`, and the progress bars on a terminal only.
add_executable(clip_frame tools/clip_frame.cpp)
target_link_libraries(clip_frame PRIVATE shadelab_clip)
add_test(NAME clip_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_clips.sh
  $<TARGET_FILE:shadelab> $<TARGET_FILE:clip_frame>)
# `check` against the students' bugs of tests/mutants/shader_bugs.json: every one that applies
# to a technique fails a named property, every shipped shader passes; on softpipe each bug
# against its first technique. A process per check; not worth repeating under the sanitizers.
if(NOT SHADELAB_SANITIZE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME check_mutants COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mutants.py $<TARGET_FILE:shadelab>)
  # grade over a class of every kind of submission; the report in Chromium (needs web/'s npm).
  add_test(NAME grade_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_grade.sh
    $<TARGET_FILE:shadelab>)
  add_test(NAME check_mutants_softpipe COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mutants.py $<TARGET_FILE:shadelab> --driver softpipe
    --first)
endif()

if(SHADELAB_SANITIZE)
  # Mesa unloads its driver at eglTerminate, so LeakSanitizer cannot name (or suppress) what the
  # driver keeps until exit. Processes that load a driver run without leak detection; the unit
  # tests, which cover every loader and the CPU-side code, keep it.
  set_tests_properties(gl_tests window_tests window_no_display cli_tests cli_explain_tests
    cli_trace_tests cli_brdf_tests clip_tests PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# The web build (scripts/web, which scripts/test runs first) in headless Chromium against this
# build's `shadelab render`: web/test/browser.mjs. Not under the sanitizers (the browser is the
# same either way).
if(NOT SHADELAB_SANITIZE)
  find_program(NODE node)
  add_test(NAME web_tests COMMAND ${NODE} ${CMAKE_SOURCE_DIR}/web/test/browser.mjs
    ${CMAKE_SOURCE_DIR}/build/web $<TARGET_FILE:shadelab>)
endif()

# The gates' own tests read the sources, not a build: once, in the test tree.
if(NOT SHADELAB_SANITIZE)
  add_test(NAME check_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_check_layers.sh)
  add_test(NAME check_size COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_check_size.sh)
  add_test(NAME check_abi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_check_abi.sh)
endif()

# The installed package and examples/my-app against it; the .deb. Not under the sanitizers (the
# installed static libraries would carry them into an app built without).
if(NOT SHADELAB_SANITIZE)
  add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_install.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
endif()
