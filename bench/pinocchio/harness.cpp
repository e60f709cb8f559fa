// Times Pinocchio's algorithms on the benchmark states that spatial's criterion benchmarks use
// (target/bench/states/<robot>.txt, written by `cargo bench -p spatial --bench write_states`),
// and prints {"robot": {"algorithm": nanoseconds per call, ...}, ...} on stdout.
//
//   harness STATES_DIR [BATCHES [CALLS_PER_BATCH]]     (URDF paths are relative to the cwd)
//
// Each (robot, algorithm) runs BATCHES batches of CALLS_PER_BATCH calls, one state per call,
// cycling through the states; the figure is the median over the batches of the mean time per
// call: the statistic of criterion's median of per-sample means. scripts/bench-compare builds
// and runs it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

namespace pin = pinocchio;

// Keeps `value` (and every memory write before it) from being optimised away.
template <class T> inline void do_not_optimize(const T &value) { asm volatile("" : : "r,m"(value) : "memory"); }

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

int main(int argc, char **argv) {
  if (argc < 2) {
    std::cerr << "usage: harness STATES_DIR [BATCHES [CALLS_PER_BATCH]]\n";
    return 2;
  }
  const std::string dir = argv[1];
  const int batches = argc > 2 ? std::atoi(argv[2]) : 200;
  const int calls = argc > 3 ? std::atoi(argv[3]) : 1000;
  const char *robots[] = {"solo12", "hyq", "anymal_c", "talos", "vehicle"};

  std::printf("{");
  bool first_robot = true;
  for (const char *robot : robots) {
    const States s = read_states(dir + "/" + robot + ".txt");
    pin::Model model;
    pin::urdf::buildModel(s.urdf, pin::JointModelFreeFlyer(), model);
    if (model.nq != s.nq || model.nv != s.nv) {
      std::cerr << robot << ": Pinocchio has nq = " << model.nq << ", nv = " << model.nv << ", the states file "
                << s.nq << ", " << s.nv << "\n";
      return 1;
    }
    pin::Data data(model);
    const std::size_t n = s.q.size();

    // Each runs one algorithm on state k; the same work as the Rust side's benchmark of that name.
    using Algorithm = std::function<void(std::size_t)>;
    const std::vector<std::pair<const char *, Algorithm>> algorithms = {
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
        // Not compared: the other convention of crba and aba, to show that the one above is the faster.
        {"crba_world", [&](std::size_t k) {
           pin::crba(model, data, s.q[k], pin::Convention::WORLD);
           data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
           do_not_optimize(data.M(data.M.rows() - 1, 0));
         }},
        {"aba_local", [&](std::size_t k) {
           do_not_optimize(pin::aba(model, data, s.q[k], s.v[k], s.tau[k], pin::Convention::LOCAL)[0]);
         }},
    };

    std::printf("%s\n  \"%s\": {", first_robot ? "" : ",", robot);
    first_robot = false;
    bool first_algorithm = true;
    for (const auto &[name, algorithm] : algorithms) {
      std::size_t k = 0;
      auto batch = [&] {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < calls; ++i) {
          algorithm(k);
          k = k + 1 == n ? 0 : k + 1;
        }
        const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start;
        return elapsed.count() / calls;
      };
      for (int i = 0; i < std::max(1, batches / 10); ++i) batch();  // warm-up
      std::vector<double> means(batches);
      for (double &mean : means) mean = batch();
      std::nth_element(means.begin(), means.begin() + batches / 2, means.end());
      double median = means[batches / 2];
      if (batches % 2 == 0) median = (median + *std::max_element(means.begin(), means.begin() + batches / 2)) / 2;
      std::fprintf(stderr, "%-8s %-10s %10.1f ns\n", robot, name, median);
      std::printf("%s\"%s\": %.1f", first_algorithm ? "" : ", ", name, median);
      first_algorithm = false;
    }
    std::printf("}");
  }
  std::printf("\n}\n");
  return 0;
}
