# The contact-model interface and the walls (unit).
demefg_add_test(dem_contact_model SOURCES dem_contact_model.cpp LABELS unit LIBS demefg_cases)
demefg_add_test(dem_walls SOURCES dem_walls.cpp LABELS unit LIBS demefg_core)
# The incline and rolling-resistance checks are the study incline.regimes (case incline).
# Clumps: add_clump's bookkeeping, free flight, bad input (unit); the comparisons with oracles
# are the studies dem.clump_mass and dem.clump_impact (cases/kernel/dem/).
demefg_add_test(dem_clump SOURCES dem_clump.cpp LABELS unit
                LIBS demefg_core demefg_oracles demefg_exact_geometry)
