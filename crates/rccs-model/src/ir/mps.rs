//! Free-MPS writer and reader for `MilpModel`.
