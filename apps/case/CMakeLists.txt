# case: the case file, its keys, enums, errors, overrides, checks and the resolved-case writer.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
list(TRANSFORM SLAMSPH_CASE_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
add_library(slamsph_case STATIC ${SLAMSPH_CASE_SOURCES})
target_include_directories(slamsph_case PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_case PUBLIC slamsph_coupling slamsph_fluid slamsph_bodies
                      tomlplusplus::tomlplusplus)
