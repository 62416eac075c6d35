# libvekta_cli: the command line, every .cpp here but main.cpp, over all the layers; and vekta.
set(cli_deps instrument dynamics config mechanics stokes analysis geometry spectral optics io core)
if(TARGET vekta_render)
  list(PREPEND cli_deps render)
endif()
vekta_layer(cli ${CMAKE_CURRENT_SOURCE_DIR} DEPS ${cli_deps})
target_link_libraries(vekta_cli PUBLIC CLI11::CLI11)
# The shipped master curves (data/model/) are read from the source tree, or from $VEKTA_DATA_DIR.
target_compile_definitions(vekta_cli PRIVATE VEKTA_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(TARGET vekta_render)
  target_compile_definitions(vekta_cli PUBLIC VEKTA_HAVE_RENDER)
endif()

add_executable(vekta main.cpp)
target_link_libraries(vekta PRIVATE vekta_cli vekta_options)
set_target_properties(vekta PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
