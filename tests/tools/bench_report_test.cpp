// Tests for tools/bench/report.cpp: the CSV and JSON files say what they claim, and read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench_fixtures.h"
#include "report.h"

namespace pqh::bench {
namespace {

using Row = std::map<std::string, std::string>;

// RFC 4180 fields: quoted fields may hold commas and doubled quotes.
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<Row> parse_csv(const std::string& text, std::vector<std::string>* header_out = nullptr) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  if (header_out) *header_out = header;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split_csv_line(line);
    EXPECT_EQ(fields.size(), header.size()) << line;
    Row row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

std::string cases_csv(const Experiment& e) {
  std::ostringstream out;
  write_cases_csv(e, out);
  return out.str();
}

TEST(WriteCasesCsv, HasOneRowPerCaseWithEveryAlgorithmsColumns) {
  std::vector<std::string> header;
  const std::vector<Row> rows = parse_csv(cases_csv(testing::fake_experiment()), &header);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(header.front(), "index");
  EXPECT_EQ(rows[0].at("pqh_seconds"), "1");
  EXPECT_EQ(rows[2].at("pqh_seconds"), "4");
  EXPECT_EQ(rows[0].at("pqh_ratio_seconds"), "10");
  EXPECT_EQ(rows[2].at("pqh_ratio_seconds"), "2.5");
  EXPECT_EQ(rows[1].at("pqh_hyperplanes_created"), "200");
  EXPECT_EQ(rows[1].at("pqh_ratio_hyperplanes"), "5");
  EXPECT_EQ(rows[0].at("qhull_quality"), "0.25");
  EXPECT_EQ(rows[2].at("qhull_quality"), "-0.125");
  EXPECT_EQ(rows[0].count("qhull_ratio_seconds"), 0u);  // no ratio of the peer against itself
  EXPECT_EQ(rows[1].at("seed"), "1001");
  EXPECT_EQ(rows[2].at("closure"), "nfc");
  EXPECT_EQ(rows[0].at("oracle"), "1");
  EXPECT_EQ(rows[0].at("exact_quality"), "0.25");
  EXPECT_EQ(rows[1].at("exact_quality"), "");
  EXPECT_EQ(rows[0].at("pqh_status"), "ok");
}

TEST(WriteCasesCsv, LeavesTheMeasuresOfAFailedRunEmpty) {
  Experiment e = testing::fake_experiment();
  e.cases[1].runs[0].result.status = Status::numerical_failure;
  const std::vector<Row> rows = parse_csv(cases_csv(e));
  EXPECT_EQ(rows[1].at("pqh_status"), "numerical_failure");
  EXPECT_EQ(rows[1].at("pqh_quality"), "");
  EXPECT_EQ(rows[1].at("pqh_seconds"), "");
  EXPECT_EQ(rows[1].at("pqh_ratio_seconds"), "");
}

TEST(WriteCasesCsv, QuotesTextWithCommasAndWritesNumbersThatReadBack) {
  Experiment e = testing::fake_experiment();
  e.cases[0].group = "a, \"b\"";
  e.cases[0].runs[0].seconds = 0.1 + 0.2;  // 0.30000000000000004 needs all 17 digits
  const std::vector<Row> rows = parse_csv(cases_csv(e));
  EXPECT_EQ(rows[0].at("group"), "a, \"b\"");
  EXPECT_EQ(std::stod(rows[0].at("pqh_seconds")), 0.1 + 0.2);
}

TEST(WriteSummaryCsv, KeepsEachClassAndAlgorithmContiguous) {
  std::ostringstream out;
  write_summary_csv(testing::fake_experiment(), out);
  const std::vector<Row> rows = parse_csv(out.str());
  ASSERT_EQ(rows.size(), 6u);
  const std::vector<std::string> expected{"all pqh", "all qhull", "fc pqh", "fc qhull", "nfc pqh", "nfc qhull"};
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].at("closure") + " " + rows[i].at("algorithm"), expected[i]);
  EXPECT_EQ(rows[0].at("ratio_seconds_median"), "5");
  EXPECT_EQ(rows[0].at("ratio_seconds_min"), "2.5");
  EXPECT_EQ(rows[0].at("ratio_seconds_max"), "10");
  EXPECT_EQ(rows[0].at("cases"), "3");
  EXPECT_EQ(rows[1].at("ratio_seconds_median"), "");
  EXPECT_EQ(rows[2].at("ratio_seconds_median"), "7.5");
}

