// The checks every benchmark answer goes through: a fast wrong answer is not a result.
#include <cmath>
#include <cstdio>

#include "bench.h"

namespace pqh::bench {

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

namespace {

std::string name(const Run& run) { return std::string(to_string(run.algorithm)); }

// Compares one core answer with qhull's min facet offset; returns what is wrong, or "".
std::string against_qhull(double ours, bool ours_closure, double peer, double tolerance) {
  if (peer >= 0.0) {
    // Inside (or on the boundary): qhull's nearest facet offset is the quality itself.
    if (std::abs(ours - peer) > tolerance) {
      return "quality " + number_text(ours) + " vs qhull " + number_text(peer) + ": |difference| " +
             number_text(std::abs(ours - peer)) + " > tolerance " + number_text(tolerance);
    }
    return "";
  }
  // Outside: qhull gives the largest facet violation, and the Euclidean distance is at least that.
  if (ours > peer + tolerance) {
    return "quality " + number_text(ours) + " is above qhull's most negative facet offset " + number_text(peer) +
           " (+ tolerance " + number_text(tolerance) + "): the distance to the hull cannot be smaller";
  }
  if (peer < -tolerance && ours_closure) {
    return "force closure claimed, but qhull finds the origin outside by " + number_text(-peer);
  }
  return "";
}

}  // namespace

bool is_usable(Status status) { return status == Status::ok || status == Status::not_full_dimensional; }

void check_against_peer(Case& c, const Tolerance& tolerance) {
  const double t = tolerance.agreement_factor * c.scale;
  const Run* reference = nullptr;
  const Run* peer = nullptr;
  for (const Run& run : c.runs) {
    const Result& result = run.result;
    if (run.algorithm == kPeer) {
      peer = &run;
      continue;
    }
    if (!is_usable(result.status)) {
      c.failures.push_back(name(run) + ": status " + std::string(to_string(result.status)) + ": " +
                           result.message);
      continue;
    }
    if (!std::isfinite(result.quality)) {
      c.failures.push_back(name(run) + ": quality is not finite: " + number_text(result.quality));
      continue;
    }
    if (result.force_closure != (result.quality > 0.0)) {
      c.failures.push_back(name(run) + ": force_closure " + (result.force_closure ? "true" : "false") +
                           " contradicts quality " + number_text(result.quality));
    }
    if (reference == nullptr) {
      reference = &run;
      continue;
    }
    const double difference = std::abs(result.quality - reference->result.quality);
    if (difference > t) {
      c.failures.push_back(name(run) + ": quality " + number_text(result.quality) + " vs " + name(*reference) +
                           " " + number_text(reference->result.quality) + ": |difference| " + number_text(difference) +
                           " > tolerance " + number_text(t));
    } else if (std::abs(reference->result.quality) > t &&
               result.force_closure != reference->result.force_closure) {
      c.failures.push_back(name(run) + ": force_closure differs from " + name(*reference));
    }
  }
  if (peer == nullptr) return;
  if (!is_usable(peer->result.status)) {
    c.notes.push_back("qhull: " + std::string(to_string(peer->result.status)) + ": " + peer->result.message);
    return;
  }
  for (const Run& run : c.runs) {
    if (run.algorithm == kPeer || !is_usable(run.result.status)) continue;
    const std::string problem =
        against_qhull(run.result.quality, run.result.force_closure, peer->result.quality, t);
    if (problem.empty()) continue;
    // Once the oracle has ruled on the case (and ours passed it), a disagreement is qhull's.
    if (c.oracle_checked) {
      c.notes.push_back("qhull disagrees with " + name(run) + ", which the oracle confirmed: " + problem);
    } else {
      c.failures.push_back(name(run) + ": " + problem);
    }
  }
}

void check_against_oracle(Case& c, const Points& points, const oracle::ExactResult& exact,
                          const Tolerance& tolerance) {
  if (!is_usable(exact.status)) {
    c.failures.push_back("oracle: status " + std::string(to_string(exact.status)) + ": " + exact.message +
                         " (the case is unchecked)");
    return;
  }
  c.oracle_checked = true;
  c.exact_quality = exact.quality;
  c.exact_sign = exact.sign;
  oracle::VerifyOptions options;
  options.agreement_factor = tolerance.agreement_factor;
  const double t = tolerance.agreement_factor * c.scale;
  for (const Run& run : c.runs) {
    if (!is_usable(run.result.status)) continue;  // check_against_peer reports it
    if (run.algorithm == kPeer) {
      const std::string problem = against_qhull(exact.quality, exact.force_closure, run.result.quality, t);
      if (!problem.empty()) c.notes.push_back("qhull disagrees with the oracle: oracle " + problem);
      continue;
    }
    const oracle::Agreement agreement = oracle::compare(points, run.result, exact, options);
    for (const oracle::Finding& finding : agreement.findings) {
      c.failures.push_back(name(run) + " vs oracle: " + std::string(oracle::to_string(finding.failure)) + ": " +
                           finding.message);
    }
  }
}

std::string closure_of(const Case& c, const Tolerance& tolerance) {
  if (c.oracle_checked) return c.exact_sign > 0 ? "fc" : "nfc";
  const double t = tolerance.agreement_factor * c.scale;
  for (const Run& run : c.runs) {
    if (run.algorithm == kPeer && is_usable(run.result.status) && std::abs(run.result.quality) > t) {
      return run.result.quality > 0.0 ? "fc" : "nfc";
    }
  }
  for (const Run& run : c.runs) {
    if (run.algorithm != kPeer && is_usable(run.result.status)) return run.result.force_closure ? "fc" : "nfc";
  }
  return "nfc";
}

}  // namespace pqh::bench
