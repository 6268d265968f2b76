// The PUMA 560's forward kinematics, Jacobian, tip velocity, Jdot qdot, inverse
// dynamics (without and with a tool wrench) and mass matrix timed side by side
// in one process: symdyn's
// generated code (and, for the inverse dynamics, its generic Luh recursion)
// through the C ABI of generated/examples/c_abi.rs; the C that Pinocchio's
// CasADi code generation writes for rnea, forwardKinematics, the frame
// Jacobian, velocity and classical acceleration, and crba (casadi_gen.cpp), with CasADi's default options and with its option cse, each
// compiled by gcc at two sets of flags (two objects, distinct symbol prefixes);
// Pinocchio's numeric algorithms for the same; and, for the inverse
// dynamics without wrench, a hand-written C++ recursion (Luh, Walker and Paul,
// in link coordinates); and, for scale, symdyn's batched sin_cos of the joint
// angles beside the C library's sin and cos. Every code gets the same 1,000 random states and must
// agree with symdyn's generated code to 1e-9 of its largest output value before
// anything is timed. Built and run by run.sh beside this.
//
// Conventions, as symdyn's: the wrench [f, n] is what the tool applies to the
// environment, world coordinates, moment about the tool point (Pinocchio gets it
// as fext on the last joint, puma560_model.hpp); a pose is the tool frame's
// rotation in the world column by column, then the tool point; J (column by
// column), the tip velocity and Jdot qdot are the tool point's, world axes,
// linear over angular (Pinocchio's LOCAL_WORLD_ALIGNED); M is the whole
// symmetric matrix (Pinocchio's crba fills the upper triangle; the lower one is
// copied from it).
//
// Usage: puma560 [ROUNDS]   (default 400 rounds after 40 warm-up rounds)

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include "puma560_model.hpp"

// Written by casadi_gen (run.sh): the same Functions under four prefixes.
#include "base_cse_puma560.h"
#include "base_puma560.h"
#include "native_cse_puma560.h"
#include "native_puma560.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

// The gcc flags of the two objects of CasADi's C (run.sh sets them).
#ifndef PUMA560_CASADI_BASE_FLAGS
#define PUMA560_CASADI_BASE_FLAGS "?"
#endif
#ifndef PUMA560_CASADI_NATIVE_FLAGS
#define PUMA560_CASADI_NATIVE_FLAGS "?"
#endif

