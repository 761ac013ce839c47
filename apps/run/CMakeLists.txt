# run: the time loop of one case, its outputs (one object each), the run folder, progress,
# signals, the cost estimate.
add_library(slamsph_run STATIC
            BodiesOutput.cpp CheckpointOutput.cpp CostEstimate.cpp EnergyOutput.cpp
            FieldsOutput.cpp HullOutput.cpp ProfilesOutput.cpp ProgressOutput.cpp ReportOutput.cpp RunFolder.cpp
            SensorsOutput.cpp SignalGuard.cpp Simulation.cpp TerminalProgress.cpp
            ThreadWaitPolicy.cpp)
target_link_libraries(slamsph_run PUBLIC slamsph_scene slamsph_io slamsph_case slamsph_coupling)
