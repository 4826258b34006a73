# The contact-model interface and the walls (unit).
demefg_add_test(dem_contact_model SOURCES dem_contact_model.cpp LABELS unit LIBS demefg_cases)
demefg_add_test(dem_walls SOURCES dem_walls.cpp LABELS unit LIBS demefg_core)
# The incline and rolling-resistance checks are the study incline.regimes (case incline).
# Clumps: mass properties against the oracle, free flight, the dumbbell impact oracle, colliding
# and resting clumps, bad input (verification).
demefg_add_test(dem_clump SOURCES dem_clump.cpp LABELS verification
                LIBS demefg_core demefg_oracles demefg_exact_geometry)
