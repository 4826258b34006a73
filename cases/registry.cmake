# Every case and every study, once. CMake generates from this file the lists that
# `demefg list`, `demefg run/oracle` and `demefg report` (in this order) read, and one test
# `study.<id>` per study (verification/study_test.cpp); nothing else registers either.
#
# demefg_case(NAME SUMMARY): the case's parameters, kernel run and oracle come from
#   demefg::cases::<name with - as _>_case_info() (cantilever-efg -> cantilever_efg_case_info()),
#   written in the case's folder; the name and summary are stamped from here.
# demefg_study(ID SUMMARY LABELS label... [TIMEOUT seconds] [QUICK]): the study is the
#   function demefg::cases::<id with dots as underscores>(const StudyOptions&)
#   (restitution.e_of_zeta -> restitution_e_of_zeta), written in the experiment's folder;
#   LABELS and TIMEOUT are its test's; QUICK: the test runs the short sweep (`report --quick`).

demefg_case(restitution
  "bead dropped on a rigid base: restitution vs damping ratio (thesis §4.2.2, Fig. 4-5)")
demefg_case(asperity
  "disc travelling on an asperity surface: DEM against the event-driven hard-disc oracle (thesis §5.3, Fig. 5-7 to 5-10)")
demefg_case(asperity-clumps
  "clumps travelling on base clumps: asperities with sub-asperities, rotation held fixed or free (thesis §5.4.8, Fig. 5-20 to 5-23)")
demefg_case(incline
  "sphere or disc on a plane with friction: rolls or slides down an incline, rolls to rest under rolling resistance (thesis §2.2, §4.2.3)")
demefg_case(nine-disc
  "Cundall & Strack's nine discs between walls moving inward, rigid or the left one an EFG plate (coupled EFG-DE): force at contact C per cycle (thesis §6.4.2, Fig. 6-13 to 6-18)")
demefg_case(impact-benchmark
  "Chung & Ooi's (2011) benchmark impacts 1-8 for DEM codes: Hertz-Mindlin spheres on a plane and on each other, against the contact ODE and the rigid-body map")
demefg_case(cantilever-disc
  "disc released on the free end of an EFG cantilever: the coupled EFG-DE method against the tip-mass cantilever (thesis §6.4.1, Fig. 6-8, 6-11)")
demefg_case(packing
  "the direct-shear sand poured and settled in its box, spheres or discs, any count (thesis §3.2, Table 3-1): statics of the bed; the LAMMPS comparison scene")
demefg_case(cantilever-efg
  "EFG Timoshenko & Goodier cantilever: static errors, frequencies, Newmark free vibration (thesis §6.2-6.3)")

# Restitution (thesis §4.2.2, Fig. 4-5): cases/restitution/
demefg_study(restitution.e_of_zeta
  "e(zeta) for four normal laws and the thesis materials against the contact ODE (Fig. 4-5)"
  LABELS verification)
demefg_study(restitution.dt_convergence
  "time-step convergence of e at the lagged-dashpot orders; work-precision" LABELS verification)
demefg_study(restitution.energy_balance
  "energy-ledger balance error against dt (second order)" LABELS verification)
demefg_study(restitution.stability
  "single-contact stability against the central-difference limit dt / dt_crit"
  LABELS verification)
demefg_study(restitution.impact_quantities
  "contact duration, peak overlap and peak force against the ODE and Hertz impact theory"
  LABELS verification)
demefg_study(restitution.calibration
  "the thesis calibration from rebound heights (§4.2.2): height or velocity ratio"
  LABELS verification)
demefg_study(restitution.oracle_cost "the contact ODE oracle's work-precision in the time and the smooth variable, rtol 1e-6 ... 1e-12" LABELS verification)

# EFG kernel studies that are not thesis experiments: cases/kernel/efg/
demefg_study(efg.conditioning
  "moment-matrix conditioning against the distance from the origin, raw and shifted-scaled"
  LABELS verification)
