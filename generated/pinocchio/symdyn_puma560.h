// C declarations of generated/examples/c_abi.rs (the static library
// target/release/examples/libc_abi.a): the generated PUMA 560 inverse dynamics
// and symdyn's generic Luh recursion over batches of states, and the robot's
// parameters as robots/puma560.yaml gives them.
//
// Batches are n rows of 6 doubles each (q, qd, qdd, wrench in, tau out). For
// n > 0 every pointer must be non-null, aligned for double and valid for 6 n
// doubles, tau must not overlap the inputs, and no other thread may write to
// any of them (or read tau) during the call; for n = 0 nothing is accessed.
// The YAML's path is fixed when the library is built (its checkout).
#pragma once
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
// Values per joint written by symdyn_puma560_links; symdyn_link_values() is
// the library's own count, to check this copy against.
enum { SYMDYN_LINK_VALUES = 17 };
size_t symdyn_link_values(void);
// Writes a, cos alpha, sin alpha, d, mass, com[3] and the inertia about the com
// [3][3] (row by row) of each of the 6 joints into out[0 .. 6 * 17] (non-null,
// aligned, may be uninitialised). Returns 0; 1 if the YAML cannot be read, 2
// if the robot is not the plain arm these programs model (six revolute joints,
// standard D-H, zero offsets, no viscous friction, identity base, gravity
// [0, 0, -9.81]); nothing is written then.
int symdyn_puma560_links(double *out);
// tau[k] = generated inverse_dynamics(q[k], qd[k], qdd[k], wrench[k]), k < n.
void symdyn_puma560_inverse_dynamics(size_t n, const double *q, const double *qd, const double *qdd,
                                     const double *wrench, double *tau);
// The same by the generic Luh recursion. Returns 0; 1 if the YAML cannot be
// read (nothing is written then).
int symdyn_puma560_generic_luh(size_t n, const double *q, const double *qd, const double *qdd,
                               const double *wrench, double *tau);
#ifdef __cplusplus
}
#endif
