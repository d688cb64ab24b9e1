# Writers of simulation results: VTK files for ParaView, CSV probes, JSON summary.
add_library(output src/AtomicFile.cpp)
target_include_directories(output PUBLIC include)
target_link_libraries(output PUBLIC sph PRIVATE ${VTK_LIBRARIES})
