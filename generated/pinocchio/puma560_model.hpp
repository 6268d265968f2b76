// What puma560.cpp and casadi_gen.cpp share: the PUMA 560's links as the C
// ABI of generated/examples/c_abi.rs reads them from robots/puma560.yaml, and
// Pinocchio's model of the same arm, with a frame "tool" at the tool point
// (the YAML has no tool transform; symdyn_puma560_links checks that).
#pragma once

#include "symdyn_puma560.h"

#include <pinocchio/multibody.hpp>

#include <array>
#include <cstdio>
#include <string>

namespace puma560 {

constexpr int kDof = 6;
using Vec3 = std::array<double, 3>;

struct Link {
  double a, ca, sa, d, m;
  Vec3 c;
  std::array<Vec3, 3> inertia;  // about the com, row by row
};
using Links = std::array<Link, kDof>;

// The links of robots/puma560.yaml through the C ABI; false (with a message)
// if the library and this header disagree or the file is not the plain arm.
inline bool load_links(Links &links) {
  if (symdyn_link_values() != SYMDYN_LINK_VALUES) {
    std::fprintf(stderr, "symdyn_puma560.h and libc_abi.a disagree on the values per joint (%d, %zu)\n",
                 static_cast<int>(SYMDYN_LINK_VALUES), symdyn_link_values());
    return false;
  }
  std::array<double, kDof * SYMDYN_LINK_VALUES> raw;
  if (int status = symdyn_puma560_links(raw.data())) {
    std::fprintf(stderr, "symdyn_puma560_links failed (%d): robots/puma560.yaml unreadable or not plain D-H\n", status);
    return false;
  }
  for (int i = 0; i < kDof; ++i) {
    const double *v = raw.data() + i * SYMDYN_LINK_VALUES;
    links[i] = {v[0], v[1], v[2], v[3], v[4], {v[5], v[6], v[7]}, {{{v[8], v[9], v[10]}, {v[11], v[12], v[13]}, {v[14], v[15], v[16]}}}};
  }
  return true;
}

// Tz(d) Tx(a) Rx(alpha): standard D-H frame i in the frame of joint i (that
// is, D-H frame i-1 turned by q_i about its z).
inline pinocchio::SE3 dh(const Link &l) {
  Eigen::Matrix3d rx;
  rx << 1, 0, 0, 0, l.ca, -l.sa, 0, l.sa, l.ca;
  return pinocchio::SE3(rx, Eigen::Vector3d(l.a, 0, l.d));
}

// Pinocchio's model of the arm: joint i turns about z of D-H frame i-1; link
// i's inertia sits in D-H frame i = joint frame * dh(link i); the frame
// "tool" is D-H frame 6 (the tool point and the tool's axes).
inline pinocchio::Model model(const Links &links) {
  pinocchio::Model model;
  pinocchio::JointIndex parent = 0;
  for (int i = 0; i < kDof; ++i) {
    const Link &l = links[i];
    pinocchio::SE3 placement = i == 0 ? pinocchio::SE3::Identity() : dh(links[i - 1]);
    parent = model.addJoint(parent, pinocchio::JointModelRZ(), placement, "joint" + std::to_string(i + 1));
    Eigen::Matrix3d inertia;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inertia(r, c) = l.inertia[r][c];
    pinocchio::Inertia body(l.m, Eigen::Vector3d(l.c[0], l.c[1], l.c[2]), pinocchio::Symmetric3(inertia));
    model.appendBodyToJoint(parent, body, dh(l));
  }
  model.addFrame(pinocchio::Frame("tool", parent, dh(links[kDof - 1]), pinocchio::OP_FRAME));
  model.gravity.linear(Eigen::Vector3d(0, 0, -9.81));
  return model;
}

// Symdyn's tool wrench w = [f, n] (what the tool applies to the environment,
// world coordinates, moment about the tool point) as Pinocchio's external force
// on the last joint (what the environment applies to that body, in the joint's
// local frame, moment about the joint's origin): -w, rotated into the joint
// frame by R = oMi[last].rotation() (computed by the caller's forward
// kinematics) and moved from the tool point to the joint origin (t, the tool
// point in the joint frame). The torques then gain J^T w, as symdyn's.
template <typename Scalar, typename Rotation, typename Translation, typename Wrench>
pinocchio::ForceTpl<Scalar> tool_force(const Rotation &R, const Translation &t, const Wrench &w) {
  using V3 = Eigen::Matrix<Scalar, 3, 1>;
  const V3 f = -(R.transpose() * w.template head<3>());
  const V3 n = -(R.transpose() * w.template tail<3>());
  return pinocchio::SE3Tpl<Scalar>(Eigen::Matrix<Scalar, 3, 3>::Identity(), t).act(pinocchio::ForceTpl<Scalar>(f, n));
}

}  // namespace puma560
