# run: the time loop of one case, its outputs, the run folder, progress, signals, cost estimate.
add_library(slamsph_run STATIC BodyOutputs.cpp CostEstimate.cpp RunFolder.cpp SignalGuard.cpp
                               Simulation.cpp TerminalProgress.cpp ThreadWaitPolicy.cpp)
target_link_libraries(slamsph_run PUBLIC slamsph_scene slamsph_io slamsph_case slamsph_coupling)
