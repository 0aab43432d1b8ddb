// Tests for tools/bench/meshes.cpp: the meshes experiment's cases, checks, per-object table and plot.
#include <gtest/gtest.h>

#include <sstream>

#include "bench.h"
#include "mesh.h"
#include "mesh_grasp.h"
#include "report.h"

namespace pqh::bench {
namespace {

Plan tiny_plan(std::uint64_t seed) {
  Plan plan;
  plan.seed = seed;
  plan.timing = Timing{0.0, 1};
  Sizes sizes;
  sizes.mesh_grasps = 3;
  sizes.mesh_edges = {8, 16};
  plan.sizes = sizes;
  return plan;
}

TEST(RunMeshes, GraspsEveryObjectForEveryKAndChecksEachAnswer) {
  const Experiment e = run_experiment("meshes", tiny_plan(1));
  EXPECT_TRUE(e.failures.empty()) << e.failures.front();
  const std::size_t objects = std::size(kMeshObjects);
  ASSERT_EQ(e.cases.size(), objects * 2 * 3);
  EXPECT_EQ(e.cases[0].group, std::string(kMeshObjects[0]) + " k=8");
  EXPECT_EQ(e.cases[3].group, std::string(kMeshObjects[0]) + " k=16");
  EXPECT_EQ(e.cases[0].seed, e.cases[3].seed) << "every k sees the same contacts";
  for (const Case& c : e.cases) {
    EXPECT_EQ(c.points, c.group.find("k=8") != std::string::npos ? 32 : 64);
    EXPECT_EQ(c.oracle_checked, c.points <= 32) << c.group;  // the oracle on sets of at most 32 points
  }
  const std::vector<MeshObjectRow> rows = mesh_object_rows(e);
  ASSERT_EQ(rows.size(), objects * 2);
  int force_closure = 0;
  for (const Case& c : e.cases) force_closure += c.closure == "fc" ? 1 : 0;
  int counted = 0;
  for (const MeshObjectRow& row : rows) {
    EXPECT_EQ(row.cases, 3);
    EXPECT_EQ(row.oracle_checked, row.edges == 8 ? 3 : 0);
    EXPECT_EQ(row.median_ratio_seconds.size(), std::size(kAlgorithms) - 1);
    counted += row.force_closure;
  }
  EXPECT_EQ(counted, force_closure);
}

TEST(RunMeshes, ACaseIsTheGraspItsRecipeNames) {
  const Experiment e = run_experiment("meshes", tiny_plan(4));
  ASSERT_FALSE(e.cases.empty());
  const Case& c = e.cases[1];
  EXPECT_EQ(c.recipe, "pqh grasp --mesh corpus/meshes/" + std::string(kMeshObjects[0]) +
                          " --contacts 4 --edges 8 --friction 0.5 --seed " + std::to_string(c.seed));
  const io::MeshFile file = io::read_mesh_file(std::string(PQH_SOURCE_DIR) + "/corpus/meshes/" + std::string(kMeshObjects[0]));
  ASSERT_TRUE(file.outcome.is_ok());
  io::MeshGraspOptions options;
  options.seed = c.seed;
  const WrenchResult wrenches = build_wrenches(io::sample_mesh_grasp(file.mesh, options).grasp);
  ASSERT_TRUE(wrenches.outcome.is_ok());
  // The exact quality the oracle found is the quality of these points: same points, same answer.
  const Result again = evaluate(wrenches.wrenches, Algorithm::pqh_fast, Options{});
  EXPECT_NEAR(again.quality, c.exact_quality, 1e-9 * c.scale);
  EXPECT_EQ(wrenches.wrenches.cwiseAbs().maxCoeff(), c.scale);
}

TEST(RunMeshes, IsDeterministicInTheSeed) {
  Plan plan = tiny_plan(2);
  plan.sizes->mesh_edges = {8};
  const Experiment a = run_experiment("meshes", plan);
  const Experiment b = run_experiment("meshes", plan);
  plan.seed = 3;
  const Experiment other = run_experiment("meshes", plan);
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    EXPECT_EQ(a.cases[i].seed, b.cases[i].seed);
    EXPECT_EQ(a.cases[i].exact_quality, b.cases[i].exact_quality);
  }
  EXPECT_NE(a.cases[0].seed, other.cases[0].seed);
}

TEST(RunMeshes, AMissingFolderIsAFailedCheckNamingThePath) {
  Plan plan = tiny_plan(1);
  plan.mesh_dir = "/nonexistent/meshes";
  const Experiment e = run_experiment("meshes", plan);
  EXPECT_TRUE(e.cases.empty());
  ASSERT_EQ(e.failures.size(), std::size(kMeshObjects));
  EXPECT_NE(e.failures[0].find("/nonexistent/meshes/" + std::string(kMeshObjects[0]) + ": cannot open file"),
            std::string::npos);
}

TEST(MeshObjects, TheCsvTableAndPlotCoverEveryObjectAndK) {
  Plan plan = tiny_plan(1);
  plan.sizes->mesh_grasps = 1;
  const Experiment e = run_experiment("meshes", plan);
  std::ostringstream csv;
  write_mesh_objects_csv(e, csv);
  std::istringstream lines(csv.str());
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("object,edges,cases,force_closure,force_closure_share,qhull_failures,", 0), 0u);
  EXPECT_NE(header.find("pqh-fast_median_ratio_seconds"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) ++rows;
  EXPECT_EQ(rows, static_cast<int>(std::size(kMeshObjects)) * 2);
  const std::string table = mesh_objects_markdown(e);
  for (const std::string_view object : kMeshObjects) EXPECT_NE(table.find(std::string(object)), std::string::npos);
  const std::string script = meshes_gnuplot_script(e);
  EXPECT_NE(script.find("'meshes_objects.csv' every 2::0 using 'force_closure_share':xtic(1)"), std::string::npos);
  EXPECT_NE(script.find("every 2::1 using 'qhull_failures'"), std::string::npos);
  EXPECT_NE(script.find("pqh-fast_median_ratio_seconds"), std::string::npos);
}

}  // namespace
}  // namespace pqh::bench
