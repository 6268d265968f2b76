//! Passes over a recorded graph (after the folding its constructors do as it
//! is built): they know the graph, nothing of robots.

pub mod factor;
