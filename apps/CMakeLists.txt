# The application layer, one target per job; each links only the layers below it:
#   case <- scene <- run <- study, io <- run; main.cpp (the CLI) links them all.
add_subdirectory(case)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(study)

add_executable(slamsph main.cpp)
target_link_libraries(slamsph PRIVATE slamsph_study slamsph_run)
