NAME rnd920
OBJSENSE
    MAX
ROWS
 N obj
 G r0
 L r1
 E r2
 E r3
 G r4
 L r5
 L r6
COLUMNS
    M0 'MARKER' 'INTORG'
    x0 obj -2.0
    x0 r0 -1.0
    x0 r1 2.0
    x0 r2 2.0
    x0 r4 4.0
    x0 r5 -1.5
    x0 r6 -1.0
    M1 'MARKER' 'INTEND'
    x1 obj 3.0
    x1 r1 3.0
    x1 r2 4.0
    x1 r3 0.5
    x1 r4 -3.0
    x1 r5 1.0
    M2 'MARKER' 'INTORG'
    x2 obj -3.0
    x2 r0 1.0
    x2 r1 1.0
    x2 r2 -3.0
    x2 r3 2.0
    x2 r4 -1.0
    x3 obj 0.5
    x3 r0 1.0
    x3 r1 4.0
    x3 r2 -1.0
    x3 r4 -2.0
    x3 r6 0.5
    x4 obj 1.0
    x4 r0 -2.0
    x4 r1 1.0
    x4 r3 -2.0
    M5 'MARKER' 'INTEND'
    x5 obj 3.0
    x5 r1 0.5
    x5 r2 3.0
    x5 r4 -1.0
    x5 r5 3.0
    x5 r6 -3.0
    x6 obj -2.0
    x6 r0 -3.0
    x6 r1 -1.5
    x6 r2 4.0
    x6 r3 -3.0
    x6 r4 2.0
RHS
    rhs r0 -5.0
    rhs r1 -6.0
    rhs r2 1.0
    rhs r3 2.25
    rhs r4 7.5
    rhs r5 -4.75
    rhs r6 -6.75
RANGES
    rng r0 -3.0
    rng r1 1.0
    rng r2 -4.0
BOUNDS
 FR bnd x0
 BV bnd x3
 MI bnd x4
 UP bnd x4 0.0
 FR bnd x5
 LO bnd x6 3.0
ENDATA
