// PUMA 560 inverse dynamics timed side by side in one process: symdyn's
// generated code and its generic Luh recursion (through the C ABI of
// generated/examples/c_abi.rs), Pinocchio's RNEA, and a hand-written C++
// recursion (Luh, Walker and Paul, in link coordinates). All four get the same
// 1,000 random states with zero tip wrench (Pinocchio's rnea takes external
// forces per joint in local frames, symdyn a world-frame tool wrench; zero is
// the same for both) and must agree to 1e-9 before anything is timed. Built and run by run.sh beside this.
//
// Usage: puma560 [ROUNDS]   (default 400 rounds after 40 warm-up rounds)

#include "symdyn_puma560.h"

#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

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

namespace {

constexpr int kDof = 6;
constexpr size_t kStates = 1000;
using Row = std::array<double, kDof>;
using Vec3 = std::array<double, 3>;

struct Link {
  double a, ca, sa, d, m;
  Vec3 c;
  std::array<Vec3, 3> inertia;  // about the com, row by row
};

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

// Pinocchio's model of the same arm: joint i turns about z of D-H frame i-1;
// link i's inertia sits in D-H frame i = joint frame * Tz(d) Tx(a) Rx(alpha).
pinocchio::Model pinocchio_model(const std::array<Link, kDof> &links) {
  pinocchio::Model model;
  auto dh = [](const Link &l) {
    Eigen::Matrix3d rx;
    rx << 1, 0, 0, 0, l.ca, -l.sa, 0, l.sa, l.ca;
    return pinocchio::SE3(rx, Eigen::Vector3d(l.a, 0, l.d));
  };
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
  model.gravity.linear(Eigen::Vector3d(0, 0, -9.81));
  return model;
}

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

double sum(const std::vector<Row> &rows) {
  double s = 0;
  for (const Row &r : rows)
    for (double v : r) s += v;
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char **argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 400;
  if (rounds < 1) {
    std::fprintf(stderr, "ROUNDS: a positive number of rounds, not '%s'\n", argv[1]);
    return 2;
  }
  if (symdyn_link_values() != SYMDYN_LINK_VALUES) {
    std::fprintf(stderr, "symdyn_puma560.h and libc_abi.a disagree on the values per joint (%d, %zu)\n",
                 static_cast<int>(SYMDYN_LINK_VALUES), symdyn_link_values());
    return 1;
  }
  std::array<double, kDof * SYMDYN_LINK_VALUES> raw;
  if (int status = symdyn_puma560_links(raw.data())) {
    std::fprintf(stderr, "symdyn_puma560_links failed (%d): robots/puma560.yaml unreadable or not plain D-H\n", status);
    return 1;
  }
  std::array<Link, kDof> links;
  for (int i = 0; i < kDof; ++i) {
    const double *v = raw.data() + i * SYMDYN_LINK_VALUES;
    links[i] = {v[0], v[1], v[2], v[3], v[4], {v[5], v[6], v[7]}, {{{v[8], v[9], v[10]}, {v[11], v[12], v[13]}, {v[14], v[15], v[16]}}}};
  }
  const HandWritten hand{links};
  const pinocchio::Model model = pinocchio_model(links);
  pinocchio::Data data(model);

  // The states of symdyn's benchmarks' ranges (not the same draws).
  Rng rng{0x1234567890abcdefULL};
  std::vector<Row> q(kStates), qd(kStates), qdd(kStates), wrench(kStates, Row{});
  for (size_t k = 0; k < kStates; ++k)
    for (int i = 0; i < kDof; ++i) {
      q[k][i] = rng.uniform(-3, 3);
      qd[k][i] = rng.uniform(-2, 2);
      qdd[k][i] = rng.uniform(-5, 5);
    }
  std::vector<Row> tau(kStates);
  Eigen::Matrix<double, kDof, 1> eq, eqd, eqdd;

  // name, one batch writing tau
  const std::vector<std::pair<const char *, std::function<void()>>> codes = {
      {"symdyn generated inverse_dynamics",
       [&] { symdyn_puma560_inverse_dynamics(kStates, q[0].data(), qd[0].data(), qdd[0].data(), wrench[0].data(), tau[0].data()); }},
      {"symdyn generic Luh recursion",
       [&] {
         if (symdyn_puma560_generic_luh(kStates, q[0].data(), qd[0].data(), qdd[0].data(), wrench[0].data(), tau[0].data())) {
           std::fprintf(stderr, "symdyn_puma560_generic_luh: robots/puma560.yaml unreadable\n");
           std::exit(1);
         }
       }},
      {"Pinocchio 4.1.0 rnea",
       [&] {
         for (size_t k = 0; k < kStates; ++k) {
           eq = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(q[k].data());
           eqd = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(qd[k].data());
           eqdd = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(qdd[k].data());
           const Eigen::VectorXd &t = pinocchio::rnea(model, data, eq, eqd, eqdd);
           for (int i = 0; i < kDof; ++i) tau[k][i] = t[i];
         }
       }},
      {"hand-written C++ recursion",
       [&] {
         for (size_t k = 0; k < kStates; ++k) tau[k] = hand(q[k], qd[k], qdd[k]);
       }},
  };

  // Agreement first: every code against the generated one, 1e-9 of the largest
  // torque. tau is filled with NaN before each code, so a code that writes
  // nothing, or writes NaN or infinity, fails.
  auto run_fresh = [&](size_t c) {
    for (Row &r : tau) r.fill(std::nan(""));
    codes[c].second();
  };
  run_fresh(0);
  const std::vector<Row> reference = tau;
  double largest = 0;
  bool finite = true;
  for (const Row &r : reference)
    for (double v : r) {
      finite = finite && std::isfinite(v);
      largest = std::max(largest, std::fabs(v));
    }
  if (!finite || !(largest > 0)) {
    std::fprintf(stderr, "the generated code gave a non-finite or all-zero torque\n");
    return 1;
  }
  std::printf("agreement with the generated code on %zu states (largest torque %.3g N m):\n", kStates, largest);
  bool agree = true;
  for (size_t c = 1; c < codes.size(); ++c) {
    run_fresh(c);
    double worst = 0;
    for (size_t k = 0; k < kStates; ++k)
      for (int i = 0; i < kDof; ++i) {
        const double e = std::fabs(tau[k][i] - reference[k][i]);
        worst = std::isnan(e) ? e : std::max(worst, e);  // NaN sticks
        if (std::isnan(worst)) break;
      }
    std::printf("  %s: largest difference %.2e N m (%.1e of the largest torque)\n", codes[c].first, worst, worst / largest);
    agree = agree && worst <= 1e-9 * largest;  // false for NaN
  }
  if (!agree) {
    std::fprintf(stderr, "the codes disagree by more than 1e-9 of the largest torque\n");
    return 1;
  }

  // Interleaved rounds: each round times one batch of every code, starting
  // with a different one each round; per-round ratios to the generated code.
  using Clock = std::chrono::steady_clock;
  const size_t n = codes.size();
  std::vector<std::vector<double>> ns(n), ratio(n);
  volatile double sink = 0;
  const int warm_up = rounds / 10;
  for (int round = 0; round < warm_up + rounds; ++round) {
    std::vector<double> t(n);
    for (size_t j = 0; j < n; ++j) {
      const size_t c = (j + round) % n;
      const auto start = Clock::now();
      codes[c].second();
      t[c] = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / kStates;
      sink = sink + sum(tau);  // consumed, outside the timing
    }
    if (round >= warm_up)
      for (size_t c = 0; c < n; ++c) {
        ns[c].push_back(t[c]);
        ratio[c].push_back(t[c] / t[0]);
      }
  }
  std::printf("\n%d rounds of %zu states, interleaved; medians\n\n", rounds, kStates);
  std::printf("| code | ns/call | time / generated (median of rounds) |\n| --- | --- | --- |\n");
  for (size_t c = 0; c < n; ++c) std::printf("| %s | %.1f | %.2fx |\n", codes[c].first, median(ns[c]), median(ratio[c]));
  return 0;
}
