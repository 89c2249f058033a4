# The registry of ctest tests: every suite at 1 and 2 ranks unless said otherwise.
shrike_gtest(Errors LABELS unit RANKS 1)
shrike_gtest(Exodus LABELS unit)
# Exodus meshes as Cubit and SEACAS write them (issue 19 §2): unnamed attributes, the input's
# numbering kept in the results.
shrike_gtest(ForeignMesh LABELS unit)
# Initial velocity fields (issue 19 §3): radial, linear, rotation, nodal variables of the mesh.
shrike_gtest(InitialVelocity LABELS unit)
# Initial material state from element variables of the mesh (issue 19 §3): density, energy,
# plastic strain.
shrike_gtest(InitialState LABELS unit)
# LS-DYNA keyword decks, the format layer (issue 19 §1): formats, parameters, includes, errors.
shrike_gtest(KeywordDeck LABELS unit RANKS 1)
shrike_gtest(MeshGen LABELS unit RANKS 1)
# SPH verification cases 1-6 of VERIFICATION.md.
shrike_gtest(SphKernel LABELS verification)
shrike_gtest(SphKernelNeighbours LABELS unit)
shrike_gtest(SphDensityFloor LABELS unit)
shrike_gtest(SphObjectivity LABELS verification)
shrike_gtest(SphConservation LABELS verification)
shrike_gtest(SphWaveSpeed LABELS verification)
shrike_gtest(SphHugoniot LABELS verification)
shrike_gtest(SphSod LABELS verification)
# Failure by maximum velocity (METHOD.md §3) and Johnson-Cook thermal softening.
shrike_gtest(SphFailure LABELS unit)
# A HEX8 block turned into particles at set-up (issue 20 part 1): mass and centre exact.
shrike_gtest(HexToSph LABELS unit)
# Generated SPH parts: their volume against the shape's, scaled to the nominal mass.
shrike_gtest(SphGeneratedMass LABELS unit)
shrike_gtest(MaterialJohnsonCook LABELS unit)
# Piecewise-linear hardening (theory.md eq. (25b)): the return lands on the curve, each segment.
shrike_gtest(MaterialTabulated LABELS unit)
shrike_gtest(Parameters LABELS unit)
# Exact sums (core/ExactSum.hpp): known values, rounding, any order and split, over ranks.
shrike_gtest(ExactSum LABELS unit RANKS 1 2 3)
# The particle exchange (theory.md §6): migration, re-balancing, halo and ghost refresh.
shrike_gtest(Parallel LABELS verification)
# The pre-load stage (theory.md §4.5): a rotating bar's static stress and stretch (hex8, shells).
shrike_gtest(Preload LABELS verification)

# --- Bad input and the command line: shrike must exit non-zero with a message naming the problem
# (tests/inputs/bad; tests/expect_error.sh checks the exit code, the message, and that nothing
# crashed). Input errors exit 1, a bad command line 64.
set(shrike_bad ${CMAKE_CURRENT_SOURCE_DIR}/inputs/bad)
set(shrike_exe $<TARGET_FILE:shrike>)
shrike_expect_error(cli.bad.misspelled_key EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/misspelled_key.xml
  MATCH "misspelled_key.xml: Shrike/Time: unknown parameter 'End Tme'[.] Did you mean 'End Time'[?]"
        "Valid names here: 'End Time', 'Max Time Step'")
shrike_expect_error(cli.bad.wrong_type EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/wrong_type.xml
  MATCH "wrong_type.xml: Shrike/Parts/box: parameter 'Spacing' has type string [(]value fine[)], expected type=.double.")
shrike_expect_error(cli.bad.unknown_type EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/unknown_type.xml
  MATCH "unknown_type.xml: Shrike/Materials/aluminium: unknown Material Type 'Elastik'[.] Did you mean 'Elastic'[?]"
        "Valid Material types: 'Elastic', 'Elastic-Plastic', 'Fluid'")
shrike_expect_error(cli.bad.missing_mesh EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/missing_mesh.xml
  MATCH "inputs/bad/no_such_mesh[.]e': cannot open it" "missing_mesh.xml: Shrike/Mesh/File")
# A Block the mesh does not have: the mesh is generated next to a copy of the input.
configure_file(${shrike_bad}/missing_block.xml ${CMAKE_CURRENT_BINARY_DIR}/inputs/bad/missing_block.xml COPYONLY)
add_test(NAME cli.bad.missing_block.mesh
  COMMAND $<TARGET_FILE:shrike-mesh> ${shrike_bad}/blocks_mesh.xml -o ${CMAKE_CURRENT_BINARY_DIR}/inputs/bad/blocks.e)
set_tests_properties(cli.bad.missing_block.mesh PROPERTIES LABELS unit FIXTURES_SETUP shrike_bad_block_mesh)
shrike_expect_error(cli.bad.missing_block EXIT 1 LABELS unit FIXTURES shrike_bad_block_mesh
  COMMAND ${shrike_exe} ${CMAKE_CURRENT_BINARY_DIR}/inputs/bad/missing_block.xml
  MATCH "missing_block.xml: Shrike/Parts/bird: parameter 'Block' = 'brid' is not a block of the mesh"
        "Did you mean 'bird'" "Blocks: 'bird', 'target'")
shrike_expect_error(cli.bad.truncated EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/truncated.xml
  MATCH "truncated.xml: not a valid Teuchos XML parameter list: XML parse error")
shrike_expect_error(cli.bad.empty EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/empty.xml
  MATCH "empty.xml: the input file is empty")
shrike_expect_error(cli.bad.no_such_file EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/does_not_exist.xml
  MATCH "does_not_exist.xml: cannot open the input file")
shrike_expect_error(cli.bad.directory EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}
  MATCH "inputs/bad: is a directory")
shrike_expect_error(cli.bad.contact_same_part EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/contact_same_part.xml
  MATCH "contact_same_part.xml: Shrike/Contacts/impact: part 'block' is in both 'Slave Parts' and 'Master Parts'"
        "'Self Contact' = true")
shrike_expect_error(cli.bad.tied_before_rigid EXIT 1 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/tied_before_rigid.xml
  MATCH "tied_before_rigid.xml: Shrike/Parts/block: 'Tied To' = 'plate' is not a rigid part built before this one [(]there is none[)]")
