// Per group, closure class and algorithm: the spreads the tables and plots show.
#include <algorithm>
#include <limits>
#include "bench.h"

namespace pqh::bench {
namespace {

const Run* find_run(const Case& c, Algorithm algorithm) {
  for (const Run& run : c.runs) {
    if (run.algorithm == algorithm) return &run;
  }
  return nullptr;
}

// The paper's three effort measures (Fig. 3).
enum Measure { kSeconds, kPointsAdded, kHyperplanes, kMeasures };

double measure_of(const Run* run, int measure) {
  if (run == nullptr || !is_usable(run->result.status)) return std::numeric_limits<double>::quiet_NaN();
  switch (measure) {
    case kSeconds: return run->seconds;
    case kPointsAdded: return static_cast<double>(run->result.stats.points_added);
    default: return static_cast<double>(run->result.stats.hyperplanes_created);
  }
}

Summary summarize_one(const std::vector<const Case*>& cases, Algorithm algorithm) {
  Summary summary;
  summary.algorithm = algorithm;
  summary.cases = static_cast<int>(cases.size());
  std::vector<double> ours[kMeasures];
  std::vector<double> peer[kMeasures];
  for (const Case* c : cases) {
    const Run* run = find_run(*c, algorithm);
    const Run* reference = find_run(*c, kPeer);
    for (int measure = 0; measure < kMeasures; ++measure) {
      ours[measure].push_back(measure_of(run, measure));
      peer[measure].push_back(measure_of(reference, measure));
    }
  }
  summary.seconds = spread(ours[kSeconds]);
  summary.points_added = spread(ours[kPointsAdded]);
  summary.hyperplanes_created = spread(ours[kHyperplanes]);
  if (algorithm != kPeer) {
    summary.ratio_seconds = spread(ratios(peer[kSeconds], ours[kSeconds]));
    summary.ratio_points_added = spread(ratios(peer[kPointsAdded], ours[kPointsAdded]));
    summary.ratio_hyperplanes = spread(ratios(peer[kHyperplanes], ours[kHyperplanes]));
  }
  return summary;
}

}  // namespace

std::vector<Summary> summarize(const std::vector<Case>& cases, std::span<const Algorithm> algorithms,
                               bool split_by_closure) {
  std::vector<std::string> groups;
  for (const Case& c : cases) {
    if (std::find(groups.begin(), groups.end(), c.group) == groups.end()) groups.push_back(c.group);
  }
  std::vector<Summary> summaries;
  for (const std::string& group : groups) {
    for (const char* closure : {"all", "fc", "nfc"}) {
      if (!split_by_closure && std::string_view(closure) != "all") continue;
      std::vector<const Case*> members;
      double value = 0.0;
      for (const Case& c : cases) {
        if (c.group != group) continue;
        if (std::string_view(closure) != "all" && c.closure != closure) continue;
        members.push_back(&c);
        value = c.group_value;
      }
      if (members.empty()) continue;
      for (const Algorithm algorithm : algorithms) {
        Summary summary = summarize_one(members, algorithm);
        summary.group = group;
        summary.group_value = value;
        summary.closure = closure;
        summaries.push_back(std::move(summary));
      }
    }
  }
  return summaries;
}

}  // namespace pqh::bench
