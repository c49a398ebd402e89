# The core: scene model, loading and validation, camera, image files. No GL.
add_library(whitted_core STATIC
  core/input_file.cpp
  core/output_file.cpp
  core/output_tree.cpp
  core/paths.cpp
  core/data_files.cpp
  core/signal_cleanup.cpp
  core/child_processes.cpp
  core/printable.cpp
  core/edit_distance.cpp
  core/number_text.cpp
  core/glsl_text.cpp
  core/progress.cpp
  core/json_file.cpp
  core/scene_loader.cpp
  core/camera.cpp
  core/secondary_ray_cells.cpp
  core/camera_orbit.cpp
  core/scene_writer.cpp
  core/image_io.cpp
  core/png_codec.cpp
  core/exr_codec.cpp
  core/image_plugin.cpp
  core/image_compare.cpp
  core/panorama_io.cpp)
target_include_directories(whitted_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(whitted_core PRIVATE WHITTED_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(whitted_core PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE PNG::PNG OpenEXR::OpenEXR
                      OpenEXR::OpenEXRCore ${CMAKE_DL_LIBS})
whitted_warnings(whitted_core)

# The OpenImageIO plugin (core/image_plugin_abi.h): every other image format
# and the contact sheet's text, loaded with dlopen only when needed. In
# build/lib, where whitted looks for it (../lib from build/bin).
add_library(whitted_oiio MODULE oiio_plugin/whitted_oiio.cpp)
target_include_directories(whitted_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(whitted_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(whitted_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME whitted_oiio
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
whitted_warnings(whitted_oiio)

# The GL layer: contexts, program assembly, upload, the render pass.
add_library(whitted_gl STATIC
  gl/gl.cpp
  gl/context.cpp
  gl/driver_threads.cpp
  gl/context_egl.cpp
  gl/context_osmesa.cpp
  gl/shader_source.cpp
  gl/undefined_checks.cpp
  gl/program.cpp
  gl/program_features.cpp
  gl/scene_upload.cpp
  gl/sphere_bvh.cpp
  gl/render_pass.cpp
  gl/offscreen.cpp
  gl/presenter.cpp
  gl/accumulator.cpp)
# OSMesa: its headers only; the library is opened with dlopen (context_osmesa.cpp).
target_link_libraries(whitted_gl PUBLIC whitted_core glad PkgConfig::EGL PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(whitted_gl PRIVATE ${OSMESA_INCLUDE_DIRS})

whitted_warnings(whitted_gl)

# The CPU reference tracer: the spec's model in double precision, no GL.
add_library(whitted_reference STATIC
  reference/optics.cpp
  reference/reference_tracer.cpp
  reference/ray_tree.cpp)
target_link_libraries(whitted_reference PUBLIC whitted_core Threads::Threads)
whitted_warnings(whitted_reference)

# The numerical stress suite: shader against reference on hazardous scenes.
add_library(whitted_stress STATIC
  stress/stress_suite.cpp)
target_link_libraries(whitted_stress PUBLIC whitted_gl whitted_reference)
whitted_warnings(whitted_stress)

# The benchmark sweep: frame time and error over the trace settings, the
# Pareto front, and the CSV, JSON and SVG it is written as.
add_library(whitted_bench STATIC
  bench/list_parsing.cpp
  bench/scene_generator.cpp
  bench/sweep.cpp
  bench/pareto.cpp
  bench/format.cpp
  bench/result_files.cpp
  bench/plots.cpp
  bench/time_model.cpp)
target_link_libraries(whitted_bench PUBLIC whitted_gl whitted_reference)
whitted_warnings(whitted_bench)

# The interactive viewer: GLFW window, Dear ImGui panel, progressive
# refinement, hot reload, the ray inspector.
add_library(whitted_viewer STATIC
  viewer/window.cpp
  viewer/file_watch.cpp
  viewer/viewer_script.cpp
  viewer/script_runner.cpp
  viewer/layout.cpp
  viewer/input.cpp
  viewer/tile_plan.cpp
  viewer/cost_map.cpp
  viewer/cost_prior.cpp
  viewer/render_session.cpp
  viewer/trace_thread.cpp
  viewer/inspector.cpp
  viewer/panel_text.cpp
  viewer/panel.cpp
  viewer/viewer.cpp)
target_link_libraries(whitted_viewer PUBLIC whitted_gl whitted_reference glfw PkgConfig::IMGUI)
whitted_warnings(whitted_viewer)

# The classroom: the course's exercises and their checker (whitted check),
# and the contact sheet of the slides' depth sequence (whitted sheet).
add_library(whitted_classroom STATIC
  classroom/exercise_manifest.cpp
  classroom/probe_set.cpp
  classroom/citations.cpp
  classroom/pixel_regions.cpp
  classroom/isolated_render.cpp
  classroom/exercise_check.cpp
  classroom/contact_sheet.cpp
  classroom/submissions.cpp
  classroom/check_process.cpp
  classroom/gradebook.cpp)
target_link_libraries(whitted_classroom PUBLIC whitted_gl whitted_reference)
whitted_warnings(whitted_classroom)

# whitted serve: the exercises in a browser (cpp-httplib), the page bundled
# from app/web by esbuild at build time (npm ci from the lockfile).
add_library(whitted_serve STATIC
  serve/web_course.cpp
  serve/class_roster.cpp
  serve/slow_clients.cpp
  serve/server.cpp)
target_link_libraries(whitted_serve PUBLIC whitted_classroom PRIVATE PkgConfig::HTTPLIB Threads::Threads)
whitted_warnings(whitted_serve)
add_subdirectory(web)

# The front end: one executable with subcommands.
add_executable(whitted
  cli/main.cpp
  cli/scene_flags.cpp
  cli/vocabulary.cpp
  cli/render_command.cpp
  cli/reference_command.cpp
  cli/compare_command.cpp
  cli/stress_command.cpp
  cli/explain_command.cpp
  cli/view_command.cpp
  cli/check_command.cpp
  cli/sheet_command.cpp
  cli/bench_command.cpp
  cli/grade_command.cpp
  cli/exercise_command.cpp
  cli/serve_command.cpp)
target_link_libraries(whitted PRIVATE whitted_gl whitted_reference whitted_stress whitted_viewer whitted_classroom whitted_serve whitted_bench CLI11::CLI11 Threads::Threads)
whitted_warnings(whitted)
# Built with the executable, so that every build has its plugin beside it.
add_dependencies(whitted whitted_oiio whitted_web)

# cmake --install build --prefix P: P/bin/whitted, its plugin in P/lib
# (where image_plugin.cpp looks: ../lib from the executable), and the data
# in P/share/whitted, where the executable finds it (shader_dir,
# data_file) from any working directory.
install(TARGETS whitted RUNTIME DESTINATION bin)
install(TARGETS whitted_oiio LIBRARY DESTINATION lib)
