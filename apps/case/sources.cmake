# Sources of the case target (apps/case): read by apps/case/CMakeLists.txt and by the fuzz
# project (tests/fuzz), which compiles the same list with its sanitizers. The lower-layer
# sources the case checks call (hull shapes, imposed-motion tables, sensor placement) follow.
set(SLAMSPH_CASE_SOURCES
    apps/case/BodyGeometry.cpp
    apps/case/CaseEnums.cpp
    apps/case/CaseError.cpp
    apps/case/CaseLoader.cpp
    apps/case/CaseOverrides.cpp
    apps/case/CaseSchema.cpp
    apps/case/CaseValidation.cpp
    apps/case/CaseWriter.cpp
    apps/case/Schema.cpp
    apps/case/TableReader.cpp)
set(SLAMSPH_CASE_LOWER_SOURCES
    bodies/HullPolygon.cpp
    bodies/HullShapes.cpp
    bodies/MassProperties.cpp
    coupling/BodyDynamics.cpp
    coupling/ImposedMotion.cpp
    coupling/NewtonEulerBodyDynamics.cpp
    fluid/HullSampling.cpp
    fluid/PressureSensor.cpp)
