NAME farkas_projection
ROWS
 N obj
 E r0
 E r1
 G r2
 L r3
 L r4
 G r5
COLUMNS
    x0 obj -2.0
    x0 r1 -2.0
    x0 r2 1.0
    x0 r3 -3.0
    x0 r4 3.0
    x1 obj -3.0
    x1 r0 1.0
    x1 r1 -1.5
    x1 r2 1.0
    x1 r3 -2.0
    x1 r4 3.0
    x1 r5 -1.5
    x2 obj -1.0
    x2 r0 3.0
    x2 r1 0.5
    x2 r3 4.0
    x2 r5 2.0
    x3 obj 0.5
    x3 r0 0.5
    x3 r1 2.0
    x3 r3 -1.0
    x4 obj 1.0
    x4 r0 3.0
    x4 r1 -2.0
    x4 r2 1.0
    x4 r3 -3.0
    x4 r4 2.0
RHS
    rhs r0 -2.0
    rhs r1 10.0
    rhs r2 7.5
    rhs r3 1.0
    rhs r4 -8.0
    rhs r5 4.5
RANGES
    rng r0 -3.0
    rng r2 -4.0
    rng r3 3.0
BOUNDS
 FR bnd x0
 LO bnd x1 -3.0
 UP bnd x1 -1.0
 LO bnd x2 2.0
 UP bnd x2 6.0
 FR bnd x3
 FR bnd x4
ENDATA
