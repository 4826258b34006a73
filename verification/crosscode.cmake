# Other codes against the oracles (cases/crosscode/): the peer drivers' own guarantees. Label
# crosscode: each needs its peer, and without it the test is skipped (not passed) with a line
# saying so. The comparisons themselves are the study tests study.crosscode.*.
demefg_add_test(crosscode_driver SOURCES crosscode_driver.cpp LABELS crosscode LIBS demefg_cases)
set_tests_properties(crosscode_driver PROPERTIES SKIP_REGULAR_EXPRESSION "is not installed \\(")
demefg_add_test(crosscode_yade_driver SOURCES crosscode_yade_driver.cpp LABELS crosscode
                LIBS demefg_cases)
set_tests_properties(crosscode_yade_driver PROPERTIES SKIP_REGULAR_EXPRESSION
                     "is not installed \\(")
# The packing's LAMMPS export against the kernel, grain by grain (cases/packing/).
demefg_add_test(crosscode_packing_export SOURCES crosscode_packing_export.cpp LABELS crosscode
                LIBS demefg_cases)
set_tests_properties(crosscode_packing_export PROPERTIES SKIP_REGULAR_EXPRESSION
                     "is not installed \\(")
# The restitution case's LAMMPS export against the kernel, step for step (cases/restitution/).
demefg_add_test(crosscode_restitution_export SOURCES crosscode_restitution_export.cpp
                LABELS crosscode LIBS demefg_cases)
set_tests_properties(crosscode_restitution_export PROPERTIES SKIP_REGULAR_EXPRESSION
                     "is not installed \\(")
