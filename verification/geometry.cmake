# Contact-detection tests (issue 4): unit and bad input; the studies' tests (geometry,
# verification) are generated from cases/registry.cmake.
# The studies live in demefg_cases (cases/kernel/geometry/), the CGAL oracle in
# demefg_exact_geometry (oracles/exact_geometry/).
set(_geo_dir ${CMAKE_CURRENT_LIST_DIR})
demefg_add_test(geometry_unit SOURCES ${_geo_dir}/geometry_unit.cpp LABELS unit
                LIBS demefg_core)
demefg_add_test(geometry_bad_input SOURCES ${_geo_dir}/geometry_bad_input.cpp LABELS stress
                LIBS demefg_core)
# Benchmarks: a plain program (no Boost.Test main), label bench only.
add_executable(bench_broad_phase ${_geo_dir}/bench_broad_phase.cpp)
target_link_libraries(bench_broad_phase PRIVATE demefg_cases)
target_include_directories(bench_broad_phase PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME bench_broad_phase COMMAND bench_broad_phase)
set_tests_properties(bench_broad_phase PROPERTIES LABELS bench TIMEOUT 600)
set_property(GLOBAL APPEND PROPERTY DEMEFG_BENCHMARKS bench_broad_phase) # for `demefg bench`
# Sliver triangles and near-degenerate segments against CGAL (geometry, verification).
demefg_add_test(geometry_sliver SOURCES ${_geo_dir}/geometry_sliver.cpp
                LABELS geometry verification LIBS demefg_core demefg_exact_geometry)
