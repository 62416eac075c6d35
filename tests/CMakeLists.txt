include(GoogleTest)

# vekta_test(NAME LABEL src...): one GoogleTest binary; LABEL is "unit" (CI) or "validation".
function(vekta_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vekta_cli GTest::gtest_main vekta_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

vekta_test(test_spectral unit spectral/test_quadrature.cpp spectral/test_lagrange.cpp)
vekta_test(test_geometry unit geometry/test_topology.cpp geometry/test_curvature.cpp
                              geometry/test_erythrocyte.cpp geometry/test_ellipsoid.cpp)
vekta_test(test_io unit io/test_scene_config.cpp)

# The CLI tests run the real binary.
vekta_test(test_cli unit cli/test_simulate_cli.cpp)
target_compile_definitions(test_cli PRIVATE
  VEKTA_BINARY="$<TARGET_FILE:vekta>" VEKTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli vekta)
