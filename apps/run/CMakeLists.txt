# run: the time loop of one case, its outputs (one object each), the run folder, progress,
# signals, the cost estimate and the resolution advisor.
add_library(slamsph_run STATIC
            AccuracyMap.cpp BodiesOutput.cpp CheckpointOutput.cpp CostEstimate.cpp EnergyOutput.cpp
            EntryKinematics.cpp FieldsOutput.cpp HullOutput.cpp ProfilesOutput.cpp
            ProgressOutput.cpp RefinedCount.cpp RefinementAdvice.cpp EchoAdvice.cpp ReportOutput.cpp ResolutionAdvisor.cpp RunFolder.cpp
            SensorsOutput.cpp SignalGuard.cpp Simulation.cpp TerminalProgress.cpp
            ThreadShare.cpp)
target_link_libraries(slamsph_run PUBLIC slamsph_scene slamsph_io slamsph_case slamsph_coupling)
