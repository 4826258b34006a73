demefg_add_test(dem_unit SOURCES dem_unit.cpp LABELS unit LIBS demefg_core demefg_oracles)
# Two moving bodies of unequal mass against the reduced-mass contact ODE (verification).
demefg_add_test(dem_two_body SOURCES dem_two_body.cpp LABELS verification
                LIBS demefg_core demefg_oracles)
