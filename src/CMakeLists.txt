# The engine, one static library per layer (docs/method.md §10), each linked only to the
# layers below it:
#   {spectral, core} -> geometry -> {mechanics, stokes, analysis}; core -> {io, optics};
#   config (the typed scene) -> dynamics -> instrument (../instrument), render (../render) -> cli.
# An upward call fails to link: every layer is also linked whole into an empty program with only
# its own dependencies (vekta_layer_check_<layer>, built by default). An upward include of a
# header-only part is caught by the LayerIncludes unit test (scripts/check_layers.py), which reads
# the graph that vekta_layer() writes to build/layers.txt.

# What every layer of the engine compiles against, as one set so that every translation unit
# gets the same flags it had as one library. Threads are vekta's to use (over BIE targets and
# sweep cases); Eigen stays serial inside.
add_library(vekta_engine_deps INTERFACE)
target_include_directories(vekta_engine_deps INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vekta_engine_deps INTERFACE EIGEN_DONT_PARALLELIZE)
target_include_directories(vekta_engine_deps SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(vekta_engine_deps
  INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus
            nlohmann_json::nlohmann_json Boost::headers ${HDF5_C_LIBRARIES})

# The graph as built, one tab-separated "name directory dependency..." line per layer, for
# check_layers.py.
set(VEKTA_LAYER_GRAPH ${PROJECT_BINARY_DIR}/layers.txt CACHE INTERNAL "")
file(WRITE ${VEKTA_LAYER_GRAPH} "")

# vekta_layer(NAME DIR [DEPS layer...]): libvekta_NAME from DIR/*.cpp, linked to vekta_DEPS.
function(vekta_layer name dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "DEPS")
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  add_library(vekta_${name} STATIC ${sources})
  set(deps)
  foreach(dep ${arg_DEPS})
    list(APPEND deps vekta_${dep})
  endforeach()
  target_link_libraries(vekta_${name} PUBLIC ${deps} vekta_engine_deps PRIVATE vekta_options)
  string(REPLACE ";" "\t" dep_list "${arg_DEPS}")
  get_filename_component(abs_dir ${dir} ABSOLUTE)
  file(APPEND ${VEKTA_LAYER_GRAPH} "${name}\t${abs_dir}\t${dep_list}\n")
  add_executable(vekta_layer_check_${name} ${PROJECT_SOURCE_DIR}/cmake/layer_check_main.cpp)
  target_link_libraries(vekta_layer_check_${name}
                        PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,vekta_${name}>")
  set_target_properties(vekta_layer_check_${name} PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/layer_check)
endfunction()

vekta_layer(core      core)
# The build's provenance (core/build_info.hpp): the version and the git commit, regenerated at
# every build by cmake/BuildInfo.cmake and rewritten only when they change.
set(VEKTA_BUILD_INFO_CPP ${PROJECT_BINARY_DIR}/generated/build_info_values.cpp)
add_custom_target(vekta_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DIN=${PROJECT_SOURCE_DIR}/cmake/build_info_values.cpp.in -DOUT=${VEKTA_BUILD_INFO_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${VEKTA_BUILD_INFO_CPP}
  COMMENT "vekta build info (version, git commit)"
  VERBATIM)
target_sources(vekta_core PRIVATE ${VEKTA_BUILD_INFO_CPP})
add_dependencies(vekta_core vekta_build_info)
vekta_layer(spectral  spectral)
vekta_layer(geometry  geometry  DEPS spectral core)
vekta_layer(mechanics mechanics DEPS geometry spectral core)
vekta_layer(stokes    stokes    DEPS geometry spectral core)
vekta_layer(analysis  analysis  DEPS geometry core)
vekta_layer(io        io        DEPS core)
vekta_layer(optics    optics    DEPS core)
target_link_libraries(vekta_optics PRIVATE PkgConfig::FFTW3)
vekta_layer(config    config    DEPS mechanics stokes analysis geometry io core)
vekta_layer(dynamics  dynamics  DEPS config mechanics stokes analysis geometry io core)
