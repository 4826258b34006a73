# The contact-model interface and the walls (unit).
demefg_add_test(dem_contact_model SOURCES dem_contact_model.cpp LABELS unit LIBS demefg_cases)
demefg_add_test(dem_walls SOURCES dem_walls.cpp LABELS unit LIBS demefg_core)
demefg_add_test(dem_incline SOURCES dem_incline.cpp LABELS verification LIBS demefg_core demefg_oracles)
demefg_add_test(dem_rolling_resistance SOURCES dem_rolling_resistance.cpp LABELS verification LIBS demefg_core demefg_oracles)
