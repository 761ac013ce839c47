# study: a study file's variants, run as child processes, and their study.csv.
add_library(slamsph_study STATIC ChildProcess.cpp Study.cpp StudyClaims.cpp StudyFile.cpp
                                 StudyTable.cpp)
target_link_libraries(slamsph_study PUBLIC slamsph_run slamsph_io slamsph_case)
