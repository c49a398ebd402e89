# Every test runs through CTest. GL tests never skip: without a context they fail.
find_package(GTest REQUIRED)
include(GoogleTest)

# whitted_test(NAME SOURCES... [LIBS libs...]): a GoogleTest executable whose
# cases are registered one by one with CTest, run from the source tree.
function(whitted_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WHITTED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WHITTED_BINARY="$<TARGET_FILE:whitted>")
  whitted_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

whitted_test(gl_render_test gl_render_test.cpp LIBS whitted_gl)
whitted_test(backend_test backend_test.cpp LIBS whitted_core nlohmann_json::nlohmann_json)
add_dependencies(backend_test whitted)