demefg_study(efg.point_load
  "Dirac point loads: Phi(x0)^T F preserves force and moment, on and off the nodes"
  LABELS verification)
demefg_study(efg.patch_test
  "patch test: a linear field with Gauss quadrature, penalty and Nitsche" LABELS verification)

# The EFG cantilever (thesis §6.2-6.4.1): cases/cantilever_efg/
demefg_study(efg.cantilever.h_convergence
  "Timoshenko & Goodier beam: h-convergence of the L2 and energy errors" LABELS verification)
demefg_study(efg.cantilever.penalty
  "penalty factor sweep alpha/E 1e1..1e12 and Nitsche's stabilisation" LABELS verification)
demefg_study(efg.cantilever.model_error
  "thesis beam: EFG against Euler-Bernoulli and the 2D solution" LABELS verification)
demefg_study(efg.cantilever.modal
  "thesis beam: natural frequencies against beam theories, with a tip mass" LABELS verification)
demefg_study(efg.cantilever.newmark
  "Newmark free vibration and step load: period error and decay against dt"
  LABELS verification)

# Contact detection against CGAL: cases/kernel/geometry/
demefg_study(geometry.detection_exact
  "broad + narrow phase against CGAL exact predicates, N = 1e2 ... 1e5, 2D and 3D"
  LABELS geometry verification TIMEOUT 300)
demefg_study(geometry.narrow_phase
  "degenerate narrow-phase cases (coincident, touching, far from origin, 1:100, Fig. 6-4)"
  LABELS geometry verification)
demefg_study(geometry.detection_cost
  "detection work and memory: cell grid vs brute force, fixed-fixed skip on the asperity scene"
  LABELS geometry verification QUICK)

# Asperity (thesis §5.2-5.4.3, Fig. 5-7 to 5-10): cases/asperity/ (fast ones first)
demefg_study(asperity.fig_5_7
  "v_x against distance, DEM against the hard disc (Fig. 5-7)" LABELS verification)
demefg_study(asperity.energy
  "energy transformation along the travel and the ledger balance (Fig. 5-10)"
  LABELS verification)
demefg_study(asperity.reference_numerics
  "the references' own numerics: oracle tolerance, chatter threshold, stepped algorithm"
  LABELS verification)
demefg_study(asperity.thesis_comparison
  "the thesis's statements (§5.3, §5.4.1-5.4.3) beside our DEM and oracle" LABELS verification)
demefg_study(asperity.damping
  "collisions and losses per base disc against beta_n (Fig. 5-8, 5-9)" LABELS verification)
demefg_study(asperity.restitution_mapping
  "which restitution mapping (Kawaguchi or Hertz dashpot) makes the hard disc agree with the DEM"
  LABELS verification)
demefg_study(asperity.overlap_convergence
  "DEM against the hard disc as G grows; dt convergence" LABELS verification)

# Asperity parametric studies (thesis §5.4.4-5.4.8, Fig. 5-11 to 5-23): cases/asperity/
demefg_study(asperity.gap
  "final distance against mean height, height variance and collision angle on 44 gap surfaces (Fig. 5-11 to 5-14)"
  LABELS verification QUICK)
demefg_study(asperity.mixed
  "250 seeded mixed surfaces: actual collision angles, dissipation by the 15th collision, rest at the largest angle (Fig. 5-15 to 5-19)"
  LABELS verification QUICK)
# Asperities with sub-asperities, clumps (thesis §5.4.8, Fig. 5-20 to 5-23): cases/asperity_clumps/
demefg_study(asperity.clumps
  "models A1A2, A1B2, B1B2, C1B2 with rotation fixed and free: v_x, dissipation and omega against distance, A1A2 against the hard disc, the claims over clump geometries (Fig. 5-20 to 5-23)"
  LABELS verification QUICK)

# One body on a plane with friction and rolling resistance: cases/incline/
demefg_study(incline.regimes
  "rolling or sliding down an incline across tan(theta) = mu (1 + kappa)/kappa, and rolling to rest, against the rigid body"
  LABELS verification)