namespace {

using puma560::kDof;
using puma560::Link;
using puma560::Vec3;
constexpr size_t kStates = 1000;
using Row = std::array<double, kDof>;

Vec3 add(const Vec3 &x, const Vec3 &y) { return {x[0] + y[0], x[1] + y[1], x[2] + y[2]}; }
Vec3 scale(double s, const Vec3 &x) { return {s * x[0], s * x[1], s * x[2]}; }
Vec3 cross(const Vec3 &x, const Vec3 &y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}
double dot(const Vec3 &x, const Vec3 &y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }
Vec3 matvec(const std::array<Vec3, 3> &m, const Vec3 &x) { return {dot(m[0], x), dot(m[1], x), dot(m[2], x)}; }

// The rotation from link frame i to frame i-1, R = Rz(q) Rx(alpha), as rows.
std::array<Vec3, 3> rotation(double cq, double sq, const Link &l) {
  return {{{cq, -sq * l.ca, sq * l.sa}, {sq, cq * l.ca, -cq * l.sa}, {0.0, l.sa, l.ca}}};
}
Vec3 times_transpose(const std::array<Vec3, 3> &r, const Vec3 &x) {  // R^T x
  return {r[0][0] * x[0] + r[1][0] * x[1] + r[2][0] * x[2], r[0][1] * x[0] + r[1][1] * x[1] + r[2][1] * x[2],
          r[0][2] * x[0] + r[1][2] * x[1] + r[2][2] * x[2]};
}

// The textbook recursion (Fu, Gonzalez and Lee, Robotics, 1987, ch. 3.3.5) for
// standard D-H revolute joints, each vector in its own link frame, as one would
// write it by hand: w, wd, vd forward; f, n backward about the previous origin.
struct HandWritten {
  std::array<Link, kDof> links;
  Row operator()(const Row &q, const Row &qd, const Row &qdd) const {
    std::array<std::array<Vec3, 3>, kDof> r;
    std::array<Vec3, kDof> p, force, moment;
    Vec3 w{0, 0, 0}, wd{0, 0, 0}, vd{0, 0, 9.81};  // -gravity
    for (int i = 0; i < kDof; ++i) {
      const Link &l = links[i];
      r[i] = rotation(std::cos(q[i]), std::sin(q[i]), l);
      p[i] = {l.a, l.d * l.sa, l.d * l.ca};
      const Vec3 z{0, 0, 1};
      Vec3 wd_prev = add(add(wd, scale(qdd[i], z)), cross(w, scale(qd[i], z)));
      w = times_transpose(r[i], add(w, scale(qd[i], z)));
      wd = times_transpose(r[i], wd_prev);
      vd = add(add(times_transpose(r[i], vd), cross(wd, p[i])), cross(w, cross(w, p[i])));
      Vec3 vc = add(add(vd, cross(wd, l.c)), cross(w, cross(w, l.c)));
      force[i] = scale(l.m, vc);
      moment[i] = add(matvec(l.inertia, wd), cross(w, matvec(l.inertia, w)));
    }
    Row tau{};
    Vec3 f{0, 0, 0}, n{0, 0, 0};
    for (int i = kDof - 1; i >= 0; --i) {
      Vec3 f_next = f, n_next = n;
      if (i + 1 < kDof) {
        f_next = matvec(r[i + 1], f);
        n_next = matvec(r[i + 1], n);
      }
      f = add(f_next, force[i]);
      n = add(add(add(n_next, cross(p[i], f_next)), cross(add(p[i], links[i].c), force[i])), moment[i]);
      tau[i] = n[1] * links[i].sa + n[2] * links[i].ca;  // n . (R^T z)
    }
    return tau;
  }
};

// SplitMix64, uniform in [lo, hi).
struct Rng {
  uint64_t s;
  double uniform(double lo, double hi) {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
  }
};

// The value at fraction p of the sorted values (nearest rank).
double quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

// One of CasADi's generated functions over a batch, called as its generated
// header says: pointers to the inputs (rows of 6) and to the output row, and
// the work vectors its _work function asks for (none, for these).
using CasadiFn = int (*)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
using CasadiWork = int (*)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);

class CasadiBatch {
 public:
  CasadiBatch(const char *name, CasadiFn f, CasadiWork work, std::vector<const Row *> inputs, double *out, size_t width)
      : name_(name), f_(f), inputs_(std::move(inputs)), out_(out), width_(width) {
    casadi_int n_arg = 0, n_res = 0, n_iw = 0, n_w = 0;
    work(&n_arg, &n_res, &n_iw, &n_w);
    if (n_arg < static_cast<casadi_int>(inputs_.size()) || n_res < 1) {
      std::fprintf(stderr, "%s: %lld inputs and %lld outputs, not %zu and 1\n", name, static_cast<long long>(n_arg),
                   static_cast<long long>(n_res), inputs_.size());
      std::exit(1);
    }
    arg_.assign(n_arg, nullptr);
    res_.assign(n_res, nullptr);
    iw_.assign(n_iw, 0);
    w_.assign(n_w, 0.0);
  }
  void operator()() {
    int failed = 0;
    for (size_t k = 0; k < kStates; ++k) {
      for (size_t i = 0; i < inputs_.size(); ++i) arg_[i] = inputs_[i][k].data();
      res_[0] = out_ + k * width_;
      failed |= f_(arg_.data(), res_.data(), iw_.data(), w_.data(), 0);
    }
    if (failed) {
      std::fprintf(stderr, "%s returned an error\n", name_);
      std::exit(1);
    }
  }

 private:
  const char *name_;
  CasadiFn f_;
  std::vector<const Row *> inputs_;
  double *out_;
  size_t width_;
  std::vector<const casadi_real *> arg_;
  std::vector<casadi_real *> res_;
  std::vector<casadi_int> iw_;
  std::vector<casadi_real> w_;
};

struct CasadiSet {
  std::string label;
  CasadiFn rnea, rnea_fext, fk, crba, jacobian, tip_velocity, jdot_qdot;
  CasadiWork rnea_work, rnea_fext_work, fk_work, crba_work, jacobian_work, tip_velocity_work, jdot_qdot_work;
};
#define PUMA560_CASADI_SET(P, LABEL)                                                                              \
  CasadiSet {                                                                                                     \
    LABEL, P##_rnea, P##_rnea_fext, P##_fk, P##_crba, P##_jacobian, P##_tip_velocity, P##_jdot_qdot, P##_rnea_work, \
        P##_rnea_fext_work, P##_fk_work, P##_crba_work, P##_jacobian_work, P##_tip_velocity_work, P##_jdot_qdot_work \
  }

