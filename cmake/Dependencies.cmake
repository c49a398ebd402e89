# All dependencies come from Debian 12 packages (scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
# PNG and EXR, the formats whitted writes and reads on every run, go through
# libpng and OpenEXR directly; OpenImageIO (some 270 shared libraries, half
# a second to load) only links the plugin whitted_oiio, opened with dlopen
# for the other formats and the contact sheet's text (app/core/image_plugin.hpp).
find_package(PNG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(OpenImageIO REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# whitted serve's HTTP server (Debian's libcpp-httplib-dev, 0.11).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# The page of whitted serve: bundled by esbuild, installed by npm ci from app/web's lockfile.
find_program(NODE_EXECUTABLE NAMES node nodejs REQUIRED)
find_program(NPM_EXECUTABLE npm REQUIRED)

# Debian's OpenImageIO target names /usr/include/opencv4, which does not exist
# unless OpenCV's headers are installed; CMake refuses missing include dirs.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

# The GL loader is generated at build time from the spec bundled with
# python3-glad (--reproducible: no network, same output every time).
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5
          --extensions GL_KHR_debug --out-path ${GLAD_OUT} c
  COMMENT "Generating the OpenGL 4.5 core loader with glad"
  VERBATIM)
add_library(glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
