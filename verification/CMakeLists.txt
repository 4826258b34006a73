# Boost.Test programs. Every test program carries CTest labels:
#   unit (fast, one component), verification (oracle-kernel comparisons and convergence
#   orders), geometry (CGAL cross-checks, also verification), stress (stability and bad
#   input), bench (benchmarks; excluded from the default test command), crosscode (other codes
#   on our oracles, cases/crosscode/; skipped when the peer is not installed).
#
# demefg_add_test(NAME SOURCES a.cpp [b.cpp] LABELS unit [stress] LIBS demefg_core ...
#                 [TIMEOUT s] [NO_TEST: build the program, add its tests separately])
function(demefg_add_test name)
  cmake_parse_arguments(T "NO_TEST" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}) # "verification/support/..."
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  if(T_NO_TEST)
    return()
  endif()
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite --report_level=short)
  if(NOT "bench" IN_LIST T_LABELS) # for the report's list of what the tests require
    string(REPLACE ";" " " _labels "${T_LABELS}")
    set_property(GLOBAL APPEND_STRING PROPERTY DEMEFG_TEST_PROGRAM_ENTRIES
                 "    {\"${name}\", \"${_labels}\", \"$<TARGET_FILE:${name}>\"},\n")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  if("unit" IN_LIST T_LABELS OR "stress" IN_LIST T_LABELS) # for unit_stress_programs
    set_property(GLOBAL APPEND PROPERTY DEMEFG_UNIT_STRESS_PROGRAMS ${name})
  endif()
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  if("bench" IN_LIST T_LABELS)
    set_property(GLOBAL APPEND PROPERTY DEMEFG_BENCHMARKS ${name}) # for `demefg bench`
  endif()
endfunction()

# Further test programs are listed in the *.cmake files beside this one, one per kernel.
file(GLOB _test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS _test_lists)
  include(${f})
endforeach()

# One test per registered study (cases/registry.cmake): study.<id>, with its labels and
# time limit, all run by the one program study_test.
demefg_add_test(study_test SOURCES study_test.cpp LABELS verification LIBS demefg_cases
                NO_TEST)
get_property(_study_ids GLOBAL PROPERTY DEMEFG_STUDY_IDS)
foreach(_id IN LISTS _study_ids)
  get_property(_labels GLOBAL PROPERTY DEMEFG_STUDY_LABELS_${_id})
  get_property(_timeout GLOBAL PROPERTY DEMEFG_STUDY_TIMEOUT_${_id})
  get_property(_quick GLOBAL PROPERTY DEMEFG_STUDY_QUICK_${_id})
  set(_args ${_id})
  if(_quick)
    list(APPEND _args quick)
  endif()
  add_test(NAME study.${_id}
           COMMAND study_test --log_level=test_suite --report_level=short -- ${_args})
  set_tests_properties(study.${_id} PROPERTIES LABELS "${_labels}")
  if(_timeout)
    set_tests_properties(study.${_id} PROPERTIES TIMEOUT ${_timeout})
  endif()
  if("crosscode" IN_LIST _labels) # a peer code that is not installed: skipped, not passed
    set_tests_properties(study.${_id} PROPERTIES SKIP_REGULAR_EXPRESSION "is not installed \\(")
  endif()
endforeach()

# The programs of the unit and stress labels (and what they run): the sanitizer preset's test
# set, and its build preset's only target (CMakePresets.json), so that `cmake --build --preset
# sanitize` builds just those, not the studies' program or the benchmarks.
get_property(_unit_stress GLOBAL PROPERTY DEMEFG_UNIT_STRESS_PROGRAMS)
add_custom_target(unit_stress_programs)
add_dependencies(unit_stress_programs ${_unit_stress})
