# EFG kernel tests (thesis §2.3.3, §6.2-6.3): shape functions and oracles (unit), bad input
# (stress). The studies' tests (verification) are generated from cases/registry.cmake.
demefg_add_test(efg_shape_functions SOURCES efg_shape_functions.cpp LABELS unit LIBS demefg_core)
demefg_add_test(efg_nitsche SOURCES efg_nitsche.cpp LABELS unit LIBS demefg_core)
# Parallel assembly must not depend on the thread count (the test sets it through OpenMP).
demefg_add_test(efg_assembly_determinism SOURCES efg_assembly_determinism.cpp LABELS unit
                LIBS demefg_core OpenMP::OpenMP_CXX)
demefg_add_test(efg_modal_solvers SOURCES efg_modal_solvers.cpp LABELS unit LIBS demefg_core)
demefg_add_test(efg_load_vectors SOURCES efg_load_vectors.cpp LABELS unit LIBS demefg_core)
demefg_add_test(efg_tip_mass_oracle SOURCES efg_tip_mass_oracle.cpp LABELS unit LIBS demefg_oracles)
demefg_add_test(efg_oracles SOURCES efg_oracles.cpp LABELS unit LIBS demefg_oracles)
demefg_add_test(efg_bad_input SOURCES efg_bad_input.cpp LABELS stress LIBS demefg_cases)
# The raw-coordinate conditioning figure against a direct SVD (verification).
demefg_add_test(efg_conditioning_svd SOURCES efg_conditioning_svd.cpp LABELS verification
                LIBS demefg_core)
# The Timoshenko tip-mass cantilever oracle's self-tests.
demefg_add_test(beam_tip_mass_oracles SOURCES beam_tip_mass_oracles.cpp LABELS unit LIBS demefg_oracles)
