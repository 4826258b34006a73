# Asperity case tests (issue 3): the oracle self-test (unit) and bad input (stress). The
# studies' tests are generated from cases/registry.cmake.
demefg_add_test(asperity_oracle_selftest SOURCES asperity_oracle_selftest.cpp
                LABELS unit LIBS demefg_oracles)
demefg_add_test(asperity_bad_input SOURCES asperity_bad_input.cpp
                LABELS stress LIBS demefg_cases)
demefg_add_test(asperity_profile_selftest SOURCES asperity_profile_selftest.cpp
                LABELS unit LIBS demefg_oracles)
