// The sweep runner's MPI-free core: shares, seeds, serialisation, ordering and error collection.
// The process and MPI runners are tested by tests/io/sweep.cmake (they need their own processes).
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "proppant/io/sweep.hpp"

using namespace proppant;

TEST_CASE("sweep_share splits the cases round-robin, disjoint and complete, for every worker count",
          "[io][sweep]") {
  for (int workers = 1; workers <= 7; ++workers) {
    std::vector<std::size_t> all;
    for (int w = 0; w < workers; ++w) {
      const auto share = io::sweep_share(7, w, workers);
      CHECK(share.front() == static_cast<std::size_t>(w));
      all.insert(all.end(), share.begin(), share.end());
    }
    std::sort(all.begin(), all.end());
    CHECK(all == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6});
  }
  CHECK(io::sweep_share(7, 1, 3) == std::vector<std::size_t>{1, 4});
  CHECK_THROWS_WITH(io::sweep_share(7, 0, 0), Catch::Contains("workers = 0"));
  CHECK_THROWS_WITH(io::sweep_share(7, 3, 3), Catch::Contains("worker = 3; valid: [0, 2]"));
  CHECK_THROWS_WITH(io::sweep_share(2, 0, 3), Catch::Contains("3 workers (ranks or processes) for 2 cases"));
}

TEST_CASE("case seeds differ between cases and base seeds and do not depend on the worker", "[io][sweep]") {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t base : {0ull, 1ull, 7ull})
    for (std::size_t i = 0; i < 1000; ++i) seeds.insert(io::case_seed(base, i));
  CHECK(seeds.size() == 3000);
  CHECK(io::case_seed(7, 5) == io::case_seed(7, 5));
}

TEST_CASE("a case that throws or returns a row of the wrong width becomes an error with its message",
          "[io][sweep]") {
  const io::SweepSpec spec{{"a", "b"}, 3, 0};
  const io::SweepFunction fn = [](const io::SweepCase& c) -> io::SweepRows {
    if (c.index == 1) throw std::runtime_error("boom\nsecond line");
    if (c.index == 2) return {{1.0}};
    return {{0.3, 1.0 / 3.0}, {1e300, -0.0}};
  };
  const auto r0 = io::run_sweep_case(spec, fn, 0);
  CHECK(r0.ok);
  CHECK(r0.text == "0.3,0.3333333333333333\n1e+300,-0\n");
  const auto r1 = io::run_sweep_case(spec, fn, 1);
  CHECK_FALSE(r1.ok);
  CHECK(r1.text == "boom\nsecond line");
  const auto r2 = io::run_sweep_case(spec, fn, 2);
  CHECK_FALSE(r2.ok);
  CHECK(r2.text == "sweep: row 0 has 1 values for 2 columns");

  const auto report = io::run_sweep(spec, fn);
  CHECK(report.csv() == "a,b\n0.3,0.3333333333333333\n1e+300,-0\n");
  REQUIRE(report.errors().size() == 2);
  CHECK(report.errors()[0].index == 1);
  CHECK(report.errors()[1].index == 2);
  CHECK(report.exit_status() == 1);

  const auto path = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "io" / "sweep_unit.csv";
  std::ostringstream log;
  report.write(path, log);
  CHECK(log.str().find("case 1: boom") != std::string::npos);
  std::filesystem::path err = path;
  err += ".errors.txt";
  CHECK(std::filesystem::exists(err));
}

TEST_CASE("results survive serialisation and are gathered in case order whatever order they arrive in",
          "[io][sweep]") {
  const io::SweepSpec spec{{"x"}, 6, 0};
  std::vector<io::SweepResult> results;
  for (std::size_t i = 0; i < 6; ++i)
    results.push_back({i, i != 4, i != 4 ? std::to_string(i) + "\n" : std::string("bad\n 1 1 9\n")});
  const std::string want = "x\n0\n1\n2\n3\n5\n";
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(results.begin(), results.end(), rng);
    const auto back = io::deserialize_sweep_results(io::serialize_sweep_results(results));
    REQUIRE(back.size() == 6);
    const io::SweepReport report(spec, back);
    CHECK(report.csv() == want);
    REQUIRE(report.errors().size() == 1);
    CHECK(report.errors()[0].index == 4);
    CHECK(report.errors()[0].message == "bad\n 1 1 9\n");
  }
  CHECK_THROWS_AS(io::deserialize_sweep_results("3 1 10\nabc"), IoError);
  // A worker killed while writing: its complete records are kept, the torn one dropped.
  const auto kept = io::deserialize_sweep_results("2 1 2\n2\n3 1 10\nabc", true);
  REQUIRE(kept.size() == 1);
  CHECK(kept[0].index == 2);
  CHECK(io::deserialize_sweep_results("2 1 2\n2\n3 1", true).size() == 1);
}

TEST_CASE("a missing or duplicated case is never silently dropped", "[io][sweep]") {
  const io::SweepSpec spec{{"x"}, 3, 0};
  const io::SweepReport missing(spec, {{0, true, "0\n"}, {2, true, "2\n"}});
  REQUIRE(missing.errors().size() == 1);
  CHECK(missing.errors()[0].index == 1);
  CHECK(missing.exit_status() == 1);
  CHECK_THROWS_AS(io::SweepReport(spec, {{0, true, "0\n"}, {0, true, "0\n"}}), IoError);
  CHECK_THROWS_AS(io::SweepReport(spec, {{3, true, "3\n"}}), IoError);
}

TEST_CASE("run_sweep refuses an empty case list, no columns, and bad process counts", "[io][sweep]") {
  const io::SweepFunction fn = [](const io::SweepCase&) -> io::SweepRows { return {{1.0}}; };
  CHECK_THROWS_WITH(io::run_sweep({{"x"}, 0, 0}, fn), Catch::Contains("the case list is empty"));
  CHECK_THROWS_WITH(io::run_sweep({{}, 2, 0}, fn), Catch::Contains("columns is empty"));
  io::SweepOptions opt;
  opt.processes = 0;
  CHECK_THROWS_WITH(io::run_sweep({{"x"}, 2, 0}, fn, opt), Catch::Contains("processes = 0"));
  opt.processes = 2;
  CHECK_THROWS_WITH(io::run_sweep({{"x"}, 2, 0}, fn, opt), Catch::Contains("needs SweepOptions::argv"));
  opt.processes = 3;
  CHECK_THROWS_WITH(io::run_sweep({{"x"}, 2, 0}, fn, opt), Catch::Contains("3 workers"));
}
