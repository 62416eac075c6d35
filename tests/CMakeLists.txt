include(GoogleTest)

# One GoogleTest binary per layer folder: tests/<layer>/test_*.cpp -> test_<layer>, label
# "unit" (CI); tests/<layer>/validate_*.cpp -> validate_<layer>, label "validation"
# (slow; run with scripts/validate.sh, never in CI).
function(vekta_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vekta_cli GTest::gtest_main vekta_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VEKTA_BINARY="$<TARGET_FILE:vekta>" VEKTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VEKTA_PROJECT_VERSION="${PROJECT_VERSION}"
    # Debian's interpreter, where scripts/setup.sh installs python3-h5py and python3-meshio.
    VEKTA_PYTHON="/usr/bin/python3"
    # Open MPI's launcher (FindMPI), for the protocol sweeps under mpirun.
    VEKTA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${name} vekta)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 120)
endfunction()

file(GLOB layers LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(layer ${layers})
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${layer} OR layer STREQUAL "benchmarks" OR
     (layer STREQUAL "render" AND NOT TARGET vekta_render))
    continue()
  endif()
  file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  file(GLOB validation_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/validate_*.cpp)
  if(unit_sources)
    vekta_test(test_${layer} unit ${unit_sources})
  endif()
  if(validation_sources)
    vekta_test(validate_${layer} validation ${validation_sources})
  endif()
endforeach()

# No layer includes a layer above it (the graph the build links; scripts/check_layers.py).
add_test(NAME LayerIncludes
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${VEKTA_LAYER_GRAPH})
set_tests_properties(LayerIncludes PROPERTIES LABELS unit)