# The same at 2 ranks: reported once, clean exit 1 on every rank, no hang (TIMEOUT), no MPI_ABORT.
shrike_expect_error(cli.bad.misspelled_key.np2 EXIT 1 NP 2 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/misspelled_key.xml
  MATCH "Shrike/Time: unknown parameter 'End Tme'[.] Did you mean 'End Time'[?]")
shrike_expect_error(cli.bad.missing_block.np2 EXIT 1 NP 2 LABELS unit FIXTURES shrike_bad_block_mesh
  COMMAND ${shrike_exe} ${CMAKE_CURRENT_BINARY_DIR}/inputs/bad/missing_block.xml
  MATCH "Shrike/Parts/bird: parameter 'Block' = 'brid' is not a block of the mesh")
# The command line.
shrike_expect_error(cli.check EXIT 0 LABELS unit COMMAND ${shrike_exe} --check ${PROJECT_SOURCE_DIR}/input/sph_collision.xml
  MATCH "sph_collision.xml: input and mesh are valid: 2 part[(]s[)], 2000 particle[(]s[)]")
shrike_expect_error(cli.version EXIT 0 LABELS unit COMMAND ${shrike_exe} --version
  MATCH "^shrike [0-9]+[.][0-9]+[.][0-9]+")
shrike_expect_error(cli.parameters EXIT 0 LABELS unit COMMAND ${shrike_exe} --parameters
  MATCH "Mie-Gruneisen" "Linear Viscosity" "Elastic-Plastic" "End Time")
shrike_expect_error(cli.unknown_option EXIT 64 LABELS unit COMMAND ${shrike_exe} --bogus ${shrike_bad}/misspelled_key.xml
  MATCH "shrike: unknown option '--bogus'" "usage: shrike INPUT.xml")
shrike_expect_error(cli.no_input EXIT 64 LABELS unit COMMAND ${shrike_exe} MATCH "usage: shrike INPUT.xml")
shrike_expect_error(cli.two_inputs EXIT 64 LABELS unit COMMAND ${shrike_exe} ${shrike_bad}/empty.xml ${shrike_bad}/truncated.xml
  MATCH "more than one input file")

# --- ParaView reads the results: run the collision case (fixture), check it with pvpython.
set(pvout ${CMAKE_CURRENT_BINARY_DIR}/paraview/sph_collision)
add_test(NAME paraview.sph_collision.run
  COMMAND ${shrike_exe} ${PROJECT_SOURCE_DIR}/input/sph_collision.xml --output ${pvout} --quiet)
set_tests_properties(paraview.sph_collision.run PROPERTIES LABELS unit TIMEOUT 600
  FIXTURES_SETUP shrike_sph_collision_results)