struct Code {
  std::string name;
  std::function<void()> batch;  // writes kStates rows of the suite's width into out
};

struct Suite {
  std::string title;
  size_t width;
  std::vector<Code> codes;  // the first is symdyn's generated code, the reference
};

}  // namespace

int main(int argc, char **argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 400;
  if (rounds < 1) {
    std::fprintf(stderr, "ROUNDS: a positive number of rounds, not '%s'\n", argv[1]);
    return 2;
  }
  puma560::Links links;
  if (!puma560::load_links(links)) return 1;
  const HandWritten hand{links};
  const pinocchio::Model model = puma560::model(links);
  pinocchio::Data data(model);
  const pinocchio::FrameIndex tool = model.getFrameId("tool");
  const pinocchio::JointIndex last = model.frames[tool].parentJoint;
  const Eigen::Vector3d tool_point = model.frames[tool].placement.translation();
  std::vector<pinocchio::Force> fext(model.njoints, pinocchio::Force::Zero());

  // The states of symdyn's benchmarks' ranges (not the same draws).
  Rng rng{0x1234567890abcdefULL};
  std::vector<Row> q(kStates), qd(kStates), qdd(kStates), wrench(kStates), zero(kStates, Row{});
  for (size_t k = 0; k < kStates; ++k)
    for (int i = 0; i < kDof; ++i) {
      q[k][i] = rng.uniform(-3, 3);
      qd[k][i] = rng.uniform(-2, 2);
      qdd[k][i] = rng.uniform(-5, 5);
      wrench[k][i] = rng.uniform(-20, 20);
    }
  std::vector<double> out(kStates * SYMDYN_MASS_MATRIX_VALUES);
  Eigen::Matrix<double, kDof, 1> eq, eqd, eqdd;
  auto load = [&](size_t k) {
    eq = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(q[k].data());
    eqd = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(qd[k].data());
    eqdd = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(qdd[k].data());
  };
  auto tau_out = [&](size_t k, const Eigen::VectorXd &t) {
    for (int i = 0; i < kDof; ++i) out[k * kDof + i] = t[i];
  };

  const std::vector<CasadiSet> sets = {
      PUMA560_CASADI_SET(base, "CasADi C, gcc " PUMA560_CASADI_BASE_FLAGS),
      PUMA560_CASADI_SET(native, "CasADi C, gcc " PUMA560_CASADI_NATIVE_FLAGS),
      PUMA560_CASADI_SET(base_cse, "CasADi C (option cse), gcc " PUMA560_CASADI_BASE_FLAGS),
      PUMA560_CASADI_SET(native_cse, "CasADi C (option cse), gcc " PUMA560_CASADI_NATIVE_FLAGS),
  };
  auto casadi = [&](const CasadiSet &s, const char *which, CasadiFn f, CasadiWork work, std::vector<const Row *> in,
                    size_t width) {
    return Code{s.label + " " + which, CasadiBatch(which, f, work, std::move(in), out.data(), width)};
  };

  std::vector<Suite> suites;
  {
    Suite id{"inverse dynamics without wrench (symdyn's inverse_dynamics and generic recursion get a zero wrench)", kDof, {}};
    id.codes.push_back({"symdyn generated inverse_dynamics_without_wrench",
                        [&] { symdyn_puma560_inverse_dynamics_without_wrench(kStates, q[0].data(), qd[0].data(), qdd[0].data(), out.data()); }});
    id.codes.push_back({"symdyn generated inverse_dynamics, zero wrench",
                        [&] { symdyn_puma560_inverse_dynamics(kStates, q[0].data(), qd[0].data(), qdd[0].data(), zero[0].data(), out.data()); }});
    id.codes.push_back({"symdyn generic Luh recursion", [&] {
                          if (symdyn_puma560_generic_luh(kStates, q[0].data(), qd[0].data(), qdd[0].data(), zero[0].data(), out.data())) {
                            std::fprintf(stderr, "symdyn_puma560_generic_luh: robots/puma560.yaml unreadable\n");
                            std::exit(1);
                          }
                        }});
    for (const CasadiSet &s : sets) id.codes.push_back(casadi(s, "rnea", s.rnea, s.rnea_work, {q.data(), qd.data(), qdd.data()}, kDof));
    id.codes.push_back({"Pinocchio numeric rnea", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            load(k);
                            tau_out(k, pinocchio::rnea(model, data, eq, eqd, eqdd));
                          }
                        }});
    id.codes.push_back({"hand-written C++ recursion", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            const Row t = hand(q[k], qd[k], qdd[k]);
                            std::copy(t.begin(), t.end(), out.begin() + k * kDof);
                          }
                        }});
    suites.push_back(std::move(id));
  }
  {
    Suite id{"inverse dynamics with a tool wrench", kDof, {}};
    id.codes.push_back({"symdyn generated inverse_dynamics", [&] {
                          symdyn_puma560_inverse_dynamics(kStates, q[0].data(), qd[0].data(), qdd[0].data(), wrench[0].data(), out.data());
                        }});
    id.codes.push_back({"symdyn generic Luh recursion", [&] {
                          if (symdyn_puma560_generic_luh(kStates, q[0].data(), qd[0].data(), qdd[0].data(), wrench[0].data(), out.data())) {
                            std::fprintf(stderr, "symdyn_puma560_generic_luh: robots/puma560.yaml unreadable\n");
                            std::exit(1);
                          }
                        }});
    for (const CasadiSet &s : sets)
      id.codes.push_back(casadi(s, "rnea_fext", s.rnea_fext, s.rnea_fext_work, {q.data(), qd.data(), qdd.data(), wrench.data()}, kDof));
    id.codes.push_back({"Pinocchio numeric forwardKinematics, fext, rnea", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            load(k);
                            pinocchio::forwardKinematics(model, data, eq);
                            fext[last] = puma560::tool_force<double>(data.oMi[last].rotation(), tool_point,
                                                                     Eigen::Map<const Eigen::Matrix<double, 6, 1>>(wrench[k].data()));
                            tau_out(k, pinocchio::rnea(model, data, eq, eqd, eqdd, fext));
                          }
                        }});
    suites.push_back(std::move(id));
  }
  {
    Suite fk{"forward kinematics (tool pose)", SYMDYN_POSE_VALUES, {}};
    fk.codes.push_back({"symdyn generated forward_kinematics",
                        [&] { symdyn_puma560_forward_kinematics(kStates, q[0].data(), out.data()); }});
    for (const CasadiSet &s : sets) fk.codes.push_back(casadi(s, "fk", s.fk, s.fk_work, {q.data()}, SYMDYN_POSE_VALUES));
    fk.codes.push_back({"Pinocchio numeric forwardKinematics, updateFramePlacement", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            eq = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(q[k].data());
                            pinocchio::forwardKinematics(model, data, eq);
                            const pinocchio::SE3 &pose = pinocchio::updateFramePlacement(model, data, tool);
                            double *o = out.data() + k * SYMDYN_POSE_VALUES;
                            Eigen::Map<Eigen::Matrix3d> rotation(o);
                            Eigen::Map<Eigen::Vector3d> position(o + 9);
                            rotation = pose.rotation();
                            position = pose.translation();
                          }
                        }});
    suites.push_back(std::move(fk));
  }
  {
    Suite jac{"Jacobian (tool point, world axes)", SYMDYN_JACOBIAN_VALUES, {}};
    jac.codes.push_back({"symdyn generated jacobian", [&] { symdyn_puma560_jacobian(kStates, q[0].data(), out.data()); }});
    for (const CasadiSet &s : sets)
      jac.codes.push_back(casadi(s, "jacobian", s.jacobian, s.jacobian_work, {q.data()}, SYMDYN_JACOBIAN_VALUES));
    jac.codes.push_back({"Pinocchio numeric computeFrameJacobian (LOCAL_WORLD_ALIGNED)", [&] {
                           pinocchio::Data::Matrix6x j = pinocchio::Data::Matrix6x::Zero(6, model.nv);
                           for (size_t k = 0; k < kStates; ++k) {
                             eq = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(q[k].data());
                             pinocchio::computeFrameJacobian(model, data, eq, tool, pinocchio::LOCAL_WORLD_ALIGNED, j);
                             Eigen::Map<Eigen::Matrix<double, 6, kDof>>(out.data() + k * SYMDYN_JACOBIAN_VALUES) = j;
                           }
                         }});
    suites.push_back(std::move(jac));
  }
  {
    Suite tv{"tip velocity (tool point, world axes)", 6, {}};
    tv.codes.push_back({"symdyn generated tip_velocity",
                        [&] { symdyn_puma560_tip_velocity(kStates, q[0].data(), qd[0].data(), out.data()); }});
    for (const CasadiSet &s : sets)
      tv.codes.push_back(casadi(s, "tip_velocity", s.tip_velocity, s.tip_velocity_work, {q.data(), qd.data()}, 6));
    tv.codes.push_back({"Pinocchio numeric forwardKinematics (q, v), getFrameVelocity", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            load(k);
                            pinocchio::forwardKinematics(model, data, eq, eqd);
                            Eigen::Map<Eigen::Matrix<double, 6, 1>>(out.data() + k * 6) =
                                pinocchio::getFrameVelocity(model, data, tool, pinocchio::LOCAL_WORLD_ALIGNED).toVector();
                          }
                        }});
    suites.push_back(std::move(tv));
  }
  {
    Suite ja{"Jdot qdot (tool point's classical acceleration at zero joint acceleration, world axes)", 6, {}};
    ja.codes.push_back({"symdyn generated jdot_qdot",
                        [&] { symdyn_puma560_jdot_qdot(kStates, q[0].data(), qd[0].data(), out.data()); }});
    for (const CasadiSet &s : sets)
      ja.codes.push_back(casadi(s, "jdot_qdot", s.jdot_qdot, s.jdot_qdot_work, {q.data(), qd.data()}, 6));
    ja.codes.push_back({"Pinocchio numeric forwardKinematics (q, v, 0), getFrameClassicalAcceleration", [&] {
                          const Eigen::Matrix<double, kDof, 1> rest = Eigen::Matrix<double, kDof, 1>::Zero();
                          for (size_t k = 0; k < kStates; ++k) {
                            load(k);
                            pinocchio::forwardKinematics(model, data, eq, eqd, rest);
                            Eigen::Map<Eigen::Matrix<double, 6, 1>>(out.data() + k * 6) =
                                pinocchio::getFrameClassicalAcceleration(model, data, tool, pinocchio::LOCAL_WORLD_ALIGNED)
                                    .toVector();
                          }
                        }});
    suites.push_back(std::move(ja));
  }
  {
    Suite mm{"mass matrix", SYMDYN_MASS_MATRIX_VALUES, {}};
    mm.codes.push_back({"symdyn generated mass_matrix", [&] { symdyn_puma560_mass_matrix(kStates, q[0].data(), out.data()); }});
    for (const CasadiSet &s : sets) mm.codes.push_back(casadi(s, "crba", s.crba, s.crba_work, {q.data()}, SYMDYN_MASS_MATRIX_VALUES));
    mm.codes.push_back({"Pinocchio numeric crba (LOCAL), lower triangle copied", [&] {
                          for (size_t k = 0; k < kStates; ++k) {
                            eq = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(q[k].data());
                            const Eigen::MatrixXd &m = pinocchio::crba(model, data, eq, pinocchio::Convention::LOCAL);
                            double *o = out.data() + k * SYMDYN_MASS_MATRIX_VALUES;
                            for (int c = 0; c < kDof; ++c)
                              for (int r = 0; r < kDof; ++r) o[c * kDof + r] = r <= c ? m(r, c) : m(c, r);
                          }
                        }});
    suites.push_back(std::move(mm));
  }
  {
    // For scale: what the sines and cosines of the joint angles cost. CasADi's
    // C and the hand-written recursion call the C library's (gcc merges each
    // sin and cos of one angle into one sincos call, as it does here).
    Suite trig{"for scale: sine and cosine of the 6 joint angles", 12, {}};
    trig.codes.push_back({"symdyn generated sin_cos (batched, 6 angles)",
                          [&] { symdyn_puma560_sin_cos(kStates, q[0].data(), out.data()); }});
    trig.codes.push_back({"C library std::sin, std::cos (6 angles)", [&] {
                            for (size_t k = 0; k < kStates; ++k)
                              for (int i = 0; i < kDof; ++i) {
                                const double x = q[k][i];  // so that no store in between can change it
                                out[k * 12 + i] = std::sin(x);
                                out[k * 12 + kDof + i] = std::cos(x);
                              }
                          }});
    suites.push_back(std::move(trig));
  }

  // Agreement first: every code against symdyn's generated one, 1e-9 of the
  // largest absolute output value of the suite. The output is filled with NaN
  // before each code, so a code that writes nothing, or writes NaN or
  // infinity, fails.
  bool agree = true;
  for (const Suite &s : suites) {
    const size_t n = kStates * s.width;
    auto run_fresh = [&](size_t c) {
      std::fill(out.begin(), out.begin() + n, std::nan(""));
      s.codes[c].batch();
    };
    run_fresh(0);
    const std::vector<double> reference(out.begin(), out.begin() + n);
    double largest = 0;
    bool finite = true;
    for (double v : reference) {
      finite = finite && std::isfinite(v);
      largest = std::max(largest, std::fabs(v));
    }
    if (!finite || !(largest > 0)) {
      std::fprintf(stderr, "%s: symdyn's generated code gave a non-finite or all-zero output\n", s.title.c_str());
      return 1;
    }
    std::printf("%s: agreement with symdyn's generated code on %zu states (largest output value %.3g):\n", s.title.c_str(), kStates,
                largest);
    for (size_t c = 1; c < s.codes.size(); ++c) {
      run_fresh(c);
      double worst = 0;
      for (size_t i = 0; i < n; ++i) {
        const double e = std::fabs(out[i] - reference[i]);
        worst = std::isnan(e) ? e : std::max(worst, e);  // NaN sticks
        if (std::isnan(worst)) break;
      }
      std::printf("  %s: largest difference %.2e (%.1e of the largest value)\n", s.codes[c].name.c_str(), worst, worst / largest);
      agree = agree && worst <= 1e-9 * largest;  // false for NaN
    }
  }
  if (!agree) {
    std::fprintf(stderr, "some code disagrees with symdyn's by more than 1e-9 of the largest value\n");
    return 1;
  }

  // Interleaved rounds: each round times one batch of every code of every
  // suite, starting with a different one each round; per-round ratios to
  // symdyn's generated code of the same suite.
  using Clock = std::chrono::steady_clock;
  std::vector<std::pair<size_t, size_t>> all;  // (suite, code)
  for (size_t s = 0; s < suites.size(); ++s)
    for (size_t c = 0; c < suites[s].codes.size(); ++c) all.push_back({s, c});
  std::vector<std::vector<std::vector<double>>> ns(suites.size()), ratio(suites.size());
  for (size_t s = 0; s < suites.size(); ++s) {
    ns[s].resize(suites[s].codes.size());
    ratio[s].resize(suites[s].codes.size());
  }
  volatile double sink = 0;
  const int warm_up = rounds / 10;
  for (int round = 0; round < warm_up + rounds; ++round) {
    std::vector<std::vector<double>> t(suites.size());
    for (size_t s = 0; s < suites.size(); ++s) t[s].resize(suites[s].codes.size());
    for (size_t j = 0; j < all.size(); ++j) {
      const auto [s, c] = all[(j + round) % all.size()];
      const auto start = Clock::now();
      suites[s].codes[c].batch();
      t[s][c] = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / kStates;
      double total = 0;  // consumed, outside the timing
      for (size_t i = 0; i < kStates * suites[s].width; ++i) total += out[i];
      sink = sink + total;
    }
    if (round >= warm_up)
      for (size_t s = 0; s < suites.size(); ++s)
        for (size_t c = 0; c < suites[s].codes.size(); ++c) {
          ns[s][c].push_back(t[s][c]);
          ratio[s][c].push_back(t[s][c] / t[s][0]);
        }
  }
  std::printf("\n%d rounds of %zu states, every code of every table once per round, interleaved; medians, and the\n"
              "quartiles of the per-round ratios\n",
              rounds, kStates);
  for (size_t s = 0; s < suites.size(); ++s) {
    std::printf("\n%s\n\n| code | ns/call | time / symdyn (median of rounds) | quartiles of the ratio |\n| --- | ---: | ---: | --- |\n",
                suites[s].title.c_str());
    for (size_t c = 0; c < suites[s].codes.size(); ++c)
      std::printf("| %s | %.1f | %.2fx | %.2fx - %.2fx |\n", suites[s].codes[c].name.c_str(), quantile(ns[s][c], 0.5),
                  quantile(ratio[s][c], 0.5), quantile(ratio[s][c], 0.25), quantile(ratio[s][c], 0.75));
  }
  return 0;
}
