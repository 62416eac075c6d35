# libvekta_render: off-screen pictures of results files (OSMesa + libpng + FreeType + FFTW3).
# It depends on the engine's geometry and io layers only (style.md §1).
find_package(Freetype REQUIRED)
file(GLOB VEKTA_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vekta_render ${VEKTA_RENDER_SOURCES})
target_include_directories(vekta_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vekta_render
  PUBLIC vekta_core CLI11::CLI11
  PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype PkgConfig::FFTW3 vekta_options)
