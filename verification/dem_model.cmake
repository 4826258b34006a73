# The contact-model interface and the walls (unit).
demefg_add_test(dem_contact_model SOURCES dem_contact_model.cpp LABELS unit LIBS demefg_cases)
demefg_add_test(dem_walls SOURCES dem_walls.cpp LABELS unit LIBS demefg_core)
# The incline and rolling-resistance checks are the study incline.regimes (case incline).
