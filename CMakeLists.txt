cmake_minimum_required(VERSION 3.25)
project(whitted VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WHITTED_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(WHITTED_BUILD_TESTS "Build the test suite" ON)

# Everything lands in build/bin so the README's paths hold for every preset.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(app)

# The data beside the installed executable: the tracer's shaders and the
# exercises (shaders/exercises, whose manifest names ../../scenes/...), the
# scenes, their panoramas and the stress suite.
install(DIRECTORY shaders/ DESTINATION share/whitted/shaders)
install(DIRECTORY scenes/ DESTINATION share/whitted/scenes PATTERN "*.py" EXCLUDE)

# libFuzzer targets (docs/hardening.md): only with WHITTED_FUZZ=ON (the "fuzz" preset).
if(WHITTED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(WHITTED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
