# Mutation testing (verification/mutation/README.md): the manual target `mutation` runs the
# whole catalogue on a scratch copy of this tree and writes verification/mutation/mutation.md.
# It is a target, never a test: no ctest label selects it, so CI never runs it.
find_program(DEMEFG_PYTHON3 python3)
if(DEMEFG_PYTHON3)
  add_custom_target(mutation
                    COMMAND ${DEMEFG_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/mutation/mutate.py
                            --source ${PROJECT_SOURCE_DIR}
                    USES_TERMINAL VERBATIM
                    COMMENT "Mutation testing: every mutant of verification/mutation/catalogue.txt")
  # The catalogue kept in step with the code: every mutant's fragment occurs exactly once in
  # its file (mutate.py --list checks them all and runs nothing), so an edit of the kernel that
  # moves a fragment fails here rather than at the next by-hand run of the harness.
  add_test(NAME mutation_catalogue
           COMMAND ${DEMEFG_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/mutation/mutate.py --list
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(mutation_catalogue PROPERTIES LABELS unit)
endif()
