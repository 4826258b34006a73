# Other codes against the oracles (cases/crosscode/): the LAMMPS driver's own guarantees. Label
# crosscode: it needs LAMMPS, and without it the test is skipped (not passed) with a line
# saying so. The comparison itself is the study test study.crosscode.restitution.
demefg_add_test(crosscode_driver SOURCES crosscode_driver.cpp LABELS crosscode LIBS demefg_cases)
set_tests_properties(crosscode_driver PROPERTIES SKIP_REGULAR_EXPRESSION "is not installed \\(")
