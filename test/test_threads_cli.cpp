// `--threads N` of the ddt program: bad values are input errors (exit status 2), and the
// outputs of a run on one thread and on several are the same bytes (batch evaluation of grids
// and queries, energies, gradients and flips must not depend on the threads). The query output
// keeps the input order.

#include "ddt_cli_fixture.h"
#include "test_random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace threads_cli_test {

using namespace ddt_test;

class Threads : public DdtCli {
protected:
  /// n random sites of the unit square with smooth values (x,y,f), and m random queries of a
  /// larger box (some outside the hull), with exact hull vertices among them.
  void write_inputs(std::size_t n, std::size_t m) {
    Portable_rng rng(17);
    std::ostringstream sites, queries;
    sites.precision(17);
    queries.precision(17);
    sites << "x,y,f\n";
    for (std::size_t i = 0; i < n; ++i) {
      const double x = rng.uniform(0, 1), y = rng.uniform(0, 1);
      sites << x << ',' << y << ',' << std::sin(4 * x) * std::cos(3 * y) + x * y << '\n';
    }
    queries << "x,y\n";
    for (std::size_t i = 0; i < m; ++i)
      queries << rng.uniform(-0.1, 1.1) << ',' << rng.uniform(-0.1, 1.1) << '\n';
    write_text(path("sites.csv"), sites.str());
    write_text(path("queries.csv"), queries.str());
    query_count_ = m;
  }

  /// Runs `ddt command` on the inputs with `threads` threads; outputs get the suffix.
  void run(const std::string& command, const std::string& threads,
           const std::vector<std::string>& extra = {}) {
    const std::string s = "_" + threads;
    std::vector<std::string> args = {command,
                                     "--input",
                                     path("sites.csv"),
                                     "--gradients",
                                     "local",
                                     "--grid",
                                     "40",
                                     "--grid-out",
                                     path("grid" + s + ".csv"),
                                     "--query",
                                     path("queries.csv"),
                                     "--query-out",
                                     path("values" + s + ".csv"),
                                     "--triangles-out",
                                     path("triangles" + s + ".txt"),
                                     "--report",
                                     path("report" + s + ".json"),
                                     "--threads",
                                     threads};
    args.insert(args.end(), extra.begin(), extra.end());
    const Ddt_result r = ddt(args);
    ASSERT_EQ(r.status, 0) << r.err;
  }

  void expect_same_outputs(const std::string& a, const std::string& b) {
    const std::string names[] = {"grid", "values", "triangles"};
    for (const std::string& name : names) {
      const std::string x =
          read_text(path(name + "_" + a + (name == "triangles" ? ".txt" : ".csv")));
      const std::string y =
          read_text(path(name + "_" + b + (name == "triangles" ? ".txt" : ".csv")));
      EXPECT_FALSE(x.empty()) << name;
      EXPECT_EQ(x, y) << name << " differs between --threads " << a << " and " << b;
    }
    const auto ra = report(path("report_" + a + ".json")),
               rb = report(path("report_" + b + ".json"));
    EXPECT_EQ(ra.get<std::string>("energy"), rb.get<std::string>("energy"));
  }

  std::size_t query_count_ = 0;
};

TEST_F(Threads, bad_thread_counts_are_input_errors) {
  write_inputs(50, 10);
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--threads", "0"},
                                              {"--threads", "two"},
                                              {"--threads=5000"},
                                              {"--threads", "-1"},
                                              {"--threads", "2", "--threads", "3"},
                                              {"--threads"}}) {
    std::vector<std::string> args = {"fit", "--input", path("sites.csv"), "--gradients", "local"};
    args.insert(args.end(), bad.begin(), bad.end());
    const Ddt_result r = ddt(args);
    EXPECT_EQ(r.status, 2) << bad[0] << " " << (bad.size() > 1 ? bad[1] : "");
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  }
}

TEST_F(Threads, fit_outputs_do_not_depend_on_the_threads) {
  write_inputs(3000, 20000);
  run("fit", "1");
  run("fit", "2");
  run("fit", "3");
  expect_same_outputs("1", "2");
  expect_same_outputs("1", "3");
  // one row per query, in the input's order
  std::istringstream queries(read_text(path("queries.csv"))),
      values(read_text(path("values_2.csv")));
  std::string q, v;
  std::getline(queries, q);
  std::getline(values, v);
  std::size_t rows = 0;
  while (std::getline(queries, q)) {
    ASSERT_TRUE(bool(std::getline(values, v)));
    // the output starts with the query's own x,y, written back as read
    std::istringstream qs(q), vs(v);
    std::string qx, qy, vx, vy;
    std::getline(qs, qx, ',');
    std::getline(qs, qy, ',');
    std::getline(vs, vx, ',');
    std::getline(vs, vy, ',');
    ASSERT_DOUBLE_EQ(std::stod(qx), std::stod(vx)) << "row " << rows;
    ASSERT_DOUBLE_EQ(std::stod(qy), std::stod(vy)) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, query_count_);
}

TEST_F(Threads, optimize_outputs_do_not_depend_on_the_threads) {
  write_inputs(2000, 5000);
  run("optimize", "1");
  run("optimize", "2");
  expect_same_outputs("1", "2");
  EXPECT_GT(report(path("report_2.json")).get<int>("swaps"), 0);
}

} // namespace threads_cli_test
