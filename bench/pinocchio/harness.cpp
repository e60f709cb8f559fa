// A timing server for Pinocchio's algorithms, on the benchmark states that spatial's benches use
// (STATES_DIR/<robot>.txt, written by `cargo bench -p spatial --bench write_states`). Its twin on
// our side is spatial/benches/interleaved.rs; bench/compare.py drives both, interleaved.
//
//   harness STATES_DIR                  (URDF paths are relative to the cwd: the repository root)
//
// It loads every robot once, prints `ready <algorithm> ...`, then answers each line of stdin:
//
//   time <robot> <algorithm> <calls>  ->  the mean ns per call over <calls> calls, one state per
//                                         call, cycling through the states from the first, after
//                                         a warm-up of calls / 10 calls
//
// and `error <why>` to a bad line. It exits at the end of stdin. The clock is the thread's CPU
// time, which stops while the scheduler gives our core to other work.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal-derivatives.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

namespace pin = pinocchio;

// Keeps `value` (and every memory write before it) from being optimised away.
template <class T> inline void do_not_optimize(const T &value) { asm volatile("" : : "r,m"(value) : "memory"); }

// The calling thread's CPU time in ns: unlike the wall clock, it does not count the time that
// other processes on this shared machine hold our core.
static double thread_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

struct States {
  std::string urdf;
  int nq = 0, nv = 0;
  std::vector<Eigen::VectorXd> q, v, a, tau;
};

static States read_states(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  States s;
  std::size_t count = 0;
  if (!(in >> s.urdf >> s.nq >> s.nv >> count)) throw std::runtime_error("bad header in " + path);
  auto vector = [&](int n) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i)
      if (!(in >> x[i])) throw std::runtime_error("too few numbers in " + path);
    return x;
  };
  for (std::size_t k = 0; k < count; ++k) {
    s.q.push_back(vector(s.nq));
    s.v.push_back(vector(s.nv));
    s.a.push_back(vector(s.nv));
    s.tau.push_back(vector(s.nv));
  }
  return s;
}

// One robot: its model, data and states, and each algorithm as a call on state k.
struct Robot {
  States s;
  pin::Model model;
  pin::Data data;
  Eigen::MatrixXd dh_dq, dhdot_dq, dhdot_dv, dhdot_da;  // centroidal_derivatives' outputs, 6 x nv
  std::map<std::string, std::function<void(std::size_t)>> algorithms;

