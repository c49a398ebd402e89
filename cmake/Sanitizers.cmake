# Sanitizer and fuzzing instrumentation (docs/hardening.md). Included before
# any target is defined, so the flags reach every target of the project
# (glad's generated loader included), compile and link alike.
set(WHITTED_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for all project targets, e.g. address,undefined (empty: none)")
option(WHITTED_FUZZ "Build the libFuzzer targets (tests/fuzz; clang only)" OFF)

if(WHITTED_SANITIZE)
  add_compile_options(-fsanitize=${WHITTED_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${WHITTED_SANITIZE})
  if(WHITTED_SANITIZE MATCHES "undefined")
    # Any UBSan report is fatal, so a test cannot pass with one.
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(WHITTED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WHITTED_FUZZ=ON needs clang (libFuzzer); use the \"fuzz\" preset (clang++-14)")
  endif()
  if(WHITTED_SANITIZE)
    message(FATAL_ERROR "WHITTED_FUZZ=ON brings its own sanitizers (address,undefined); leave WHITTED_SANITIZE empty")
  endif()
  # Coverage instrumentation and ASan/UBSan for the code under test; the
  # fuzzer executable itself links with -fsanitize=fuzzer (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=fuzzer-no-link,address,undefined)
endif()
