// C declarations of generated/examples/c_abi.rs (the static library
// target/release/examples/libc_abi.a): the generated PUMA 560 forward
// kinematics, Jacobian, tip velocity, Jdot qdot, inverse dynamics, mass matrix
// and batched sin_cos and symdyn's
// generic Luh recursion over batches of states, the generated functions' operation counts,
// and the robot's parameters as robots/puma560.yaml gives them.
//
// Batches are n rows of 6 doubles each for every input (q, qd, qdd, wrench)
// and n rows of the output's width (6 for tau, a tip velocity and Jdot qdot,
// SYMDYN_POSE_VALUES for a pose, SYMDYN_JACOBIAN_VALUES for J,
// SYMDYN_MASS_MATRIX_VALUES for M, 12 for sin_cos). For n > 0 every pointer must be non-null,
// aligned for double and valid for n rows, the output must not overlap the
// inputs, and no other thread may write to any of them (or read the output)
// during the call; for n = 0 nothing is accessed.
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
// standard D-H, zero offsets, no viscous friction, identity base and tool,
// gravity [0, 0, -9.81]); nothing is written then.
int symdyn_puma560_links(double *out);
// tau[k] = generated inverse_dynamics(q[k], qd[k], qdd[k], wrench[k]), k < n.
void symdyn_puma560_inverse_dynamics(size_t n, const double *q, const double *qd, const double *qdd,
                                     const double *wrench, double *tau);
// tau[k] = generated inverse_dynamics_without_wrench(q[k], qd[k], qdd[k]), k < n.
void symdyn_puma560_inverse_dynamics_without_wrench(size_t n, const double *q, const double *qd, const double *qdd,
                                                    double *tau);
// The same by the generic Luh recursion. Returns 0; 1 if the YAML cannot be
// read (nothing is written then).
int symdyn_puma560_generic_luh(size_t n, const double *q, const double *qd, const double *qdd,
                               const double *wrench, double *tau);
// Values per state of a pose (the tool frame's rotation in the world, column by
// column, then the tool point) and of a mass matrix (6 x 6, column by column).
enum { SYMDYN_POSE_VALUES = 12, SYMDYN_MASS_MATRIX_VALUES = 36 };
// pose[k] = generated forward_kinematics(q[k]), k < n.
void symdyn_puma560_forward_kinematics(size_t n, const double *q, double *pose);
// m[k] = generated mass_matrix(q[k]), k < n.
void symdyn_puma560_mass_matrix(size_t n, const double *q, double *m);
// Values per state of a Jacobian (6 x 6, column by column: the tool point's
// linear velocity over the angular velocity, world coordinates).
enum { SYMDYN_JACOBIAN_VALUES = 36 };
// j[k] = generated jacobian(q[k]), k < n.
void symdyn_puma560_jacobian(size_t n, const double *q, double *j);
// v[k] = generated tip_velocity(q[k], qd[k]), k < n: the tool point's linear
// velocity, then the angular velocity, world coordinates.
void symdyn_puma560_tip_velocity(size_t n, const double *q, const double *qd, double *v);
// a[k] = generated jdot_qdot(q[k], qd[k]), k < n: the tool point's classical
// acceleration at zero joint acceleration, then the angular one, world
// coordinates.
void symdyn_puma560_jdot_qdot(size_t n, const double *q, const double *qd, double *a);
// out[k] = sin of the 6 values of q[k], then their cos, by the generated
// module's batched sin_cos (what its functions call for the joint angles);
// rows of 6 in, 12 out.
void symdyn_puma560_sin_cos(size_t n, const double *q, double *out);
// Writes mul, add, neg, div, sqrt, trig of one generated function (its
// OpCounts) into out[0 .. 6] (non-null, aligned, may be uninitialised): which
// 0 = forward_kinematics, 1 = inverse_dynamics (with its wrench), 2 =
// mass_matrix, 3 = jacobian, 4 = tip_velocity, 5 = jdot_qdot. Returns 0; 1 for
// any other which (nothing is written then).
int symdyn_puma560_op_counts(unsigned which, size_t *out);
#ifdef __cplusplus
}
#endif
