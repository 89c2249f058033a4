$ The keyword twin of input/verification/fe_cantilever.xml (VERIFICATION.md case 9): a steel
$ hex8 cantilever 100 x 10 x 10 mm (20 x 2 x 4 elements) clamped at x = 0 (*BOUNDARY_SPC_SET on
$ the node set beam_xmin) and released at 0.1 m/s across. Units mm, ms, kg. `shrike
$ fe_cantilever.k` gives the XML run's time history to 1e-10 (tests/Tests.cmake,
$ lsdyna.fe_cantilever). The mesh and the node set are in fe_cantilever_mesh.k
$ (scripts/lsdyna_mesh.py, from the box Shrike generates).
*KEYWORD
*TITLE
Cantilever vibration, hex8 (VERIFICATION.md case 9)
*MAT_ELASTIC_TITLE
steel
$      MID        RO         E        PR
         1   7.85e-6     210.0       0.3
*SECTION_SOLID
$    SECID    ELFORM
         1         1
*PART
beam
$      PID     SECID       MID
         1         1         1
*INCLUDE
fe_cantilever_mesh.k
*BOUNDARY_SPC_SET
$     NSID       CID      DOFX      DOFY      DOFZ     DOFRX     DOFRY     DOFRZ
         1         0         1         1         1         0         0         0
*INITIAL_VELOCITY_GENERATION
$       ID      STYP     OMEGA        VX        VY        VZ
         1         2       0.0       0.0       0.0       0.1
$       XC        YC        ZC        NX        NY        NZ
       0.0       0.0       0.0       0.0       0.0       0.0
*CONTROL_TERMINATION
       2.6
*DATABASE_BINARY_D3PLOT
      0.05
*END
