// Peer for examples/bench/sfdopt_bench_nsga2.c: pagmo2's nsga2 on the same
// problems (pagmo's built-in zdt and dtlz classes) with the same settings
// (population 100, 250 generations, cr 0.9, eta_c 20, m 1/n, eta_m 20,
// seeds 1..11). The hypervolume is pagmo's own (pagmo::hypervolume, exact
// for 2 and 3 objectives) of the final population's points inside the
// reference box 1.1^m, divided by the exact front value of
// tests/fixtures/moo_problems.h. Prints JSON.
//   g++ -O2 nsga2_pagmo.cpp -I/usr/include/eigen3 -lpagmo -ltbb -lboost_serialization -pthread
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/dtlz.hpp>
#include <pagmo/problems/zdt.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include "../../tests/fixtures/moo_problems.h"

static pagmo::problem make(int k) {
  switch (k) {
    case 0: return pagmo::problem{pagmo::zdt(1, 30)};
    case 1: return pagmo::problem{pagmo::zdt(2, 30)};
    case 2: return pagmo::problem{pagmo::zdt(3, 30)};
    case 3: return pagmo::problem{pagmo::zdt(4, 10)};
    case 4: return pagmo::problem{pagmo::zdt(6, 10)};
    default: return pagmo::problem{pagmo::dtlz(2, 12, 3)};
  }
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv) {
  int seeds = argc > 1 ? std::atoi(argv[1]) : 11, gens = argc > 2 ? std::atoi(argv[2]) : 250;
  std::printf("{\"library\": \"pagmo %d.%d.%d nsga2\", \"population\": 100, \"generations\": %d, "
              "\"pc\": 0.9, \"eta_c\": 20, \"pm\": \"1/n\", \"eta_m\": 20, \"seeds\": %d, "
              "\"hv\": \"pagmo::hypervolume of the final population inside ref 1.1\",\n"
              " \"problems\": [",
              PAGMO_VERSION_MAJOR, PAGMO_VERSION_MINOR, PAGMO_VERSION_PATCH, gens, seeds);
  for (int k = 0; k < MOO_N_BENCH; ++k) {
    const moo_problem *mp = &moo_problems[k];
    std::vector<double> ratio, sec;
    for (int s = 1; s <= seeds; ++s) {
      pagmo::problem prob = make(k);
      pagmo::population pop{prob, 100, (unsigned)s};
      pagmo::algorithm algo{pagmo::nsga2((unsigned)gens, 0.9, 20., 1.0 / (double)mp->n_vars, 20.,
                                         (unsigned)s)};
      auto t0 = std::chrono::steady_clock::now();
      pop = algo.evolve(pop);
      sec.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::vector<pagmo::vector_double> inside;
      for (const auto &f : pop.get_f()) {
        bool in = true;
        for (double v : f) in = in && v < 1.1;
        if (in) inside.push_back(f);
      }
      double hv = 0;
      if (!inside.empty()) {
        pagmo::hypervolume h(inside, true);
        hv = h.compute(pagmo::vector_double(mp->n_objs, 1.1));
      }
      ratio.push_back(hv / mp->front_hv());
    }
    std::printf("%s\n  {\"name\": \"%s\", \"n_vars\": %zu, \"hv_exact\": %.10f, \"hv_ratio\": [",
                k ? "," : "", mp->name, mp->n_vars, mp->front_hv());
    for (size_t s = 0; s < ratio.size(); ++s) std::printf("%s%.5f", s ? ", " : "", ratio[s]);
    std::printf("],\n   \"median\": %.5f, \"worst\": %.5f, \"seconds_per_run_median\": %.5f}",
                median(ratio), *std::min_element(ratio.begin(), ratio.end()), median(sec));
  }
  std::printf("\n]}\n");
  return 0;
}
