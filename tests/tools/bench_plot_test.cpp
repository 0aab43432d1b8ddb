// Tests for tools/bench/plot.cpp: the gnuplot scripts name the columns the CSV writers write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_fixtures.h"
#include "report.h"

namespace pqh::bench {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(GnuplotScript, PlotsEachInputsMeasuresAndRatiosInTheCaseCsv) {
  const std::string script = gnuplot_script(testing::fake_experiment());
  EXPECT_TRUE(contains(script, "set output 'fig3.png'")) << script;
  EXPECT_TRUE(contains(script, "set multiplot layout 2,3")) << script;
  for (const char* column : {"'index':'pqh_points_added'", "'index':'qhull_hyperplanes_created'",
                             "'index':'pqh_seconds'", "'index':'pqh_ratio_seconds'", "'index':'pqh_ratio_hyperplanes'"}) {
    EXPECT_TRUE(contains(script, column)) << column << '\n' << script;
  }
  EXPECT_FALSE(contains(script, "qhull_ratio")) << script;
  EXPECT_TRUE(contains(script, "pngcairo")) << script;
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
