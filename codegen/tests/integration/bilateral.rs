//! The designed closed-loop properties of the master-slave laws (CONTROL.md 3).
