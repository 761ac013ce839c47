# scene: builds the particles, walls and coupled bodies of a loaded case.
add_library(slamsph_scene STATIC BodyBuilder.cpp SceneBuilder.cpp)
target_link_libraries(slamsph_scene PUBLIC slamsph_case slamsph_coupling slamsph_fluid)
