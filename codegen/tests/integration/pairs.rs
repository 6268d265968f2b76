//! Pair files, their located errors, and `symdyn control`.
