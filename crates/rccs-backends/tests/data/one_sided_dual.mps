NAME one_sided_dual
ROWS
 N obj
 E r0
COLUMNS
    x0 r0 1.0
    x1 obj 1.0
    x1 r0 -1.5
    M2 'MARKER' 'INTORG'
    x2 r0 -2.0
    MEND 'MARKER' 'INTEND'
RHS
    rhs r0 -1.0
BOUNDS
 LO bnd x0 2.0
 LO bnd x1 -5.0
 UP bnd x1 2.0
 LO bnd x2 3.0
ENDATA
