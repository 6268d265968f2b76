//! The commands of the command line, as library functions that return their
//! output as text: each loads its input through the [`pipeline`](crate::pipeline)
//! and calls the layers below the same way the Builder and the macro do.

pub(crate) mod eval;
pub(crate) mod frames;
pub(crate) mod table;
