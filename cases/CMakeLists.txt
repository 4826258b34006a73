# demefg_cases: the case/study framework (framework/), one folder per thesis experiment
# (restitution/, asperity/, cantilever_efg/: the case, its studies, their tools) and the
# studies of kernels that are not thesis experiments (kernel/geometry, kernel/efg).
# Included from the project root: "cases/framework/study.hpp".
file(GLOB_RECURSE DEMEFG_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DEMEFG_CASE_SOURCES EXCLUDE REGEX "/cli/")
add_library(demefg_cases STATIC ${DEMEFG_CASE_SOURCES})
target_include_directories(demefg_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demefg_cases PUBLIC demefg_core demefg_oracles nlohmann_json::nlohmann_json
                      PRIVATE demefg_exact_geometry)

# The `demefg` program (cli/): the only code that sees reports/. `demefg bench` runs the
# benchmark programs listed in generated/benchmarks.hpp, which the top-level CMakeLists.txt
# writes once every benchmark target is known.
add_executable(demefg cli/main.cpp cli/bench_runner.cpp)
target_link_libraries(demefg PRIVATE demefg_cases demefg_report)
target_include_directories(demefg PRIVATE ${PROJECT_BINARY_DIR})
