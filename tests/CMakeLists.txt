# Every test runs through CTest. GL tests never skip: without a context they fail.
find_package(GTest REQUIRED)
include(GoogleTest)

# whitted_test(NAME SOURCES... [LIBS libs...] [PREFIX prefix] [GL]): a
# GoogleTest executable whose cases are registered one by one with CTest, run
# from the source tree; PREFIX is prepended to each case's CTest name; GL
# marks tests that create GL contexts (themselves or through `whitted`): they
# carry the CTest label "gl" (`ctest -L gl`, or `-LE gl` on a machine without).
function(whitted_test name)
  cmake_parse_arguments(T "GL" "PREFIX" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WHITTED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WHITTED_BINARY="$<TARGET_FILE:whitted>")
  # Test code at -O1 compiles a third faster than at -O3 (build time is most
  # of CI's, .ci/run); it drives whitted and the libraries, which stay optimised.
  target_compile_options(${name} PRIVATE -O1)
  whitted_warnings(${name})
  set(labels "")
  if(T_GL)
    set(labels PROPERTIES LABELS gl)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_PREFIX}" ${labels})
endfunction()

whitted_test(gl_render_test gl_render_test.cpp LIBS whitted_gl whitted_viewer OpenImageIO::OpenImageIO GL)
whitted_test(backend_test backend_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json GL)
add_dependencies(backend_test whitted)

# PREFIX: `ctest -R scene_loader` / `-R cli_errors` select these cases.
whitted_test(scene_loader_test scene_loader_test.cpp LIBS whitted_core PREFIX scene_loader.)
whitted_test(cli_errors_test cli_errors_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json PREFIX cli_errors. GL)
add_dependencies(cli_errors_test whitted)
# Issue 15: one definition of the scene options, refusals with a reason; progress on stderr.
whitted_test(cli_options_test cli_options_test.cpp LIBS nlohmann_json::nlohmann_json PREFIX cli_options. GL)
add_dependencies(cli_options_test whitted)
whitted_test(progress_test progress_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json PREFIX progress. GL)
add_dependencies(progress_test whitted)
whitted_test(reference_test reference_test.cpp LIBS whitted_reference PREFIX reference.)
whitted_test(explain_test explain_test.cpp LIBS whitted_reference PREFIX explain.)
add_dependencies(explain_test whitted)
# Issue 13: inputs checked before use, outputs that never replace one, signals, strict JSON.
whitted_test(file_safety_test file_safety_test.cpp LIBS whitted_core PREFIX file_safety.)
whitted_test(image_compare_test image_compare_test.cpp LIBS whitted_core PREFIX image_compare.)
# Issue 14: PNG and EXR through libpng and OpenEXR give OpenImageIO's values;
# other formats through the plugin (built beside the tests, in build/lib).
whitted_test(image_io_test image_io_test.cpp LIBS whitted_core OpenImageIO::OpenImageIO ZLIB::ZLIB PREFIX image_io.)
add_dependencies(image_io_test whitted whitted_oiio)

