// Tests for tools/bench/markdown.cpp: the tables, the commands and the targets as measured.
#include <gtest/gtest.h>

#include "bench_fixtures.h"
#include "report.h"

namespace pqh::bench {
namespace {

RunInfo info_for_tests() {
  RunInfo info;
  info.seed = 3;
  info.sets = 10;
  info.threads = 2;
  return info;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ExperimentCommand, RerunsOneExperimentWithTheRunsSeedAndSizes) {
  const Experiment e = testing::fake_experiment();
  RunInfo info = info_for_tests();
  EXPECT_EQ(experiment_command(e, info), "pqh bench --only fig3 --seed 3 --sets 10");
  info.quick = true;
  EXPECT_EQ(experiment_command(e, info), "pqh bench --only fig3 --seed 3 --sets 10 --quick");
}

TEST(MarkdownSection, ShowsTheCommandTheTableAndTheMedianRatio) {
  const std::string section = markdown_section(testing::fake_experiment(), info_for_tests());
  EXPECT_TRUE(contains(section, "## fig3: fake, with a comma")) << section;
  EXPECT_TRUE(contains(section, "`pqh bench --only fig3 --seed 3 --sets 10`: 3 inputs")) << section;
  EXPECT_TRUE(contains(section, "the exact oracle checked 1; no failed check")) << section;
  // all / pqh: median 5x, IQR 3.75x-7.5x, range 2.5x-10x; 2 s median time.
  EXPECT_TRUE(contains(section, "| n=10000 | all | 3 | pqh | 2 s [1 s, 4 s] | 20 | 200 | **5x** (3.75x-7.5x) [2.5x, 10x] | 5x |"))
      << section;
  EXPECT_TRUE(contains(section, "| n=10000 | all | 3 | qhull | 10 s [10 s, 10 s] | 100 | 1000 | (peer) | |")) << section;
}

// The fake runs carry no certificate; marking one certified moves its count, and the peer is not counted.
TEST(MarkdownSection, CountsCertifiedAnswersPerAlgorithm) {
  Experiment e = testing::fake_experiment();
  EXPECT_EQ(certified_text(e), "pqh 0/3");
  e.cases[1].runs[0].result.certified = true;
  ASSERT_EQ(e.cases[1].runs[0].algorithm, Algorithm::pqh);
  EXPECT_EQ(certified_text(e), "pqh 1/3");
  EXPECT_TRUE(contains(markdown_section(e, info_for_tests()), "Certified (the proved bracket within 1e-9 s): pqh 1/3."));
}

TEST(MarkdownSection, ListsWrongAnswersLoudly) {
  Experiment e = testing::fake_experiment();
  e.failures.push_back("fig3 #1 seed=1001: pqh: quality 0.2 vs qhull 0.25");
  const std::string section = markdown_section(e, info_for_tests());
  EXPECT_TRUE(contains(section, "1 FAILED CHECKS")) << section;
  EXPECT_TRUE(contains(section, "- fig3 #1 seed=1001: pqh: quality 0.2 vs qhull 0.25")) << section;
}

// An experiment whose only summary gives `algorithm` the ratio `ratio` in (group, closure).
Experiment with_ratio(const std::string& name, const std::string& group, const std::string& closure,
                      Algorithm algorithm, double ratio) {
  Experiment e;
  e.name = name;
  e.algorithms = {algorithm, Algorithm::qhull};
  Summary s;
  s.group = group;
  s.closure = closure;
  s.algorithm = algorithm;
  s.ratio_seconds = spread({ratio});
  e.summaries.push_back(s);
  return e;
}

TEST(TargetLines, SayMetOrNotMetWithTheMeasuredValue) {
  const std::vector<Experiment> experiments{
      with_ratio("fig3", "n=10000", "all", Algorithm::pqh_heap, 150.0),
      with_ratio("fig6", "k=32", "fc", Algorithm::pqh_heap, 1250.0),
  };
  const std::vector<std::string> lines = target_lines(experiments);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_TRUE(contains(lines[0], ": 150x (target >= 200x): NOT met")) << lines[0];
  EXPECT_TRUE(contains(lines[1], "not measured")) << lines[1];
  EXPECT_TRUE(contains(lines[2], ": 1.25e+03x (target >= 1e+03x): met")) << lines[2];
  EXPECT_TRUE(contains(lines[3], "not measured")) << lines[3];
  EXPECT_TRUE(contains(lines[4], "not measured")) << lines[4];
}

TEST(TargetLines, TurnTheQuickhullRatioIntoATimeFactor) {
  // qhull / quickhull = 0.5 means quickhull takes 2x qhull's time: over the 1x budget.
  const std::vector<Experiment> experiments{with_ratio("fig3", "n=10000", "all", Algorithm::quickhull, 0.5)};
  EXPECT_TRUE(contains(target_lines(experiments)[3], ": 2x (target <= 1x): NOT met")) << target_lines(experiments)[3];
}

TEST(SummaryMarkdown, HasTheRunSettingsTargetsAndVerdict) {
  RunInfo info = info_for_tests();
  info.command = "pqh bench --quick";
  info.machine = "2 x Test CPU";
  info.qhull_version = "2020.2.r";
  const std::string text = summary_markdown({testing::fake_experiment()}, info);
  EXPECT_TRUE(contains(text, "- command: `pqh bench --quick`")) << text;
  EXPECT_TRUE(contains(text, "- machine: 2 x Test CPU")) << text;
  EXPECT_TRUE(contains(text, "- qhull 2020.2.r")) << text;
  EXPECT_TRUE(contains(text, "## Targets")) << text;
  EXPECT_TRUE(contains(text, "every answer checked, none wrong")) << text;
  EXPECT_TRUE(contains(text, "![fig3](fig3.png)")) << text;
}

}  // namespace
}  // namespace pqh::bench
