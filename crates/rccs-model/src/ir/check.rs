//! Exact solution checker for a `MilpModel`: worst bound, row and integrality violation (MIPLIB-checker style).
