# The case/study framework (cases/framework/): atomic and staged writing, typed settings, the
# study registry.
demefg_add_test(framework_unit SOURCES framework_unit.cpp LABELS unit LIBS demefg_cases)
demefg_add_test(parameter_fuzz SOURCES parameter_fuzz.cpp LABELS stress LIBS demefg_cases)
