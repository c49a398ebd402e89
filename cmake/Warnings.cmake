# Project warning set, applied to our own targets only (never to generated glad code).
function(whitted_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                         # GCC 12 false positive on "literal" + std::string (GCC bug 105329).
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(WHITTED_SANITIZE)
    # GCC 12's flow analysis misreads ASan/UBSan instrumentation and flags
    # libstdc++ internals (<regex>'s std::function moves) as maybe-uninitialized.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  endif()
  if(WHITTED_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
