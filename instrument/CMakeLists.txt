# libvekta_instrument: the virtual instruments (ektacytometer, rheoscope), protocol files, measured
# curves and the G_s fit. It builds on the engine (src/) and knows nothing of the command line.
vekta_layer(instrument ${CMAKE_CURRENT_SOURCE_DIR}
            DEPS dynamics config mechanics stokes analysis geometry spectral optics io core)
target_include_directories(vekta_instrument PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vekta_instrument PRIVATE MPI::MPI_C)
# The C API only: Open MPI's mpi.h would otherwise pull in its deprecated C++ bindings.
target_compile_definitions(vekta_instrument PRIVATE OMPI_SKIP_MPICXX=1)