  explicit Robot(const std::string &path) : s(read_states(path)) {
    pin::urdf::buildModel(s.urdf, pin::JointModelFreeFlyer(), model);
    if (model.nq != s.nq || model.nv != s.nv) {
      std::ostringstream why;
      why << path << ": Pinocchio has nq = " << model.nq << ", nv = " << model.nv << ", the states file " << s.nq
          << ", " << s.nv;
      throw std::runtime_error(why.str());
    }
    data = pin::Data(model);
    for (auto *m : {&dh_dq, &dhdot_dq, &dhdot_dv, &dhdot_da}) m->setZero(6, model.nv);
    // The same work as the Rust side's algorithm of that name (spatial/benches/states/mod.rs).
    algorithms = {
        {"fk", [&](std::size_t k) {
           pin::forwardKinematics(model, data, s.q[k], s.v[k], s.a[k]);
           do_not_optimize(data.a.back().linear()[0]);
         }},
        {"rnea", [&](std::size_t k) { do_not_optimize(pin::rnea(model, data, s.q[k], s.v[k], s.a[k])[0]); }},
        // LOCAL is the faster convention here (crba_world below).
        {"crba", [&](std::size_t k) {
           pin::crba(model, data, s.q[k], pin::Convention::LOCAL);
           // Pinocchio fills the upper triangle only; spatial returns the full symmetric M.
           data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
           do_not_optimize(data.M(data.M.rows() - 1, 0));
         }},
        // Pinocchio's two conventions give the same ddq; WORLD is the faster here (aba_local below).
        {"aba", [&](std::size_t k) {
           do_not_optimize(pin::aba(model, data, s.q[k], s.v[k], s.tau[k], pin::Convention::WORLD)[0]);
         }},
        {"ccrba", [&](std::size_t k) {
           pin::ccrba(model, data, s.q[k], s.v[k]);
           do_not_optimize(data.hg.linear()[0]);
         }},
        {"jacobians", [&](std::size_t k) { do_not_optimize(pin::computeJointJacobians(model, data, s.q[k])(0, 0)); }},
        // The whole dAg matrix (with Ag and hg), as spatial::dccrba.
        {"dccrba", [&](std::size_t k) {
           pin::dccrba(model, data, s.q[k], s.v[k]);
           do_not_optimize(data.dAg(0, 0));
         }},
        // dtau_dq, dtau_dv and M (upper triangle) into data.
        {"rnea_derivatives", [&](std::size_t k) {
           pin::computeRNEADerivatives(model, data, s.q[k], s.v[k], s.a[k]);
           do_not_optimize(data.dtau_dq(0, 0));
         }},
        // ddq_dq, ddq_dv and Minv (full) into data, from q, v and tau in one call: the faster of
        // Pinocchio's two forms here (aba_derivatives_after_aba below).
        {"aba_derivatives", [&](std::size_t k) {
           pin::computeABADerivatives(model, data, s.q[k], s.v[k], s.tau[k]);
           do_not_optimize(data.ddq_dq(0, 0));
         }},
        {"centroidal_derivatives", [&](std::size_t k) {
           pin::computeCentroidalDynamicsDerivatives(model, data, s.q[k], s.v[k], s.a[k], dh_dq, dhdot_dq, dhdot_dv,
                                                     dhdot_da);
           do_not_optimize(dhdot_dq(0, 0));
         }},
        // Not compared: Pinocchio's other forms of crba, aba and aba_derivatives, to show that the
        // ones above are the faster (time them by hand, bench/README.md).
        {"crba_world", [&](std::size_t k) {
           pin::crba(model, data, s.q[k], pin::Convention::WORLD);
           data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
           do_not_optimize(data.M(data.M.rows() - 1, 0));
         }},
        {"aba_local", [&](std::size_t k) {
           do_not_optimize(pin::aba(model, data, s.q[k], s.v[k], s.tau[k], pin::Convention::LOCAL)[0]);
         }},
        // aba in the WORLD convention, then the derivatives from what it left in data.
        {"aba_derivatives_after_aba", [&](std::size_t k) {
           pin::aba(model, data, s.q[k], s.v[k], s.tau[k], pin::Convention::WORLD);
           pin::computeABADerivatives(model, data);
           do_not_optimize(data.ddq_dq(0, 0));
         }},
    };
  }

  // The mean CPU ns per call over `calls` calls, after a warm-up of calls / 10.
  double time(const std::function<void(std::size_t)> &algorithm, long calls) const {
    const std::size_t n = s.q.size();
    std::size_t k = 0;
    auto run = [&](long count) {
      for (long i = 0; i < count; ++i) {
        algorithm(k);
        k = k + 1 == n ? 0 : k + 1;
      }
    };
    run(std::max(1L, calls / 10));
    k = 0;
    const double start = thread_ns();
    run(calls);
    return (thread_ns() - start) / calls;
  }
};

int main(int argc, char **argv) {
  if (argc != 2) {
    std::cerr << "usage: harness STATES_DIR, then `time <robot> <algorithm> <calls>` lines on stdin\n";
    return 2;
  }
  std::map<std::string, std::unique_ptr<Robot>> robots;
  try {
    for (const char *name : {"solo12", "hyq", "anymal_c", "talos", "vehicle"})
      robots[name] = std::make_unique<Robot>(std::string(argv[1]) + "/" + name + ".txt");
  } catch (const std::exception &e) {
    std::cerr << "harness: " << e.what() << "\n";
    return 1;
  }

  std::cout << "ready";
  for (const auto &entry : robots.begin()->second->algorithms) std::cout << " " << entry.first;
  std::cout << std::endl;
  for (std::string line; std::getline(std::cin, line);) {
    std::istringstream words(line);
    std::string command, robot, algorithm;
    long calls = 0;
    if (!(words >> command >> robot >> algorithm >> calls) || command != "time" || calls <= 0) {
      std::cout << "error: expected `time <robot> <algorithm> <calls>`, got `" << line << "`" << std::endl;
    } else if (!robots.count(robot)) {
      std::cout << "error: no robot " << robot << std::endl;
    } else if (!robots[robot]->algorithms.count(algorithm)) {
      std::cout << "error: no algorithm " << algorithm << std::endl;
    } else {
      const Robot &r = *robots[robot];
      std::printf("%.3f\n", r.time(r.algorithms.at(algorithm), calls));
      std::fflush(stdout);
    }
  }
  return 0;
}
