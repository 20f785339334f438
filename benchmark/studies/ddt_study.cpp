// ddt_study: the C++ side of the studies of benchmark/run_studies.py (which runs the peers, writes
// the tables and draws the figures). Each mode reads CSV files written by the driver and writes
// CSV or JSON; see the usage text.
#include "study_common.h"

#include <exception>
#include <iostream>

namespace {

const char* const usage =
    "usage: ddt_study MODE [options]   (driven by benchmark/run_studies.py)\n"
    "  accuracy    --nodes N.csv (x,y,f,fx,fy) --queries Q.csv (x,y) --rows-out R.csv\n"
    "              --values-out V.csv [--faces-out PREFIX] [--only ROW]\n"
    "              every configuration of the Renka-Brown harness: its values at the queries\n"
    "  robustness  --input C.csv (x,y,f,fx,fy) --kernel simple_cartesian|epick|epeck\n"
    "              --max-swaps N --out R.json\n"
    "              Delaunay triangulation, energy flips and evaluation with one kernel: what\n"
    "              failed, what was invalid, what was not finite\n"
    "  performance --nodes N.csv (x,y,f) --queries-random Q1.csv --queries-sorted Q2.csv\n"
    "              --out R.json [--sibson-max N] [--repeats K]\n"
    "              construction times and query throughput\n"
    "Exit status 2 on bad input, with a message naming the problem.\n";

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + std::min(argc, 2), argv + argc);
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "accuracy")
      return ddt_study::run_accuracy(args);
    if (mode == "robustness")
      return ddt_study::run_robustness(args);
    if (mode == "performance")
      return ddt_study::run_performance(args);
    std::cerr << (mode.empty() || mode == "--help" ? "" : "unknown mode '" + mode + "'\n")
              << usage;
    return mode == "--help" ? 0 : 2;
  } catch (const ddt::Input_error& e) {
    std::cerr << "ddt_study " << mode << ": " << e.what() << '\n';
    return 2;
  }
}