if(EXISTS "${SHRIKE_PVPYTHON}" AND EXISTS "${SHRIKE_XVFB_RUN}")
  add_test(NAME paraview.sph_collision.check
    COMMAND ${SHRIKE_XVFB_RUN} -a ${SHRIKE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_results.py
            ${pvout}/sph_collision.e --blocks left,right --points 2000 --min-steps 5 --end-time 0.01
            --min-displacement 0.1)
else()
  add_test(NAME paraview.sph_collision.check
    COMMAND sh -c "echo 'pvpython or xvfb-run not found (SHRIKE_PVPYTHON=${SHRIKE_PVPYTHON}, SHRIKE_XVFB_RUN=${SHRIKE_XVFB_RUN}): install paraview and xvfb (scripts/setup)' >&2; exit 1")
endif()
set_tests_properties(paraview.sph_collision.check PROPERTIES LABELS unit TIMEOUT 300
  FIXTURES_REQUIRED shrike_sph_collision_results)

# A run from an Exodus SPHERE block generated by shrike-mesh at build time.
shrike_expect_error(cli.mesh_input EXIT 0 LABELS unit
  MATCH "input and mesh are valid: 1 part\\(s\\), 4224 particle\\(s\\)"
  COMMAND $<TARGET_FILE:shrike> ${PROJECT_SOURCE_DIR}/input/ball_wall.xml --check)

# Rank independence (VERIFICATION.md case 11): the same inputs on 1 and 2 ranks; histories
# compared row by row (energies, momentum to 1e-8; particle count exactly, mass to 13 digits).
# The FE cantilevers join them: their elements are split by RCB and the shared nodes' forces
# (and, for the shells, moments) summed.
# FE-FE contact (contact_fe_block): its interface's history columns are compared too.
set(ranks_columns_contact_fe_block --columns kinetic_energy,internal_energy,total_energy,momentum_x,momentum_y,momentum_z,contact_energy,contact_impact_force_z,contact_impact_active,contact_impact_max_penetration,contact_impact_energy)
foreach(path sph_collision ball_wall verification/fe_cantilever verification/shell_cantilever verification/contact_fe_block)
  get_filename_component(case ${path} NAME)
  foreach(np 1 2)
    add_test(NAME ranks.${case}.run.np${np}
      COMMAND ${SHRIKE_MPIEXEC} -np ${np} $<TARGET_FILE:shrike> ${PROJECT_SOURCE_DIR}/input/${path}.xml
              --output ${CMAKE_CURRENT_BINARY_DIR}/ranks/${case}.np${np} --quiet)
    set_tests_properties(ranks.${case}.run.np${np} PROPERTIES FIXTURES_SETUP ranks.${case}.np${np}
      PROCESSORS ${np} LABELS "verification" TIMEOUT 600)
  endforeach()
  set_tests_properties(ranks.${case}.run.np2 PROPERTIES LABELS "verification;np2")
  add_test(NAME ranks.${case}.compare
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_histories.py
            ${CMAKE_CURRENT_BINARY_DIR}/ranks/${case}.np1/${case}.csv
            ${CMAKE_CURRENT_BINARY_DIR}/ranks/${case}.np2/${case}.csv --rtol 1e-8 ${ranks_columns_${case}})
  set_tests_properties(ranks.${case}.compare PROPERTIES
    FIXTURES_REQUIRED "ranks.${case}.np1;ranks.${case}.np2" LABELS "verification;np2")
endforeach()

# Finite elements (VERIFICATION.md cases 7-9) and rigid bodies.
shrike_gtest(Hex8 LABELS unit RANKS 1)
shrike_gtest(FePatch LABELS verification)
shrike_gtest(FeBar LABELS verification)
shrike_gtest(FeCantilever LABELS verification)
shrike_gtest(RigidBody LABELS verification)

# ParaView reads FE results too (the 2-rank cantilever: elements gathered by id).
if(EXISTS "${SHRIKE_PVPYTHON}" AND EXISTS "${SHRIKE_XVFB_RUN}")
  add_test(NAME paraview.fe_cantilever.check
    COMMAND ${SHRIKE_XVFB_RUN} -a ${SHRIKE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_results.py
            ${CMAKE_CURRENT_BINARY_DIR}/ranks/fe_cantilever.np2/fe_cantilever.e --blocks beam --points 315
            --min-steps 5 --end-time 2.6 --point-vars DISPL,VEL,CONTACT_FORCE --cell-vars VON_MISES,PRESSURE
            --min-displacement 0.03)
  set_tests_properties(paraview.fe_cantilever.check PROPERTIES LABELS unit
    FIXTURES_REQUIRED ranks.fe_cantilever.np2)
  # ... and SHELL4 blocks (the 2-rank shell strip).
  add_test(NAME paraview.shell_cantilever.check
    COMMAND ${SHRIKE_XVFB_RUN} -a ${SHRIKE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_results.py
            ${CMAKE_CURRENT_BINARY_DIR}/ranks/shell_cantilever.np2/shell_cantilever.e --blocks strip --points 63
            --min-steps 5 --end-time 15 --cell-vars VON_MISES,PRESSURE --min-displacement 0.1)
  set_tests_properties(paraview.shell_cantilever.check PROPERTIES LABELS unit
    FIXTURES_REQUIRED ranks.shell_cantilever.np2)
endif()

# Contact (VERIFICATION.md case 10).
shrike_gtest(ContactSphere LABELS verification)
shrike_gtest(WilbeckBird LABELS verification)
# The headline case, shortened, at 2 ranks (issue 7).
shrike_gtest(FanBirdstrike LABELS verification RANKS 2)
# Its variants: deformable titanium blades tied to the hub, and the Lagrangian (hex8) bird.
shrike_gtest(FanTitanium LABELS verification RANKS 2)
shrike_gtest(FanLagrangian LABELS verification RANKS 2)
# Belytschko-Lin-Tsay shells (theory.md §4.3): element pieces, membrane patch test, VERIFICATION.md
# case 9 for shells, energy of a vibrating plate.
shrike_gtest(ShellElement LABELS unit RANKS 1)
shrike_gtest(ShellPatch LABELS verification)
shrike_gtest(ShellCantilever LABELS verification)
shrike_gtest(ShellEnergy LABELS verification)
# The stiffness hourglass control (issue 17 part 4): the elastic plate under the sphere, the
# shell strip.
shrike_gtest(HourglassStiffness LABELS verification)
# Rounded edges and corners for particles (theory.md eq. (50a)).
shrike_gtest(ContactEdges LABELS verification)
shrike_gtest(ContactFriction LABELS verification)
# Robustness: no leak at a rigid cube's corner, edge and four-face junction, none through a thin
# plate at 1,000 m/s with searches 50 steps apart.
shrike_gtest(ContactRobustness LABELS verification)
# FE-FE node-to-face contact (theory.md §5.4): block on an elastic and on a rigid plate,
# self-contact of a folded shell strip.
shrike_gtest(ContactNodes LABELS verification)
# Contact surfaces from Exodus side sets and node sets: the same result as the whole part when
# they cover the touched faces, excluded faces not felt, bad sets reported.
shrike_gtest(ContactSurfaces LABELS verification)
shrike_gtest(FeErosion LABELS verification)
# Eroded shells' mass and energies in the history (issue 17, theory.md eqs. (73)-(74)): a
# spinning strip torn at its centre; live + eroded shares = the totals, the balance closes.
shrike_gtest(ShellErodedEnergy LABELS verification)
# Eroding contact (issue 17 part 3, theory.md §5.5): an SPH sphere perforating an eroding hex8
# plate; the three-mesh study runs with SHRIKE_LONG_TESTS set (docs/verification.md).
shrike_gtest(ErodingContact LABELS verification)
# ... and through 'Nodes to Surface' (theory.md eqs. (75)-(76)): a free rigid hex8 projectile
# perforating the eroding plate; its three-mesh study at 1 rank (13 s; 80 s at 2 ranks on a
# busy 2-core machine, and ranks.eroding_rigid_perforation.bits has the run's bits at 1-4 ranks).
shrike_gtest(ErodingNodes LABELS verification)
shrike_gtest(ErodingNodesMeshStudy LABELS verification RANKS 1)
# Solid elements turned into particles during the run (issue 20 part 2, theory.md §4.6): the
# plate's failed elements as debris particles; mass and momentum exact, the energy balance with
# the conversion's term, bad inputs.
shrike_gtest(SolidToSph LABELS verification)
# The blade monitor (issue 17 part 5, theory.md §7.1): per-blade tip deflection and root loads of
# a pre-stressed three-blade rotor against the rotating bar's static solution; the material
# columns against the element fields; 1, 2 and 3 ranks (the blades' roots tied to the hub).
shrike_gtest(BladeMonitor LABELS verification RANKS 1 2 3)
# Their restarts, each checkpointed while the plate erodes, continued bit for bit on the other
# rank count: eroding_perforation at step 300 (the eroded set and the exposed faces' offsets),
# eroding_rigid_perforation at step 50 (the slaves' forces on the rebuilt surface),
# solid_to_sph_perforation at step 150 (issue 20 part 2: 100-odd woken particles, their
# elements' shares gone from the nodes), distortion_step_ratio at step 60 (the element's first
# step, which its 'Erosion Time Step Ratio' compares with at step 131). Each case: name, end
# time, checkpoint interval.
string(JOIN " " eroding_mpiexec ${SHRIKE_MPIEXEC})
foreach(spec "eroding_perforation;0.012;300" "eroding_rigid_perforation;0.02;50"
        "solid_to_sph_perforation;0.012;150" "distortion_step_ratio;0.8;60")
  list(GET spec 0 name)
  list(GET spec 1 end)
  list(GET spec 2 every)
  foreach(ranks "2;1" "1;2")
    list(GET ranks 0 a)
    list(GET ranks 1 b)
    add_test(NAME restart.${name}.np${a}to${b}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.py --shrike $<TARGET_FILE:shrike>
              "--mpiexec=${eroding_mpiexec}"
              --input ${PROJECT_SOURCE_DIR}/input/verification/${name}.xml
              --work ${CMAKE_CURRENT_BINARY_DIR}/restart/${name}.${a}to${b}
              --end-time ${end} --every ${every} --np-first ${a} --np-second ${b} --exact)
    set_tests_properties(restart.${name}.np${a}to${b} PROPERTIES LABELS "verification;np2"
      PROCESSORS 2 TIMEOUT 300)
  endforeach()
endforeach()

# Checkpoint and restart (issue 8; docs/architecture.md): the continued run against the
# uninterrupted one on the same ranks (SPH, FE + contact, FE-FE contact, rigid body, forced
# re-balances, symmetry planes), the kept series, bad checkpoints (also a flipped bit in the
# data); then across rank counts (2 -> 1, 1 -> 2) and a run stopped by SIGTERM.
shrike_gtest(Checkpoint LABELS unit)
string(JOIN " " restart_mpiexec ${SHRIKE_MPIEXEC})
set(restart_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.py
    --shrike $<TARGET_FILE:shrike> "--mpiexec=${restart_mpiexec}")
# Bit for bit (--exact) across rank counts too: the sums do not depend on the decomposition
# (theory.md §6.4); 2 -> 3 and 1 -> 4 ranks (oversubscribed) as well.
foreach(ranks "2;1" "1;2" "2;3" "1;4")
  list(GET ranks 0 a)
  list(GET ranks 1 b)
  # FE-FE contact (Nodes to Surface, symmetric) with the block 0.05 mm above the plate, so that
  # the checkpoint (step 40) is in contact; symmetry planes: the Sod tube shortened to 0.2.
  foreach(case sph_collision verification/contact_sphere verification/contact_fe_block verification/sod)
    get_filename_component(name ${case} NAME)
    if(name STREQUAL "sph_collision")
      set(args --end-time 0.004 --every 60)
    elseif(name STREQUAL "contact_fe_block")
      set(args --end-time 0.012 --every 40
          --replace "{-4.7, -4.8, 0.5}" "{-4.7, -4.8, 0.05}" --replace "{5.3, 5.2, 6.5}" "{5.3, 5.2, 6.05}")
    elseif(name STREQUAL "sod")
      set(args --end-time 0.03 --every 18
          --replace "{-0.6, 0, 0}" "{-0.1, 0, 0}" --replace "{1.0, 0.04, 0.04}" "{0.1, 0.04, 0.04}")
    else()
      set(args --end-time 0.012 --every 250)
    endif()
    add_test(NAME restart.${name}.np${a}to${b}
      COMMAND ${restart_check} --input ${PROJECT_SOURCE_DIR}/input/${case}.xml
              --work ${CMAKE_CURRENT_BINARY_DIR}/restart/${name}.${a}to${b} ${args}
              --np-first ${a} --np-second ${b} --exact)
    set_tests_properties(restart.${name}.np${a}to${b} PROPERTIES LABELS "verification;np2"
      PROCESSORS 2 TIMEOUT 300)
  endforeach()
endforeach()
# Signals as batch systems and launchers send them (README, "Signals"), each to a running 2-rank
# job once it has a checkpoint: a checkpoint and the last frame at the end of the step, the stop
# message naming the signal and the checkpoint, exit code 75, and a continuation on 2 ranks
# that ends bit for bit as the uninterrupted run. SIGTERM to each rank (srun, a batch system's
# time limit), sent again every 5 ms while the ranks stop (a second signal, also while the
# checkpoint is written, changes nothing), and SIGUSR2 to each rank (Slurm's --signal); SIGUSR1
# to mpirun, which forwards it; SIGTERM and SIGINT to mpirun (a time limit that signals the
# launcher, Ctrl-C), which sends the ranks SIGTERM after odls_base_sigkill_timeout (2 s here)
# and SIGKILL as long again after that, and then reports its own exit code (1): the ranks'
# codes come from a wrapper. Those two runs last longer than the kill timeout (end time
# 0.03 ms). Last, the wall time limit (0.005 min) of a run that would take longer.
set(signal_case --input ${PROJECT_SOURCE_DIR}/input/sph_collision.xml --every 20 --np-first 2
    --np-second 2 --exact)
foreach(t "sigterm;--signal;TERM;--to;ranks;--repeat;100;--end-time;0.004"
          "signal.usr2_ranks;--signal;USR2;--to;ranks;--end-time;0.004"
          "signal.usr1_mpirun;--signal;USR1;--to;mpirun;--end-time;0.004"
          "signal.term_mpirun;--signal;TERM;--to;mpirun;--kill-timeout;2;--end-time;0.03"
          "signal.int_mpirun;--signal;INT;--to;mpirun;--kill-timeout;2;--end-time;0.03"
          "wall_limit;--wall-limit;0.005;--end-time;0.012")
  list(POP_FRONT t name)
  add_test(NAME restart.${name}.np2
    COMMAND ${restart_check} ${signal_case} --work ${CMAKE_CURRENT_BINARY_DIR}/restart/${name} ${t})
  set_tests_properties(restart.${name}.np2 PROPERTIES LABELS "verification;np2" PROCESSORS 2 TIMEOUT 300)
endforeach()
# Restart bit for bit from every checkpoint (issue 18): a small bird on an elastic shell plate
# (Particles to Surface), checkpoints every 40 steps, each while particles are in contact, each
# continued on as many ranks as wrote it; and one written on SIGTERM in the middle of the
# contact (the signal sent once the checkpoint of step 60 exists). At 1 and 2 ranks; every
# history column (17 digits) and every variable of the last frame compared bit for bit.
set(bird_shell --input ${PROJECT_SOURCE_DIR}/input/verification/bird_shell.xml --exact
    --require-active contact_strike_active)
foreach(np 1 2)
  add_test(NAME restart.each.bird_shell.np${np}
    COMMAND ${restart_check} ${bird_shell} --each --every 40 --np-first ${np} --np-second ${np}
            --work ${CMAKE_CURRENT_BINARY_DIR}/restart/each.bird_shell.np${np})
  add_test(NAME restart.signal.bird_shell.np${np}
    COMMAND ${restart_check} ${bird_shell} --signal TERM --to ranks --every 60 --np-first ${np}
            --np-second ${np} --work ${CMAKE_CURRENT_BINARY_DIR}/restart/signal.bird_shell.np${np})
  set_tests_properties(restart.each.bird_shell.np${np} restart.signal.bird_shell.np${np} PROPERTIES
    LABELS "verification" PROCESSORS ${np} TIMEOUT 300)
endforeach()
set_tests_properties(restart.each.bird_shell.np2 restart.signal.bird_shell.np2 PROPERTIES
  LABELS "verification;np2")
# Bit for bit on any number of ranks (issue 18; theory.md §6.4): every history column and every
# variable of the last frame with the same bits at 1, 2, 3 and 4 ranks (3 and 4 oversubscribed:
# halos with several neighbours). ranks_check.py --set Reproducible false makes them fail.
set(ranks_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks_check.py
    --shrike $<TARGET_FILE:shrike> "--mpiexec=${restart_mpiexec}")
# The FE cantilevers (hex8, shells): their RCB-split elements' contributions to shared nodes
# summed from slots in element order. Contact, its records added in key order on every rank: the
# bird at 15 degrees on an elastic shell plate (bird_shell, 38 particles in contact at most), a
# sphere on an elastic plate, FE-FE Nodes to Surface (the block 0.05 mm above the plate: 136 slave
# nodes in contact); the small fan to 0.6 ms (SPH bird, rigid rotating blades); the pre-loaded
# rotating bars (hex8, shells): the relaxation's damping and convergence from exact sums; the
# sphere perforating an eroding plate (the surface rebuilt from the eroded set on every rank);
# the rigid projectile through it by eroding Nodes to Surface (the slaves' liveness too); the
# three-blade rotor (the forces of nodes tied to a rigid body summed on every rank's copy, as
# the hub's resultant, its drive's work and the blade monitor's root loads need them); the
# Lagrangian bird on the fan to 0.4 ms (Nodes to Surface with every bird node a slave: before
# 2026-12-25 the ranks held different lists of the bird's inner nodes, so 2 ranks lost a third
# of the slaves, contact energy 42 J against 104 J at 1 rank, and 3 ranks stopped in MPI).
foreach(case sph_collision verification/sod verification/fe_cantilever verification/shell_cantilever
        verification/bird_shell verification/contact_sphere verification/contact_fe_block fan_birdstrike
        verification/preload_bar verification/preload_shell_bar verification/eroding_perforation
        verification/eroding_rigid_perforation verification/blade_monitor
        verification/solid_to_sph_perforation fan_birdstrike_lagrangian)
  get_filename_component(name ${case} NAME)
  if(name STREQUAL "sod")
    set(args --end-time 0.03
        --replace "{-0.6, 0, 0}" "{-0.1, 0, 0}" --replace "{1.0, 0.04, 0.04}" "{0.1, 0.04, 0.04}")
  elseif(name STREQUAL "fe_cantilever")
    set(args --end-time 0.8)
  elseif(name STREQUAL "shell_cantilever")
    set(args --end-time 4)
  elseif(name STREQUAL "bird_shell")
    set(args --end-time 0.1)
  elseif(name STREQUAL "contact_sphere")
    set(args --end-time 0.012)
  elseif(name STREQUAL "contact_fe_block")
    set(args --end-time 0.012
        --replace "{-4.7, -4.8, 0.5}" "{-4.7, -4.8, 0.05}" --replace "{5.3, 5.2, 6.5}" "{5.3, 5.2, 6.05}")
  elseif(name STREQUAL "fan_birdstrike")
    set(args --end-time 0.6)
  elseif(name STREQUAL "fan_birdstrike_lagrangian")
    set(args --end-time 0.4)  # erosion has exposed inner bird nodes to the blades
  elseif(name MATCHES "^preload")
    set(args --end-time 0.1)
  elseif(name STREQUAL "blade_monitor")
    set(args)  # its whole run: pre-load, 0.1 ms spinning; blade roots tied to the hub
  elseif(name STREQUAL "solid_to_sph_perforation")
    set(args --end-time 0.012)  # 145 conversions, the debris in contact
  elseif(name MATCHES "^eroding_")
    set(args)  # its whole run (0.03 ms): the perforation with the surface changing
  else()
    set(args --end-time 0.004)
  endif()
  add_test(NAME ranks.${name}.bits
    COMMAND ${ranks_check} --input ${PROJECT_SOURCE_DIR}/input/${case}.xml
            --work ${CMAKE_CURRENT_BINARY_DIR}/ranks/${name}.bits ${args} --np 1 2 3 4)
  set_tests_properties(ranks.${name}.bits PROPERTIES LABELS "verification;np2" PROCESSORS 2
    TIMEOUT 300)
endforeach()
# Fewer items than ranks (issue 17): RCB asks Zoltan for at most one part per item, the other
# ranks own nothing. One hex8 and one shell (the Johnson-Cook damage cases, one element each,
# through their failure) at 1, 2 and 3 ranks, the hex8 case with two elements at 3 ranks, two
# SPH particles (sph_collision with one particle a block) at 3 ranks: the same bits as at 1
# rank. Before the fix, Zoltan's LB_Partition failed at set-up in every one of them.
set(few_hex8 --input ${PROJECT_SOURCE_DIR}/input/verification/jc_damage_hex8_uniaxial.xml)
set(few_shell --input ${PROJECT_SOURCE_DIR}/input/verification/jc_damage_shell_uniaxial.xml)
foreach(t "one_hex8;${few_hex8};--np;1;2;3"
          "one_shell;${few_shell};--np;1;2;3"
          "two_hex8;${few_hex8};--replace;\"{1, 1, 1}\";\"{2, 1, 1}\";--replace;\"{1, 1, 1}\";\"{2, 1, 1}\";--np;1;3"
          "two_particles;--input;${PROJECT_SOURCE_DIR}/input/sph_collision.xml;--replace;{-10.5, -5, -5};{-1.5, -0.5, -0.5};--replace;{-0.5, 5, 5};{-0.5, 0.5, 0.5};--replace;{0.5, -5, -5};{0.5, -0.5, -0.5};--replace;{10.5, 5, 5};{1.5, 0.5, 0.5};--np;1;2;3")
  list(POP_FRONT t name)
  add_test(NAME ranks.${name}.bits
    COMMAND ${ranks_check} ${t} --work ${CMAKE_CURRENT_BINARY_DIR}/ranks/${name}.bits)
  set_tests_properties(ranks.${name}.bits PROPERTIES LABELS "verification;np2" PROCESSORS 2
    TIMEOUT 300)
endforeach()
# A pre-load state written at 1 rank and read at 1, 2 and 3: the same bits (the state is read
# by global id; ranks.preload_bar.bits shows relaxing gives the same bits at any rank count).
set(preload_state ${CMAKE_CURRENT_BINARY_DIR}/ranks/preload_state)
add_test(NAME ranks.preload_state.write
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
          $<TARGET_FILE:shrike> ${CMAKE_CURRENT_SOURCE_DIR}/inputs/preload_write.xml --quiet
          --output ${preload_state})
set_tests_properties(ranks.preload_state.write PROPERTIES LABELS "verification"
  FIXTURES_SETUP ranks.preload_state)
add_test(NAME ranks.preload_state.bits
  COMMAND ${ranks_check} --input ${PROJECT_SOURCE_DIR}/input/verification/preload_bar.xml
          --work ${CMAKE_CURRENT_BINARY_DIR}/ranks/preload_state.bits --end-time 0.1
          --replace "<Parameter name=\"Tolerance\" type=\"double\" value=\"1e-4\"/>"
                    "<Parameter name=\"Read State\" type=\"string\" value=\"${preload_state}/bar.preload.h5\"/>"
          --np 1 2 3)
set_tests_properties(ranks.preload_state.bits PROPERTIES LABELS "verification;np2" PROCESSORS 2
  TIMEOUT 300 FIXTURES_REQUIRED ranks.preload_state)
# Rank independence of the Sod tube (shortened as above) and the Hugoniot case (issue 4): every
# particle's fields in the final frame (gathered by global id) and the history on 1 and 2 ranks,
# over a short run, within 1e-8 (the collision and the ball on a wall: ranks.* above).
foreach(case sod hugoniot)
  if(case STREQUAL "sod")
    set(args --end-time 0.03
        --replace "{-0.6, 0, 0}" "{-0.1, 0, 0}" --replace "{1.0, 0.04, 0.04}" "{0.1, 0.04, 0.04}")
  else()
    set(args --end-time 0.002)
  endif()
  add_test(NAME ranks.${case}.fields
    COMMAND ${restart_check} --input ${PROJECT_SOURCE_DIR}/input/verification/${case}.xml
            --work ${CMAKE_CURRENT_BINARY_DIR}/ranks/${case}.fields ${args}
            --np-first 1 --np-second 2 --no-restart --rtol 1e-8)
  set_tests_properties(ranks.${case}.fields PROPERTIES LABELS "verification;np2" PROCESSORS 2
    TIMEOUT 300)
endforeach()
# The command line: a corrupt checkpoint is an input error (exit 1) naming the file.
shrike_expect_error(cli.restart.corrupt EXIT 1 LABELS unit
  COMMAND ${shrike_exe} ${PROJECT_SOURCE_DIR}/input/sph_collision.xml --output ${CMAKE_CURRENT_BINARY_DIR}/restart/corrupt
          --restart ${shrike_bad}/corrupt_checkpoint.h5
  MATCH "input error: checkpoint '.*corrupt_checkpoint[.]h5': the HDF5 file cannot be opened [(]damaged or truncated[)]")
shrike_expect_error(cli.restart.corrupt.np2 EXIT 1 NP 2 LABELS unit
  COMMAND ${shrike_exe} ${PROJECT_SOURCE_DIR}/input/sph_collision.xml --output ${CMAKE_CURRENT_BINARY_DIR}/restart/corrupt2
          --restart ${shrike_bad}/corrupt_checkpoint.h5
  MATCH "input error: checkpoint '.*corrupt_checkpoint[.]h5': the HDF5 file cannot be opened [(]damaged or truncated[)]")
shrike_expect_error(cli.restart.missing EXIT 1 LABELS unit
  COMMAND ${shrike_exe} ${PROJECT_SOURCE_DIR}/input/sph_collision.xml --output ${CMAKE_CURRENT_BINARY_DIR}/restart/missing
          --restart ${shrike_bad}/no_such_checkpoint.h5
  MATCH "input error: checkpoint '.*no_such_checkpoint[.]h5': no such file")
# --- Faults (issue 8): NaN/Inf in any field, the bounding box, the time-step floor, failed
# writes; every rank stops at once (1 and 2 ranks), after a last frame and history row.
shrike_gtest(Faults LABELS unit)
set(shrike_faults ${CMAKE_CURRENT_SOURCE_DIR}/inputs/faults)
foreach(np 1 2)
  shrike_expect_error(fault.bounding_box.np${np} EXIT 2 NP ${np} LABELS unit
    COMMAND ${shrike_exe} ${shrike_faults}/bounding_box.xml --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/faults/box.np${np}
    MATCH "shrike: run stopped: particle [0-9]+ of part 'block' left the bounding box [(]-10, -10, -10[)] - [(]3[.]2, 10, 10[)]"
          "x = [(]3[.]2[0-9]*, [0-9.]+, [0-9.]+[)], v = [(]1000, 0, 0[)] at step [0-9]+, time"
          "last output frame and history row written at step [0-9]+ [(].*box[.]np${np}/bounding_box[.]e, .*bounding_box[.]csv[)]")
  # A full disk: a file-size limit (SIGXFSZ ignored, so the write fails with EFBIG) that the
  # results file reaches after a few frames. The run stops at the failing write, naming it.
  shrike_expect_error(fault.full_disk.np${np} EXIT 2 NP ${np} LABELS unit
    COMMAND bash -c "trap '' XFSZ && ulimit -f 200 && exec \"$0\" \"$@\"" ${shrike_exe} ${shrike_faults}/full_disk.xml --quiet
            --output ${CMAKE_CURRENT_BINARY_DIR}/faults/full.np${np}
    MATCH "shrike: run stopped: Exodus file '.*full[.]np${np}/full_disk[.]e': step [0-9]+: .* failed: .*"
          "the last output could not be written")
endforeach()

# --- LS-DYNA keyword decks (issue 19 part 1): input/lsdyna/<case>.k run directly must give the
# time history of input/<case>.xml (the ranks.<case>.run.np1 run) to 1e-10, at 1 and 2 ranks.
foreach(case sph_collision fe_cantilever)
  foreach(np 1 2)
    add_test(NAME lsdyna.${case}.run.np${np}
      COMMAND ${SHRIKE_MPIEXEC} -np ${np} $<TARGET_FILE:shrike> ${PROJECT_SOURCE_DIR}/input/lsdyna/${case}.k
              --output ${CMAKE_CURRENT_BINARY_DIR}/lsdyna/${case}.np${np} --quiet)
    set_tests_properties(lsdyna.${case}.run.np${np} PROPERTIES FIXTURES_SETUP lsdyna.${case}.np${np}
      PROCESSORS ${np} LABELS "verification" TIMEOUT 600)
    add_test(NAME lsdyna.${case}.compare.np${np}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_histories.py
              ${CMAKE_CURRENT_BINARY_DIR}/ranks/${case}.np1/${case}.csv
              ${CMAKE_CURRENT_BINARY_DIR}/lsdyna/${case}.np${np}/${case}.csv --rtol 1e-10)
    set_tests_properties(lsdyna.${case}.compare.np${np} PROPERTIES
      FIXTURES_REQUIRED "ranks.${case}.np1;lsdyna.${case}.np${np}" LABELS "verification")
  endforeach()
  set_tests_properties(lsdyna.${case}.run.np2 lsdyna.${case}.compare.np2 PROPERTIES LABELS "verification;np2")
endforeach()
# Twins over a shortened run (tests/lsdyna_twin.py: both inputs' end time set, the XML on 1 rank,
# the deck directly on 1 and 2), their histories, contact columns too, to 1e-10: the bird on the
# plate (*MAT_NULL, *EOS_GRUNEISEN, *HOURGLASS Q1 Q2 as the SPH viscosity,
# *CONTACT_AUTOMATIC_NODES_TO_SURFACE with VDC) over 0.5 ms, impact and shock included; the
# small bird on the pinned elastic shell plate (*ELEMENT_SHELL, *SECTION_SHELL NIP 5, the edges'
# *BOUNDARY_SPC_SET, *CONTROL_BULK_VISCOSITY as the SPH viscosity) over its whole 0.1 ms.
string(JOIN " " lsdyna_mpiexec ${SHRIKE_MPIEXEC})
set(lsdyna_columns_bird_plate kinetic_energy,internal_energy,total_energy,momentum_x,contact_energy,contact_strike_force_x,contact_strike_max_penetration,contact_strike_max_pressure)
set(lsdyna_end_bird_plate 0.5)
set(lsdyna_xml_bird_plate bird_plate)
set(lsdyna_columns_bird_shell kinetic_energy,internal_energy,total_energy,momentum_x,momentum_y,contact_energy,contact_strike_force_x,contact_strike_max_penetration)
set(lsdyna_end_bird_shell 0.1)
set(lsdyna_xml_bird_shell verification/bird_shell)
# The fan (*BOUNDARY_PRESCRIBED_MOTION_RIGID on the constrained *MAT_RIGID hub and blades, a
# part-set master) over 0.4 ms, the bird well into the blades. Its mesh cards are made at build
# time (apps/CMakeLists.txt). The XML's SPH/Skin, which no keyword sets, is dropped: with the
# contact's 10-step bucket search it changes the fan's history (docs/status.md).
set(lsdyna_columns_fan_birdstrike kinetic_energy,internal_energy,total_energy,momentum_x,contact_energy,rigid_blades_force_x,rigid_blades_moment_x,rigid_hub_force_x)
set(lsdyna_end_fan_birdstrike 0.4)
set(lsdyna_xml_fan_birdstrike fan_birdstrike)
set(lsdyna_args_fan_birdstrike --xml-drop "name=\"Skin\"")
foreach(case bird_plate bird_shell fan_birdstrike)
  foreach(np 1 2)
    add_test(NAME lsdyna.${case}.np${np}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lsdyna_twin.py --shrike $<TARGET_FILE:shrike>
              "--mpiexec=${lsdyna_mpiexec}" --xml ${PROJECT_SOURCE_DIR}/input/${lsdyna_xml_${case}}.xml
              --deck ${PROJECT_SOURCE_DIR}/input/lsdyna/${case}.k --work ${CMAKE_CURRENT_BINARY_DIR}/lsdyna/${case}.twin.np${np}
              --end-time ${lsdyna_end_${case}} --np ${np} --columns ${lsdyna_columns_${case}}
              ${lsdyna_args_${case}})
    set_tests_properties(lsdyna.${case}.np${np} PROPERTIES LABELS "verification" PROCESSORS ${np} TIMEOUT 900)
  endforeach()
  set_tests_properties(lsdyna.${case}.np2 PROPERTIES LABELS "verification;np2")
endforeach()
# A bad deck run directly: exit 1 with the importer's list, at 1 and 2 ranks.
foreach(np 1 2)
  shrike_expect_error(cli.deck_bad.np${np} EXIT 1 NP ${np} LABELS unit
    COMMAND ${shrike_exe} ${shrike_bad}/bad_deck.k --output ${CMAKE_CURRENT_BINARY_DIR}/cli/deck_bad.np${np}
    MATCH "shrike: input error: keyword deck '.*bad_deck.k': 2 problem[(]s[)]:"
          "bad_deck.k:4: [*]MAT_ELASTIC, card 1, field 'E' [(]columns 21-30[)]: 'seventy' is not a number"
          "bad_deck.k:7: [*]DEFINE_TABLE: not understood")
endforeach()

# The malformed-deck corpus (tests/inputs/decks/NNN_name.k, written by tests/corpus/make_decks.py):
# each deck states the messages it must give; run_case.py checks them, the exit code and that
# nothing crashed or hung, at 1 and 2 ranks. 000_good must pass.
file(GLOB shrike_decks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inputs/decks/*.k)
string(REPLACE ";" " " decks_np2 "${SHRIKE_MPIEXEC};-np;2")
foreach(deck ${shrike_decks})
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME deck.${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_case.py
           --shrike $<TARGET_FILE:shrike> --work ${CMAKE_CURRENT_BINARY_DIR}/decks ${deck})
  add_test(NAME deck.${name}.np2 COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_case.py
           --shrike $<TARGET_FILE:shrike> --work ${CMAKE_CURRENT_BINARY_DIR}/decks --suffix .np2
           --launcher "${decks_np2}" ${deck})
  set_tests_properties(deck.${name} PROPERTIES LABELS unit TIMEOUT 120)
  set_tests_properties(deck.${name}.np2 PROPERTIES LABELS "unit;np2" TIMEOUT 120 PROCESSORS 2)
endforeach()

# --- The bad-input corpus (issue 8): tests/inputs/corpus/NNN_name.xml, each stating the message
# fragments it must give (tests/corpus/make_corpus.py writes them); its Exodus files are made at
# test time from a valid mesh (tests/corpus/make_meshes.py). run_case.py checks exit code 1, the
# messages, no signal, no hang, no stack trace. A few again at 2 ranks (no hang, one report).
set(corpus_work ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME corpus.meshes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/make_meshes.py
         $<TARGET_FILE:shrike-mesh> ${corpus_work})
set_tests_properties(corpus.meshes PROPERTIES LABELS unit FIXTURES_SETUP shrike_corpus_meshes)
file(GLOB shrike_corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inputs/corpus/*.xml)
foreach(case ${shrike_corpus})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME corpus.${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_case.py
           --shrike $<TARGET_FILE:shrike> --work ${corpus_work} ${case})
  set_tests_properties(corpus.${name} PROPERTIES LABELS unit TIMEOUT 120
    FIXTURES_REQUIRED shrike_corpus_meshes)
endforeach()
string(REPLACE ";" " " corpus_np2 "${SHRIKE_MPIEXEC};-np;2")
foreach(name 001_xml_truncated_mid_tag 043_nan_end_time 127_mesh_truncated_header 157_mesh_block_used_twice
             122_initial_penetration_error)
  add_test(NAME corpus.${name}.np2 COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_case.py
           --shrike $<TARGET_FILE:shrike> --work ${corpus_work} --suffix .np2 --launcher "${corpus_np2}"
           ${CMAKE_CURRENT_SOURCE_DIR}/inputs/corpus/${name}.xml)
  set_tests_properties(corpus.${name}.np2 PROPERTIES LABELS "unit;np2" TIMEOUT 120 PROCESSORS 2
    FIXTURES_REQUIRED shrike_corpus_meshes)
endforeach()

# Johnson-Cook damage and failure (issue 17 part 2, theory.md eqs. (58)-(62)): particles, one
# hex8 and one shell (one element, also at 2 ranks) fail at the analytic failure strain in
# tension, shear and biaxial tension.
shrike_gtest(JohnsonCookDamage LABELS verification)
# Johnson-Cook heating by plastic work (issue 22 part 5, theory.md eq. (26b)): one hex8 and one
# shell (one element, also at 2 ranks) sheared to a shear strain of 1 follow the analytic
# adiabatic curve T* = 1 - exp(-k ep), and TEMPERATURE is in the results.
shrike_gtest(JohnsonCookHeating LABELS verification)
# Distortion erosion of hex8 (issue 20 part 2, theory.md eqs. (83)-(84)): one element sheared
# to the 'Erosion Jacobian' (and turned into particles) or compressed to the 'Erosion Time Step
# Ratio' fails in the step that crosses the analytic time.
shrike_gtest(DistortionErosion LABELS verification)
# 'Failed Layers' (issue 17): a Johnson-Cook shell bent while stretched, its layers failing from
# the top fibre, erodes at the failure of its 1st, 2nd, 3rd layer as asked.
shrike_gtest(ShellFailedLayers LABELS verification)
# Damage constants that give a failure strain ef <= 0 where it is used (theory.md eq. (62)), and
# a shell part whose 'Failed Layers' exceeds its layers: refused, naming the parameters.
# The pre-load stage (theory.md §4.5): its parts, rotation and state file; a relaxation that
# does not converge stops before the impact (exit 2).
shrike_expect_error(cli.bad.preload_unknown_part EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/preload_unknown_part.xml
  MATCH "preload_unknown_part.xml: Shrike/Preload: 'Parts': 'barr' is not a part of the model. Parts: 'hub', 'bar'")
shrike_expect_error(cli.bad.preload_rigid_part EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/preload_rigid_part.xml
  MATCH "preload_rigid_part.xml: Shrike/Preload: 'Parts': 'hub' has no deformable FE node to relax")
shrike_expect_error(cli.bad.preload_no_rpm EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/preload_no_rpm.xml
  MATCH "preload_no_rpm.xml: Shrike/Preload: 'RPM' must be positive")
shrike_expect_error(cli.bad.preload_missing_state EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/preload_missing_state.xml
  MATCH "preload_missing_state.xml: Shrike/Preload: 'Read State' = '.*no_such_state.h5': no such file")
shrike_expect_error(cli.bad.preload_not_converged EXIT 2 LABELS unit
  COMMAND ${shrike_exe} ${shrike_bad}/preload_not_converged.xml --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/preload_not_converged
  MATCH "Shrike/Preload: the dynamic relaxation did not converge: after 20 steps the residual is"
        "The impact stage was not started")
shrike_expect_error(cli.bad.preload_not_converged.np2 EXIT 2 NP 2 LABELS unit
  COMMAND ${shrike_exe} ${shrike_bad}/preload_not_converged.xml --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/preload_not_converged_np2
  MATCH "Shrike/Preload: the dynamic relaxation did not converge: after 20 steps")
shrike_expect_error(cli.bad.jc_damage_d123 EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/jc_damage_d123.xml
  MATCH "jc_damage_d123.xml: Shrike/Materials/titanium: Johnson-Cook damage: the failure strain D1 [+] D2 exp[(]D3 s[*][)] = -0[.]12[0-9]* is not positive at the triaxiality s[*] = 2/3"
        "'D1', 'D2' and 'D3' must give a positive failure strain for s[*] in [[]-2/3, 2/3[]]")
shrike_expect_error(cli.bad.jc_damage_d5 EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/jc_damage_d5.xml
  MATCH "jc_damage_d5.xml: Shrike/Materials/titanium: Johnson-Cook damage: 'D5' = -1[.]5 makes the temperature factor 1 [+] D5 T[*] = -0[.]5 not positive at the melt"
        "D5 > -1 is needed")
# A Velocity condition's 'Angular Velocity' with a component its RX/RY/RZ do not prescribe.
shrike_expect_error(cli.bad.angular_velocity_not_prescribed EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/angular_velocity_not_prescribed.xml
  MATCH "angular_velocity_not_prescribed.xml: Shrike/Boundary Conditions/bent: 'Angular Velocity' has a non-zero y component, but 'RY' is false: it would not be prescribed")
shrike_expect_error(cli.bad.shell_failed_layers EXIT 1 LABELS unit
  COMMAND ${shrike_exe} --check ${shrike_bad}/shell_failed_layers.xml
  MATCH "shell_failed_layers.xml: Shrike/Parts/sheet: 'Failed Layers' = 4 exceeds 'Integration Points' = 3")