TEST(WriteThroughputCsv, HasRatesRatiosAndSpeedup) {
  Experiment e = testing::fake_experiment();
  Throughput t;
  t.label = "mix, 80/20";
  t.algorithm = Algorithm::pqh;
  t.threads = 2;
  t.evaluations = 1000;
  t.rate = spread({100.0, 200.0, 300.0});
  t.ratio = spread({4.0});
  t.speedup = 1.9;
  t.cores_used = 1.75;
  e.throughput.push_back(t);
  std::ostringstream out;
  write_throughput_csv(e, out);
  const std::vector<Row> rows = parse_csv(out.str());
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("label"), "mix, 80/20");
  EXPECT_EQ(rows[0].at("rate_median"), "200");
  EXPECT_EQ(rows[0].at("ratio_median"), "4");
  EXPECT_EQ(rows[0].at("speedup"), "1.9");
  EXPECT_EQ(rows[0].at("cores_used"), "1.75");
  EXPECT_EQ(rows[0].at("threads"), "2");
}

TEST(ToJson, ReadsBackWithEveryCaseRunAndSummary) {
  Experiment e = testing::fake_experiment();
  e.cases[2].seed = 18446744073709551557ULL;  // a 64-bit seed survives the round trip
  e.failures.push_back("fig3 #1 seed=1001: pqh: wrong");
  const nlohmann::json document = nlohmann::json::parse(to_json(e).dump());
  EXPECT_EQ(document.at("experiment"), "fig3");
  ASSERT_EQ(document.at("cases").size(), 3u);
  EXPECT_EQ(document["cases"][0]["runs"]["pqh"]["seconds"].get<double>(), 1.0);
  EXPECT_EQ(document["cases"][0]["runs"]["qhull"]["hyperplanes_created"].get<std::int64_t>(), 1000);
  EXPECT_EQ(document["cases"][0]["exact_quality"].get<double>(), 0.25);
  EXPECT_FALSE(document["cases"][1].contains("exact_quality"));
  EXPECT_EQ(document["cases"][2]["seed"].get<std::uint64_t>(), 18446744073709551557ULL);
  EXPECT_EQ(document["cases"][2]["closure"], "nfc");
  ASSERT_EQ(document.at("summaries").size(), 6u);
  EXPECT_EQ(document["summaries"][0]["ratio_seconds"]["median"].get<double>(), 5.0);
  EXPECT_EQ(document["failures"].size(), 1u);
  EXPECT_EQ(document["algorithms"], nlohmann::json::parse(R"(["pqh","qhull"])"));
}

TEST(ToJson, WritesNonFiniteNumbersAsNull) {
  Experiment e = testing::fake_experiment();
  e.cases[0].runs[0].seconds = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json document = nlohmann::json::parse(to_json(e).dump());
  EXPECT_TRUE(document["cases"][0]["runs"]["pqh"]["seconds"].is_null());
}

TEST(WriteOutputs, WritesEveryFileOfTheRun) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pqh_bench_report_test";
  std::filesystem::remove_all(dir);
  const std::vector<Experiment> experiments{testing::fake_experiment()};
  RunInfo info;
  info.command = "pqh bench --only fig3";
  write_outputs(experiments, info, dir.string());
  for (const char* name : {"fig3.csv", "fig3_summary.csv", "fig3.json", "fig3.gp", "summary.md", "run.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  std::ifstream run_file(dir / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  EXPECT_EQ(run.at("command"), "pqh bench --only fig3");
  EXPECT_EQ(run.at("experiments").size(), 1u);
  EXPECT_EQ(run["experiments"][0]["cases"].get<int>(), 3);
  std::ifstream json_file(dir / "fig3.json");
  EXPECT_EQ(nlohmann::json::parse(json_file).at("cases").size(), 3u);
  // Plots: drawn when gnuplot runs, and the reason is recorded when it does not.
  EXPECT_EQ(std::filesystem::exists(dir / "fig3.png"), info.gnuplot.empty()) << info.gnuplot;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pqh::bench
