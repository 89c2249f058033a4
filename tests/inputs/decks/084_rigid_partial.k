*KEYWORD
*TITLE
corpus base: an SPH pair above a hex8 plate
*MAT_ELASTIC
         1    2.7e-6      70.0       0.3
*MAT_RIGID
         5   7.85e-6
       1.0         1         0
*SECTION_SPH
         1       1.2
*SECTION_SOLID
         2         1
*PART
ball
         1         1         1
*PART
plate
         2         2         5
*NODE
       1             0.0             0.0             0.0
       2             4.0             0.0             0.0
       3             4.0             4.0             0.0
       4             0.0             4.0             0.0
       5             0.0             0.0             1.0
       6             4.0             0.0             1.0
       7             4.0             4.0             1.0
       8             0.0             4.0             1.0
      21             1.5             2.0             3.0
      22             2.5             2.0             3.0
*ELEMENT_SOLID
      10       2       1       2       3       4       5       6       7       8
*ELEMENT_SPH
      21       1          2.7e-6
      22       1          2.7e-6
*INITIAL_VELOCITY_GENERATION
         1         2       0.0       0.0       0.0     -10.0
       0.0       0.0       0.0       0.0       0.0       0.0
*CONTROL_TERMINATION
      0.01
*DATABASE_BINARY_D3PLOT
     0.001
*END
$ Malformed deck (rigid_partial): a free rigid body held in x only (valid).
$ expect: input and mesh are valid
$ exit: 0