# The numerical stress suite (scenes/stress/suite.json): one CTest per case,
# each asserting its bound; then the negative control.
# CMake's JSON parser takes no comments: the file's own lines of // go first.
file(READ ${PROJECT_SOURCE_DIR}/scenes/stress/suite.json STRESS_SUITE)
string(REGEX REPLACE "(^|\n)[ \t]*//[^\n]*" "\\1" STRESS_SUITE "${STRESS_SUITE}")
string(JSON STRESS_CASES LENGTH "${STRESS_SUITE}" cases)
math(EXPR STRESS_LAST "${STRESS_CASES} - 1")
foreach(i RANGE ${STRESS_LAST})
  string(JSON case_name GET "${STRESS_SUITE}" cases ${i} name)
  add_test(NAME stress.${case_name} COMMAND whitted stress --case ${case_name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(stress.${case_name} PROPERTIES LABELS gl)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/stress/suite.json)
whitted_test(stress_teeth_test stress_teeth_test.cpp LIBS nlohmann_json::nlohmann_json PREFIX stress_teeth. GL)
add_dependencies(stress_teeth_test whitted)
whitted_test(shader_vs_reference_test shader_vs_reference_test.cpp LIBS whitted_gl whitted_reference PREFIX accuracy. GL)
# Issue 27: the situations where one rule of the shader decides the picture or the ray counts.
whitted_test(shader_situations_test shader_situations_test.cpp LIBS whitted_gl whitted_reference PREFIX situations. GL)
# The viewer needs an X server: each case starts its own Xvfb (xvfb-run -a).
whitted_test(viewer_test viewer_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json PREFIX viewer. GL)
add_dependencies(viewer_test whitted)
# The viewer's parts that need no display: layout, input, tiles, script, inspector geometry.
whitted_test(viewer_parts_test viewer_parts_test.cpp LIBS whitted_viewer PREFIX viewer_parts.)
whitted_test(camera_edit_test camera_edit_test.cpp LIBS whitted_core PREFIX camera_edit.)
# Issue 7: --timeout, determinism, errors that name the fix, limits.
whitted_test(hardening_test hardening_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json PREFIX hardening. GL)
add_dependencies(hardening_test whitted)
whitted_test(ray_stats_test ray_stats_test.cpp LIBS whitted_gl whitted_reference PREFIX ray_stats. GL)
# Issue 6: the exercises' checker and the contact sheet.
whitted_test(exercise_check_test exercise_check_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json PREFIX exercise. GL)
add_dependencies(exercise_check_test whitted)
# Issue 22: every view and probe case cites the sentences of the student's text that state its rules (no GL).
whitted_test(exercise_citations_test exercise_citations_test.cpp LIBS whitted_classroom PREFIX exercise_cite.)
whitted_test(course_mode_test course_mode_test.cpp LIBS whitted_gl whitted_reference PREFIX course_mode. GL)
add_dependencies(course_mode_test whitted)
# Issue 12: whitted grade (a class into a gradebook) and whitted exercise (a student's copy).
whitted_test(grade_test grade_test.cpp LIBS whitted_classroom nlohmann_json::nlohmann_json PREFIX grade. GL)
add_dependencies(grade_test whitted)
# Issue 23: a submission touches nothing but its own row (no GL: the output
# folder, names, includes, the walk; the whole class is hostile.class).
whitted_test(grade_safety_test grade_safety_test.cpp LIBS whitted_classroom nlohmann_json::nlohmann_json PREFIX grade_safety.)
# Issue 25: one supervisor of child processes, and a check's typed result.
whitted_test(child_processes_test child_processes_test.cpp LIBS whitted_classroom PREFIX supervisor.)
# Issue 5: `whitted bench`, its Pareto front and its error handling.
whitted_test(bench_test bench_test.cpp LIBS whitted_bench nlohmann_json::nlohmann_json PREFIX bench. GL)
whitted_test(bench_plot_test bench_plot_test.cpp LIBS whitted_bench nlohmann_json::nlohmann_json PREFIX bench_plot.)
add_dependencies(bench_test whitted)
whitted_test(sphere_bvh_test sphere_bvh_test.cpp LIBS whitted_bench PREFIX bvh. GL)
# The speed-only program variants (the scene copy, its constants, the one-sample program) keep the bits.
whitted_test(secondary_ray_cells_test secondary_ray_cells_test.cpp LIBS whitted_core PREFIX cells.)
whitted_test(program_variants_test program_variants_test.cpp LIBS whitted_gl PREFIX variants. GL)

# Issue 13: the hostile-input suite (tests/hostile/, docs/hardening.md): hundreds
# of generated cases, one CTest test per group. Each run works in a temporary
# directory the script creates and removes; the source tree is only read.
# Under a sanitizer every process is about 3x slower: the time limits scale.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(HOSTILE_TIME_SCALE 1)
set(HOSTILE_MEMORY_MB 3072)
if(WHITTED_SANITIZE)
  set(HOSTILE_TIME_SCALE 3)
  set(HOSTILE_MEMORY_MB 6144)
endif()
foreach(group cli render reference explain compare sheet stress check bench view grade exercise scale signals class)
  add_test(NAME hostile.${group}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_hostile.py
                   --whitted $<TARGET_FILE:whitted> --source ${PROJECT_SOURCE_DIR} --group ${group}
                   --time-scale ${HOSTILE_TIME_SCALE} --memory-mb ${HOSTILE_MEMORY_MB}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(hostile.${group} PROPERTIES TIMEOUT 1800)
  if(group MATCHES "^(render|sheet|stress|check|bench|view|grade|scale|signals|class)$")
    set_tests_properties(hostile.${group} PROPERTIES LABELS gl)
  endif()
endforeach()

# Issue 27: the mutation check of the shaders (docs/mutation.md). Every
# build checks that each mutant's edit still applies exactly once (no GL);
# the ten fast mutants must each be killed (about a minute). The whole run
# (an hour) is not part of CTest: scripts/mutate-shaders.py.
add_test(NAME mutants.apply COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate-shaders.py --check)
add_test(NAME mutants.fast
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate-shaders.py --fast --no-baseline --build ${CMAKE_BINARY_DIR})
set_tests_properties(mutants.fast PROPERTIES LABELS gl TIMEOUT 900)

# Issue 22: the three sets of files written without reading the checker
# (docs/teaching.md, "How far the checker can be trusted"): every verdict
# must stay the recorded one (the meant verdict, or a known miss).
foreach(set independent independent2 independent3 independent4)
  add_test(NAME exercise.${set}
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/independent-check.py --set ${set} --regression
                   --whitted $<TARGET_FILE:whitted> --jobs 2)
  set_tests_properties(exercise.${set} PROPERTIES LABELS gl TIMEOUT 1500 COST 1000)
endforeach()

# Issue 15: cmake --install into a temporary prefix; the installed whitted
# and build/bin/whitted run render, stress, check and bench from elsewhere.
add_test(NAME install.from_anywhere
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} $<TARGET_FILE:whitted>)
set_tests_properties(install.from_anywhere PROPERTIES LABELS gl TIMEOUT 600)

# Issue 15: the pictures in docs/images are what scripts/docs-images.sh makes from the current code.
add_test(NAME docs.images COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_images_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:whitted>)
set_tests_properties(docs.images PROPERTIES LABELS gl TIMEOUT 900)

# Issue 26: whitted serve. The page in a real browser (Debian's chromium,
# headless, WebGL2 on SwiftShader) driven by puppeteer-core from the build's
# npm ci; a class of 30 simulated students; the server's hostile cases. A
# missing chromium fails these tests, never skips them.
set(WEB_MODULES ${CMAKE_BINARY_DIR}/web-npm/node_modules)
foreach(web student_session preview_vs_render class_of_30)
  add_test(NAME web.${web}
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/${web}.mjs --whitted $<TARGET_FILE:whitted>
                   --modules ${WEB_MODULES} --source ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/web-${web}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web.${web} PROPERTIES LABELS "gl;web" TIMEOUT 900 COST 800)
endforeach()
add_test(NAME hostile.serve
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/serve_hostile.py
                 --whitted $<TARGET_FILE:whitted> --source ${PROJECT_SOURCE_DIR} --time-scale ${HOSTILE_TIME_SCALE}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(hostile.serve PROPERTIES LABELS gl TIMEOUT 900)

# Issue 24: the docs stay true. The marked command examples run in a scratch
# directory (GL); the exercises' view tables, cli.md's generated options
# section and the paths of one machine are checked without GL.
add_test(NAME docs.examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py --only examples
                 --whitted $<TARGET_FILE:whitted> --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
set_tests_properties(docs.examples PROPERTIES LABELS gl TIMEOUT 600)
foreach(check views reference paths)
  add_test(NAME docs.${check}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py --only ${check}
                   --whitted $<TARGET_FILE:whitted> --source ${PROJECT_SOURCE_DIR})
endforeach()
