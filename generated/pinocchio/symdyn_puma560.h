// C declarations of generated/examples/c_abi.rs (the static library
// target/release/examples/libc_abi.a): the generated PUMA 560 inverse dynamics
// and symdyn's generic Luh recursion over batches of states, and the robot's
// parameters as robots/puma560.yaml gives them. Rows of 6 doubles.
#pragma once
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
// Values per joint written by symdyn_puma560_links.
enum { SYMDYN_LINK_VALUES = 17 };
// a, cos alpha, sin alpha, d, mass, com[3], inertia about the com[3][3] (row by
// row) of each of the 6 joints; 0 on success, 1 if the YAML cannot be read, 2 if
// the robot is not the plain standard D-H arm these programs assume.
int symdyn_puma560_links(double *out);
// tau[k] = generated inverse_dynamics(q[k], qd[k], qdd[k], wrench[k]), k < n.
void symdyn_puma560_inverse_dynamics(size_t n, const double *q, const double *qd, const double *qdd,
                                     const double *wrench, double *tau);
// The same by the generic Luh recursion; 0 on success, 1 if the YAML cannot be read.
int symdyn_puma560_generic_luh(size_t n, const double *q, const double *qd, const double *qdd,
                               const double *wrench, double *tau);
#ifdef __cplusplus
}
#endif
