# libvekta_core: the engine. Layers: spectral -> geometry -> mechanics, stokes -> dynamics,
# analysis -> config/io. Every .cpp below src/ except cli/ belongs to it.
file(GLOB_RECURSE VEKTA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER VEKTA_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(vekta_core ${VEKTA_CORE_SOURCES})
target_include_directories(vekta_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Threads are vekta's to use (over BIE targets and sweep cases); Eigen stays serial inside.
target_compile_definitions(vekta_core PUBLIC EIGEN_DONT_PARALLELIZE)
target_include_directories(vekta_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(vekta_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
         Boost::headers ${HDF5_C_LIBRARIES}
  PRIVATE vekta_options)

# The command line: every .cpp in cli/ but main.cpp, plus the layers above the engine.
file(GLOB VEKTA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER VEKTA_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(vekta_cli ${VEKTA_CLI_SOURCES})
target_link_libraries(vekta_cli PUBLIC vekta_core CLI11::CLI11 PRIVATE vekta_options)
# The shipped master curves (data/model/) are read from the source tree, or from $VEKTA_DATA_DIR.
target_compile_definitions(vekta_cli PRIVATE VEKTA_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(TARGET vekta_render)
  target_link_libraries(vekta_cli PUBLIC vekta_render)
  target_compile_definitions(vekta_cli PUBLIC VEKTA_HAVE_RENDER)
endif()
if(TARGET vekta_instrument)
  target_link_libraries(vekta_cli PUBLIC vekta_instrument)
endif()

add_executable(vekta cli/main.cpp)
target_link_libraries(vekta PRIVATE vekta_cli vekta_options)
set_target_properties(vekta PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
