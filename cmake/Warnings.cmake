# Warnings are errors for vekta's own targets; third-party headers are included as SYSTEM.
add_library(vekta_warnings INTERFACE)
target_compile_options(vekta_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough -Werror
  # GCC 12 reports false maybe-uninitialized errors inside its own avx512fintrin.h when Eigen
  # is built with -march=native on AVX-512 machines (GCC bug 105593).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_library(vekta_options INTERFACE)
target_link_libraries(vekta_options INTERFACE vekta_warnings)
if(VEKTA_NATIVE AND NOT VEKTA_SANITIZE)
  target_compile_options(vekta_options INTERFACE -march=native)
endif()
if(VEKTA_SANITIZE)
  target_compile_options(vekta_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(vekta_options INTERFACE -fsanitize=address,undefined)
endif()
