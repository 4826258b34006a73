demefg_add_test(dem_unit SOURCES dem_unit.cpp LABELS unit LIBS demefg_core demefg_oracles)
# Two moving bodies of unequal mass against the reduced-mass contact ODE (verification).
demefg_add_test(dem_two_body SOURCES dem_two_body.cpp LABELS verification
                LIBS demefg_core demefg_oracles)
# The no-tension clip reached by a run: a kicked resting sphere leaves in free flight.
demefg_add_test(dem_no_tension_clip SOURCES dem_no_tension_clip.cpp LABELS verification
                LIBS demefg_core)
# The EFG-DE coupling's pieces: boundary kinematics, contact velocity rules, point loads.
demefg_add_test(coupling_unit SOURCES coupling_unit.cpp LABELS unit LIBS demefg_core)
# The coupled scheme's stability limit against its estimate (stress).
demefg_add_test(coupling_stability SOURCES coupling_stability.cpp LABELS stress
                LIBS demefg_cases)
# The nine-disc plate: Newmark without numerical damping grows with the contact dashpot, the
# soft plate above the coupled contact's estimate (stress).
demefg_add_test(nine_disc_plate_stability SOURCES nine_disc_plate_stability.cpp LABELS stress
                LIBS demefg_cases)
# The packing case: its columns against statics, a pour at rest, reruns bit for bit, the
# LAMMPS export's constants (verification).
demefg_add_test(packing_case SOURCES packing_case.cpp LABELS verification LIBS demefg_cases)
