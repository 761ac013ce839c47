# io: files a run writes and reads (HDF5 fields and checkpoints, CSV, run.json, JSON reader).
add_library(slamsph_io STATIC AtomicFile.cpp Checkpoint.cpp CsvWriter.cpp FieldWriter.cpp
                              FlatJson.cpp Hdf5Handle.cpp RunReport.cpp TextUtil.cpp Version.cpp)
target_include_directories(slamsph_io PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(slamsph_io PUBLIC slamsph_fluid ${HDF5_C_LIBRARIES})
target_compile_definitions(slamsph_io PUBLIC SLAMSPH_VERSION="${PROJECT_VERSION}")
