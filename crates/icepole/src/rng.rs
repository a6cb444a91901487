//! Random numbers: NumPy's PCG64 and SeedSequence, so that a seed gives Gymnasium's draws.
