# Writes the build's provenance, the project version and the source's git commit, into a C++
# source (cmake -P, run at every build by the vekta_build_info target in src/CMakeLists.txt).
# The file is rewritten only when its text changes, so an unchanged commit rebuilds nothing.
#   -DSOURCE_DIR=<tree> -DVERSION=<x.y.z> -DIN=<template> -DOUT=<generated .cpp>
# The commit is `git describe --always --dirty` ("-dirty": the tree had uncommitted changes),
# or "unknown" outside a git checkout or without git.
set(VEKTA_GIT_COMMIT "unknown")
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE commit RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(rc EQUAL 0 AND NOT commit STREQUAL "")
    set(VEKTA_GIT_COMMIT "${commit}")
  endif()
endif()
set(VEKTA_VERSION "${VERSION}")
configure_file(${IN} ${OUT}.new @ONLY)
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.new)