# Nine discs between rigid walls (thesis §6.4.2, Fig. 6-13): cases/nine_disc/
demefg_study(nine_disc.rigid_walls
  "Cundall & Strack's nine discs between rigid walls: force at contact C per cycle against the chain oracle (Fig. 6-13)"
  LABELS verification)
demefg_study(nine_disc.perturbed
  "nine discs with radii +-5 % and friction: the end state against the contact spring network's equilibrium"
  LABELS verification)
demefg_study(nine_disc.deformable
  "nine discs against the deformable EFG plate: the force at C converging to the rigid wall as E grows, Newmark parameters, disc 4's drift under penalty and Nitsche and the velocity rules, Table 6-2 (Fig. 6-13 to 6-18)"
  LABELS verification)

# The coupled EFG-DE method (thesis §6.4.1, Fig. 6-8 to 6-11): cases/cantilever_disc/
demefg_study(cantilever_disc.thesis
  "a disc released on the EFG cantilever's free end: disc-mass conventions against the thesis's times, the tip response against the Timoshenko and Euler-Bernoulli tip-mass cantilevers, the EFG step's order, contact-velocity rules, Newmark parameters, friction, node grids (Fig. 6-8 to 6-11)"
  LABELS verification)

# Chung & Ooi's (2011) benchmark tests for DEM codes: cases/impact_benchmark/
demefg_study(impact_benchmark.normal
  "tests 1-3: normal impacts (two spheres, sphere on a plane, restitution swept) against Hertz's impact theory and the contact ODE: dt orders"
  LABELS verification)
demefg_study(impact_benchmark.oblique
  "tests 4-6: oblique impacts on a plane (incident angle, tangential speed, incident spin swept) against the oblique contact ODE and the rigid-body map: dt orders and the paper's curves"
  LABELS verification)
demefg_study(impact_benchmark.pairs
  "tests 7-8: two spheres (identical with incident spins; a spinning sphere on a larger one) against the reduced one-body contact ODE (m*, kappa*) and the rigid-body pair map"
  LABELS verification)

# DEM kernel studies that are not thesis experiments, or not yet cases: cases/kernel/dem/
demefg_study(dem.oblique_impact
  "frictional oblique impacts (hooke + linear_history, spin) against the contact ODE: dt orders"
  LABELS verification)
demefg_study(dem.pour_energy
  "frictional pour of 2,000 discs and 2,000 spheres in a box: energy-ledger balance error against dt (second order), bit-for-bit reruns"
  LABELS verification)
demefg_study(dem.clump_mass
  "clump mass properties (area, centroid, polar moment of the union of discs) against the exact oracle, overlaps 0-90 %"
  LABELS verification)
demefg_study(dem.clump_impact
  "clumps in contact: dumbbell impact against the impulse oracle in k, two clumps colliding, the ledger with friction, a clump at rest"
  LABELS verification)

# Other codes against the oracles (issue 14): cases/crosscode/. Label crosscode, not
# verification: the test needs the peer installed and is skipped when it is not.
demefg_study(crosscode.restitution
  "LAMMPS gran/hooke, gran/hertz/history and granular (hooke, hertz, hertz/material x velocity, mass_velocity, viscoelastic, tsuji, limit_damping) on the restitution oracles, sphere on a wall and two spheres"
  LABELS crosscode TIMEOUT 600)
demefg_study(crosscode.liggghts_restitution
  "LIGGGHTS gran model hooke and hertz, limitForce off and on, on the restitution oracles, sphere on a wall and two spheres"
  LABELS crosscode TIMEOUT 600)
demefg_study(crosscode.yade_restitution
  "Yade ViscElMat (Law2_ScGeom_ViscElPhys_Basic) given kn, cn, tc, en or young, poisson, en on the restitution oracles, sphere on a wall and two spheres"
  LABELS crosscode TIMEOUT 600)
