NAME propagation_runaway
OBJSENSE
    MAX
ROWS
 N obj
 G r0
 G r1
 G r2
 L r3
 G r4
 E r5
COLUMNS
    x0 obj 1.0
    x0 r1 -1.0
    x0 r2 1.0
    x0 r3 2.0
    x0 r4 1.0
    x0 r5 4.0
    x1 obj -1.0
    x1 r0 -1.5
    x1 r1 0.5
    x1 r3 4.0
    x1 r4 0.5
    x1 r5 3.0
    x2 obj -3.0
    x2 r0 -1.5
    x2 r1 4.0
    x2 r2 -1.0
    x2 r3 -1.0
    x2 r4 -3.0
    x2 r5 -3.0
    M3 'MARKER' 'INTORG'
    x3 r0 3.0
    x3 r2 1.0
    x3 r4 -3.0
    N4 'MARKER' 'INTEND'
    x4 obj 2.0
    x4 r0 2.0
    x4 r1 -1.5
    x4 r2 -1.0
    x4 r3 4.0
    x4 r4 3.0
    x4 r5 -2.0
RHS
    rhs r0 12.5
    rhs r1 9.0
    rhs r2 10.5
    rhs r3 -6.0
    rhs r5 9.5
RANGES
    rng r2 -2.0
    rng r3 -2.0
    rng r5 4.0
BOUNDS
 LO bnd x2 -4.0
 BV bnd x3
 FR bnd x4
ENDATA
