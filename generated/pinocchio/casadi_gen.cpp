// Pinocchio's CasADi code generation of the PUMA 560, as a user of Pinocchio
// would write it: the model of puma560_model.hpp (built from
// robots/puma560.yaml's values through the C ABI) cast to casadi::SX, then
// Pinocchio's rnea (without and with the tool wrench), forwardKinematics plus
// updateFramePlacement (the tool pose), computeFrameJacobian, getFrameVelocity
// and getFrameClassicalAcceleration (the tool point, LOCAL_WORLD_ALIGNED: world
// axes, as symdyn's jacobian, tip_velocity and jdot_qdot) and crba (LOCAL
// convention, Pinocchio's default) evaluated on symbols, each made a casadi::Function and written as C
// by casadi::CodeGenerator. Prints the operation counts of each Function, read
// from its instruction list, beside symdyn's counts of the same computation.
// Built and run by run.sh beside this.
//
// Usage: casadi_gen DIR ID_COUNTS PREFIX...
//   writes, for each PREFIX, DIR/PREFIX_puma560.c and .h with the functions
//   PREFIX_rnea (q, v, a -> tau), PREFIX_rnea_fext (q, v, a, wrench -> tau),
//   PREFIX_fk (q -> the tool frame's rotation column by column, then the tool
//   point: 12 values), PREFIX_jacobian (q -> J, 6 x 6: linear rows over
//   angular), PREFIX_tip_velocity (q, v -> 6), PREFIX_jdot_qdot (q, v -> the
//   classical acceleration at a = 0: 6) and PREFIX_crba (q -> M, 6 x 6, both
//   triangles), built
//   with CasADi's default options, and DIR/PREFIX_cse_puma560.c and .h with
//   PREFIX_cse_rnea etc., the same Functions built with the option "cse"
//   (common subexpression elimination). ID_COUNTS is symdyn's count of
//   inverse_dynamics without wrench, "mul/add/neg/trig", from `symdyn table`
//   (counted there but never emitted, so the C ABI has no constant for it).

#include <pinocchio/autodiff/casadi.hpp>  // before any other Pinocchio header

#include "puma560_model.hpp"

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using SX = casadi::SX;
using ADModel = pinocchio::ModelTpl<SX>;
using ADData = pinocchio::DataTpl<SX>;
using Vec6 = Eigen::Matrix<SX, puma560::kDof, 1>;

// Eigen's column of the symbols of x (n x 1).
Vec6 column(const SX &x) {
  Vec6 v;
  for (int i = 0; i < puma560::kDof; ++i) v[i] = x(i);
  return v;
}

template <typename Derived>
SX to_sx(const Eigen::MatrixBase<Derived> &m) {
  SX out = SX::zeros(m.rows(), m.cols());
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) out(r, c) = m(r, c);
  return out;
}

// Operations of one SXFunction from its instruction list. x*x (OP_SQ) counts
// as a multiplication and 2*x (OP_TWICE) as an addition (x + x), and each is
// also shown on its own; sin and cos are counted as the instructions are,
// and trig is the number of distinct arguments whose sine or cosine is taken
// (symdyn's trig: the angles). Constants, inputs, outputs and assignments are
// not operations; any other operation is listed by name.
struct Counts {
  long mul = 0, sq = 0, add = 0, twice = 0, neg = 0, div = 0, sqrt = 0, sin = 0, cos = 0, trig = 0, instructions = 0;
  std::map<std::string, long> other;
};

Counts count(const casadi::Function &f) {
  Counts c;
  c.instructions = f.n_instructions();
  std::map<casadi_int, casadi_int> writer;  // work location -> instruction that last wrote it
  std::set<casadi_int> angles;              // instructions whose value goes into sin or cos
  for (casadi_int k = 0; k < f.n_instructions(); ++k) {
    const casadi_int op = f.instruction_id(k);
    const std::vector<casadi_int> in = f.instruction_input(k), out = f.instruction_output(k);
    switch (op) {
      case casadi::OP_MUL: ++c.mul; break;
      case casadi::OP_SQ: ++c.mul, ++c.sq; break;
      case casadi::OP_ADD: case casadi::OP_SUB: ++c.add; break;
      case casadi::OP_TWICE: ++c.add, ++c.twice; break;
      case casadi::OP_NEG: ++c.neg; break;
      case casadi::OP_DIV: ++c.div; break;
      case casadi::OP_SQRT: ++c.sqrt; break;
      case casadi::OP_SIN: case casadi::OP_COS:
        ++(op == casadi::OP_SIN ? c.sin : c.cos);
        angles.insert(writer.count(in.at(0)) ? writer[in.at(0)] : -1 - in.at(0));
        break;
      case casadi::OP_CONST: case casadi::OP_INPUT: case casadi::OP_OUTPUT: case casadi::OP_ASSIGN: break;
      default: ++c.other[casadi::casadi_math<double>::name(op)];
    }
    if (op != casadi::OP_OUTPUT && !out.empty()) writer[out[0]] = k;
  }
  c.trig = static_cast<long>(angles.size());
  return c;
}

