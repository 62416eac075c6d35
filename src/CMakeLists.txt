# libvekta: the engine. Layers: spectral -> geometry -> analysis -> config/io -> cli.
add_library(vekta_core
  core/units.cpp
  spectral/quadrature.cpp
  spectral/lagrange.cpp
  geometry/topology.cpp
  geometry/surface_mesh.cpp
  geometry/surface_geometry.cpp
  geometry/surface_quadrature.cpp
  geometry/reference_shape.cpp
  geometry/build.cpp
  geometry/integrals.cpp
  analysis/equivalent_ellipsoid.cpp
  analysis/shape_diagnostics.cpp
  config/scene_config.cpp
  io/toml_reader.cpp
  io/h5file.cpp
)
target_include_directories(vekta_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Threads are vekta's to use (over BIE targets and sweep cases); Eigen stays serial inside.
target_compile_definitions(vekta_core PUBLIC EIGEN_DONT_PARALLELIZE)
target_include_directories(vekta_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(vekta_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
         Boost::headers ${HDF5_C_LIBRARIES}
  PRIVATE vekta_options)

add_library(vekta_cli cli/simulate.cpp)
target_link_libraries(vekta_cli PUBLIC vekta_core CLI11::CLI11 PRIVATE vekta_options)

add_executable(vekta cli/main.cpp)
target_link_libraries(vekta PRIVATE vekta_cli vekta_options)
set_target_properties(vekta PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
