# demefg_cases: one file per thesis experiment (parameters, kernel scene, oracle call,
# outputs) and its studies; the `demefg` program.
file(GLOB DEMEFG_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DEMEFG_CASE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bench_runner.cpp)
add_library(demefg_cases STATIC ${DEMEFG_CASE_SOURCES})
target_include_directories(demefg_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demefg_cases PUBLIC demefg_core demefg_oracles nlohmann_json::nlohmann_json)
# CGAL (with GMP and MPFR) for the exact oracle of contact detection, geometry_exact_oracle.cpp
# only: the one translation unit that includes CGAL.
target_link_libraries(demefg_cases PRIVATE CGAL::CGAL)

# `demefg bench` runs the benchmark programs listed in generated/benchmarks.hpp, which the
# top-level CMakeLists.txt writes once every benchmark target is known.
add_executable(demefg main.cpp bench_runner.cpp)
target_link_libraries(demefg PRIVATE demefg_cases demefg_report)
target_include_directories(demefg PRIVATE ${PROJECT_BINARY_DIR}/generated)
