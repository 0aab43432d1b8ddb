// Tests for tools/bench/plot.cpp: per-input plots carry their box and sorted-ratio data inline,
// per-group plots name the columns the summary CSV writer writes, and gnuplot draws them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_fixtures.h"
#include "report.h"

namespace pqh::bench {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// fake_experiment(): pqh's seconds 1, 2, 4 against qhull's 10, so the ratios are 10 and 5 on the
// two fc inputs and 2.5 on the nfc one.
TEST(GnuplotScript, PlotsBoxesOfEachMeasureAndSortedRatiosPerAlgorithm) {
  const std::string script = gnuplot_script(testing::fake_experiment());
  EXPECT_TRUE(contains(script, "set output 'fig3.png'")) << script;
  EXPECT_TRUE(contains(script, "set multiplot layout 2,3")) << script;
  EXPECT_TRUE(contains(script, "set xtics ('pqh' 1, 'qhull' 2)")) << script;
  EXPECT_TRUE(contains(script, "with boxplot lc rgb")) << script;
  EXPECT_TRUE(contains(script, "fs empty border notitle")) << script;  // the nfc boxes are open
  // pqh's fc seconds as box values at x = 1 - 0.18, and its fc ratios sorted: 5 before 10.
  EXPECT_TRUE(contains(script, "0.82 1\n0.82 2\nEOD")) << script;
  EXPECT_TRUE(contains(script, "0.25 5\n0.75 10\nEOD")) << script;
  EXPECT_TRUE(contains(script, "0.5 2.5\nEOD")) << script;
  EXPECT_TRUE(contains(script, "dt 1 lc rgb '#1a9a3a' title 'pqh'")) << script;  // fc: solid
  EXPECT_TRUE(contains(script, "dt 2 lc rgb '#1a9a3a' notitle")) << script;       // nfc: dashed, one key entry
  EXPECT_TRUE(contains(script, "open boxes and dashed lines: not (nfc)")) << script;
  EXPECT_FALSE(contains(script, "title 'qhull'")) << script;  // the peer has no ratio to itself
  EXPECT_FALSE(contains(script, "'index'")) << script;       // no lines over the input index
  EXPECT_TRUE(contains(script, "pngcairo")) << script;
}

TEST(GnuplotScript, NamesTheZerosALogScaleLeavesOut) {
  Experiment e = testing::fake_experiment();
  e.cases[2].runs[0].result.stats.hyperplanes_created = 0;  // as pqh-fast's hull-free runs
  const std::string script = gnuplot_script(e);
  EXPECT_TRUE(contains(script, "hyperplanes created per input; not on the log scale: 1 zero (pqh nfc)'")) << script;
}

TEST(GnuplotScript, DrawsOnlyTheClassesAndRatiosThatHaveData) {
  Experiment e = testing::fake_experiment();
  for (Case& c : e.cases) c.closure = "fc";
  e.cases[1].runs[1].result.status = Status::numerical_failure;  // qhull failed: no ratio there
  const std::string script = gnuplot_script(e);
  EXPECT_FALSE(contains(script, "nfc'")) << script;
  EXPECT_TRUE(contains(script, "set boxwidth 0.5")) << script;
  EXPECT_TRUE(contains(script, "0.25 2.5\n0.75 10\nEOD")) << script;
}

TEST(GnuplotScript, PlotsGroupMediansFromTheSummaryCsv) {
  Experiment e = testing::fake_experiment();
  e.name = "fig7";
  e.per_input = false;
  const std::string script = gnuplot_script(e);
  EXPECT_TRUE(contains(script, "'fig7_summary.csv'")) << script;
  EXPECT_TRUE(contains(script, "strcol('closure') eq 'fc'")) << script;
  EXPECT_TRUE(contains(script, "'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines"))
      << script;
  EXPECT_TRUE(contains(script, "set logscale x 2")) << script;
}

TEST(GnuplotScript, IsEmptyForExperimentsWithoutAFigure) {
  Experiment e = testing::fake_experiment();
  e.name = "table1";
  EXPECT_EQ(gnuplot_script(e), "");
}

TEST(DrawPlot, DrawsThePngOrSaysWhyNot) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pqh_bench_plot_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Experiment e = testing::fake_experiment();
  std::ofstream(dir / "fig3.csv") << [&] {
    std::ostringstream out;
    write_cases_csv(e, out);
    return out.str();
  }();
  std::ofstream(dir / "fig3.gp") << gnuplot_script(e);
  const std::string problem = draw_plot(dir.string(), "fig3");
  if (gnuplot_available()) {
    EXPECT_EQ(problem, "");
    EXPECT_GT(std::filesystem::file_size(dir / "fig3.png"), 1000u);
  } else {
    EXPECT_FALSE(problem.empty());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pqh::bench
