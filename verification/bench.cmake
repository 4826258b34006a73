# Benchmarks: label bench only, excluded from the default test command (ctest -LE bench).
demefg_add_test(bench_restitution SOURCES bench_restitution.cpp LABELS bench LIBS demefg_cases)
demefg_add_test(bench_contact_ode SOURCES bench_contact_ode.cpp LABELS bench LIBS demefg_cases)
demefg_add_test(bench_packing SOURCES bench_packing.cpp LABELS bench LIBS demefg_core)
demefg_add_test(bench_lammps_packing SOURCES bench_lammps_packing.cpp LABELS bench
                LIBS demefg_cases)
demefg_add_test(bench_lammps_mpi_forces SOURCES bench_lammps_mpi_forces.cpp LABELS bench
                LIBS demefg_cases)
demefg_add_test(bench_packing_scaling SOURCES bench_packing_scaling.cpp LABELS bench
                LIBS demefg_cases)