struct Symdyn {
  long mul, add, neg, div, sqrt, trig;
};

Symdyn symdyn_counts(int which) {
  size_t v[6];
  if (symdyn_puma560_op_counts(which, v)) {
    std::fprintf(stderr, "symdyn_puma560_op_counts(%d) failed\n", which);
    std::exit(1);
  }
  return {long(v[0]), long(v[1]), long(v[2]), long(v[3]), long(v[4]), long(v[5])};
}

void print_row(const char *what, const Counts &c, const Symdyn &s) {
  std::string other;
  for (const auto &[name, n] : c.other) other += (other.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  std::printf("| %s | %ld | %ld (%ld) | %ld (%ld) | %ld | %ld | %ld / %ld | %ld | %ld | %s | %ld | %ld | %ld | %ld | %ld | %ld |\n",
              what, c.instructions, c.mul, c.sq, c.add, c.twice, c.neg, c.div, c.sin, c.cos, c.trig, c.sqrt,
              other.empty() ? "-" : other.c_str(), s.mul, s.add, s.neg, s.div, s.sqrt, s.trig);
}

}  // namespace

int main(int argc, char **argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: casadi_gen DIR ID_COUNTS(mul/add/neg/trig) PREFIX...\n");
    return 2;
  }
  const std::string dir = argv[1];
  Symdyn id_without_wrench{0, 0, 0, 0, 0, 0};
  if (std::sscanf(argv[2], "%ld/%ld/%ld/%ld", &id_without_wrench.mul, &id_without_wrench.add, &id_without_wrench.neg,
                  &id_without_wrench.trig) != 4) {
    std::fprintf(stderr, "ID_COUNTS: mul/add/neg/trig, not '%s'\n", argv[2]);
    return 2;
  }
  puma560::Links links;
  if (!puma560::load_links(links)) return 1;
  const pinocchio::Model model = puma560::model(links);
  const ADModel ad_model = model.cast<SX>();
  ADData data(ad_model);
  const pinocchio::FrameIndex tool = ad_model.getFrameId("tool");
  const pinocchio::JointIndex last = ad_model.frames[tool].parentJoint;

  const SX q = SX::sym("q", puma560::kDof), v = SX::sym("v", puma560::kDof), a = SX::sym("a", puma560::kDof),
           w = SX::sym("wrench", 6);
  const Vec6 eq = column(q), ev = column(v), ea = column(a), ew = column(w);

  // Each output is taken from data as soon as it is computed: the next
  // algorithm overwrites data.
  const SX tau = to_sx(pinocchio::rnea(ad_model, data, eq, ev, ea));

  pinocchio::forwardKinematics(ad_model, data, eq);
  std::vector<pinocchio::ForceTpl<SX>> fext(ad_model.njoints, pinocchio::ForceTpl<SX>::Zero());
  fext[last] = puma560::tool_force<SX>(data.oMi[last].rotation(), ad_model.frames[tool].placement.translation(), ew);
  const SX tau_fext = to_sx(pinocchio::rnea(ad_model, data, eq, ev, ea, fext));

  pinocchio::forwardKinematics(ad_model, data, eq);
  const pinocchio::SE3Tpl<SX> &pose = pinocchio::updateFramePlacement(ad_model, data, tool);
  const SX fk = SX::vertcat({SX::reshape(to_sx(pose.rotation()), 9, 1), to_sx(pose.translation())});

  Eigen::Matrix<SX, 6, puma560::kDof> jac = Eigen::Matrix<SX, 6, puma560::kDof>::Zero();
  pinocchio::computeFrameJacobian(ad_model, data, eq, tool, pinocchio::LOCAL_WORLD_ALIGNED, jac);
  const SX jacobian = to_sx(jac);

  pinocchio::forwardKinematics(ad_model, data, eq, ev);
  const SX velocity = to_sx(pinocchio::getFrameVelocity(ad_model, data, tool, pinocchio::LOCAL_WORLD_ALIGNED).toVector());

  pinocchio::forwardKinematics(ad_model, data, eq, ev, Vec6::Zero().eval());
  const SX jdot_qdot =
      to_sx(pinocchio::getFrameClassicalAcceleration(ad_model, data, tool, pinocchio::LOCAL_WORLD_ALIGNED).toVector());

  pinocchio::crba(ad_model, data, eq, pinocchio::Convention::LOCAL);
  Eigen::Matrix<SX, puma560::kDof, puma560::kDof> m = data.M;
  for (int r = 1; r < puma560::kDof; ++r)  // crba fills the upper triangle
    for (int c = 0; c < r; ++c) m(r, c) = m(c, r);
  const SX mass = to_sx(m);

  std::printf("CasADi %s, Pinocchio %d.%d.%d\n", casadi::CasadiMeta::version(), PINOCCHIO_MAJOR_VERSION,
              PINOCCHIO_MINOR_VERSION, PINOCCHIO_PATCH_VERSION);
  for (const bool cse : {false, true}) {
    casadi::Dict opts;
    if (cse) opts["cse"] = true;
    for (int p = 3; p < argc; ++p) {
      const std::string prefix = argv[p] + std::string(cse ? "_cse" : "");
      const std::vector<casadi::Function> functions = {
          casadi::Function(prefix + "_rnea", {q, v, a}, {tau}, {"q", "v", "a"}, {"tau"}, opts),
          casadi::Function(prefix + "_rnea_fext", {q, v, a, w}, {tau_fext}, {"q", "v", "a", "wrench"}, {"tau"}, opts),
          casadi::Function(prefix + "_fk", {q}, {fk}, {"q"}, {"pose"}, opts),
          casadi::Function(prefix + "_crba", {q}, {mass}, {"q"}, {"M"}, opts),
          casadi::Function(prefix + "_jacobian", {q}, {jacobian}, {"q"}, {"J"}, opts),
          casadi::Function(prefix + "_tip_velocity", {q, v}, {velocity}, {"q", "v"}, {"velocity"}, opts),
          casadi::Function(prefix + "_jdot_qdot", {q, v}, {jdot_qdot}, {"q", "v"}, {"jdot_qdot"}, opts),
      };
      if (p == 3) {
        // The counts do not depend on the names: once per set of options.
        // symdyn's: 0 = forward_kinematics, 1 = inverse_dynamics (with its
        // wrench), 2 = mass_matrix, 3 = jacobian, 4 = tip_velocity, 5 =
        // jdot_qdot.
        std::printf("\nOperations of CasADi's Functions (%s), from their instruction lists, beside symdyn's (add:\n"
                    "additions and subtractions; trig: the angles whose sine or cosine is taken):\n\n",
                    cse ? "option cse" : "default options");
        std::printf("| CasADi Function / symdyn function | CasADi instructions | mul (of which x*x) | add (of which 2x) | neg | div | sin / cos | trig | sqrt | other | symdyn mul | add | neg | div | sqrt | trig |\n");
        std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
        print_row("rnea without wrench / inverse_dynamics_without_wrench", count(functions[0]), id_without_wrench);
        print_row("rnea with fext from the tool wrench / inverse_dynamics", count(functions[1]), symdyn_counts(1));
        print_row("forwardKinematics + updateFramePlacement / forward_kinematics", count(functions[2]), symdyn_counts(0));
        print_row("crba (LOCAL), lower triangle copied / mass_matrix", count(functions[3]), symdyn_counts(2));
        print_row("computeFrameJacobian (LOCAL_WORLD_ALIGNED) / jacobian", count(functions[4]), symdyn_counts(3));
        print_row("forwardKinematics (q, v) + getFrameVelocity / tip_velocity", count(functions[5]), symdyn_counts(4));
        print_row("forwardKinematics (q, v, 0) + getFrameClassicalAcceleration / jdot_qdot", count(functions[6]),
                  symdyn_counts(5));
      }
      casadi::CodeGenerator gen(prefix + "_puma560.c", casadi::Dict{{"with_header", true}});
      for (const casadi::Function &f : functions) gen.add(f);
      const std::string file = gen.generate(dir + "/");
      std::fprintf(stderr, "casadi_gen: wrote %s\n", file.c_str());
    }
  }
  return 0;
}
