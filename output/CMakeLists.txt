# Writers of simulation results: VTK files for ParaView, CSV tables, atomic writes.
add_library(output
  src/AtomicFile.cpp
  src/BodyMeshWriter.cpp
  src/CsvTable.cpp
  src/ParticleFrameWriter.cpp
  src/PolyDataFile.cpp
  src/PvdSeries.cpp
)
target_include_directories(output PUBLIC include)
target_link_libraries(output PUBLIC sph PRIVATE ${VTK_LIBRARIES})
