# libvekta_render: off-screen pictures of results files (OSMesa + libpng + FreeType).
# It depends on the engine's geometry, optics and io layers only (docs/method.md §10).
find_package(Freetype REQUIRED)
vekta_layer(render ${CMAKE_CURRENT_SOURCE_DIR} DEPS geometry spectral optics io core)
target_include_directories(vekta_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vekta_render PUBLIC CLI11::CLI11
  PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
