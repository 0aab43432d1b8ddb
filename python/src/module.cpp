// pqh._pqh: the extension behind the Python package `pqh` (python/pqh/__init__.py). It takes arrays
// the package has already checked and converted (C-ordered float64, one point a row), runs the core,
// the oracle or the batch pool with the GIL released, and hands back pqh::Result as a Python object
// whose attributes are `pqh quality`'s JSON keys.
//
// A point set arrives as an (n, d) C-ordered array, whose memory is exactly the core's d x n
// column-major Points, so it is copied once and never transposed element by element.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "batch.h"
#include "pqh/cone_bracket.h"
#include "pqh/objects.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"
#include "pqh/wrench.h"

namespace py = pybind11;

namespace pqh::python {
namespace {

using FloatArray = py::array_t<double, py::array::c_style>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style>;

Algorithm algorithm_named(const py::object& name) {
  if (name.is_none()) return Algorithm::pqh_fast;  // DESIGN.md's default: the fastest certified algorithm
  if (!py::isinstance<py::str>(name)) throw py::value_error("algorithm: expected a name such as 'pqh-fast'");
  const auto text = name.cast<std::string>();
  Algorithm algorithm{};
  if (!parse_algorithm(text, algorithm)) {
    throw py::value_error("unknown algorithm '" + text + "' (quickhull, pqh, pqh-heap, pqh-fast or qhull)");
  }
  return algorithm;
}

// True for an array the package's converter would hand over unchanged.
bool is_ready(const py::handle& object) {
  if (!py::isinstance<FloatArray>(object)) return false;
  const auto array = py::reinterpret_borrow<py::array>(object);
  return array.ndim() == 2 && (array.flags() & py::array::c_style) != 0;
}

// An (n, d) C-ordered float64 array as the core's d x n Points.
Points to_points(const py::array& array) {
  const auto n = static_cast<Eigen::Index>(array.shape(0));
  const auto d = static_cast<Eigen::Index>(array.shape(1));
  Points points(d, n);
  if (n * d > 0) std::memcpy(points.data(), array.data(), sizeof(double) * static_cast<std::size_t>(n * d));
  return points;
}

// d x n Points as an (n, d) array (rows are points again).
FloatArray to_rows(const Points& points) {
  FloatArray rows({static_cast<py::ssize_t>(points.cols()), static_cast<py::ssize_t>(points.rows())});
  if (points.size() > 0) std::memcpy(rows.mutable_data(), points.data(), sizeof(double) * static_cast<std::size_t>(points.size()));
  return rows;
}

template <class Integer>
IndexArray index_array(const std::vector<Integer>& values) {
  IndexArray array(static_cast<py::ssize_t>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) array.mutable_at(static_cast<py::ssize_t>(i)) = values[i];
  return array;
}

py::array_t<double> float_array(const double* data, std::size_t size) {
  py::array_t<double> array(static_cast<py::ssize_t>(size));
  if (size > 0) std::memcpy(array.mutable_data(), data, sizeof(double) * size);
  return array;
}

void require_valid(const Points& points, const std::string& prefix = {}) {
  const Outcome outcome = validate_points(points);
  if (!outcome.is_ok()) throw py::value_error(prefix + outcome.message);
}

Status status_named(const std::string& name) {
  for (const Status status : {Status::ok, Status::invalid_input, Status::not_full_dimensional,
                              Status::iteration_limit, Status::numerical_failure}) {
    if (to_string(status) == name) return status;
  }
  throw py::value_error("unknown status '" + name + "'");
}

// ---- Result: attributes, dict, repr, pickle -----------------------------------------------------

std::string result_repr(const Result& result) {
  std::ostringstream text;
  text.precision(6);
  text << "pqh.Result(quality=" << result.quality << ", force_closure=" << (result.force_closure ? "True" : "False")
       << ", status='" << to_string(result.status) << "', algorithm='" << to_string(result.algorithm)
       << "', certified=" << (result.certified ? "True" : "False") << ", error_bound=" << result.error_bound
       << ", dimension=" << result.dimension << ", points=" << result.points << ")";
  return text.str();
}

// What `pqh quality` prints for one input (tools/pqh/cmd_quality.cpp), as plain Python values.
py::dict result_dict(const Result& result) {
  py::dict json;
  json["quality"] = result.quality;
  json["force_closure"] = result.force_closure;
  json["status"] = std::string(to_string(result.status));
  json["algorithm"] = std::string(to_string(result.algorithm));
  json["dimension"] = result.dimension;
  json["points"] = result.points;
  json["points_added"] = result.stats.points_added;
  json["hyperplanes_created"] = result.stats.hyperplanes_created;
  json["distance_tests"] = result.stats.distance_tests;
  json["iterations"] = result.stats.iterations;
  json["terminated_early"] = result.stats.terminated_early;
  json["error_bound"] = result.error_bound;
  json["certified"] = result.certified;
  json["lower_bound"] = result.lower_bound;
  json["upper_bound"] = result.upper_bound;
  json["nearest_facet"] = py::cast(result.nearest_facet);
  json["definition4_distance"] = result.definition4_distance;
  json["seconds"] = result.stats.seconds;
  if (result.status != Status::ok) json["message"] = result.message;
  if (!result.witness_indices.empty()) {
    json["witness_indices"] = py::cast(result.witness_indices);
    json["witness_weights"] = py::cast(result.witness_weights);
  }
  if (!result.skipped_points.empty()) json["skipped_points"] = py::cast(result.skipped_points);
  if (!result.coned_dents.empty()) json["coned_dents"] = py::cast(result.coned_dents);
  if (!std::isnan(result.threshold)) {
    json["threshold"] = result.threshold;
    json["above"] = result.above.has_value() ? py::object(py::bool_(*result.above)) : py::object(py::none());
  }
  if (!result.stopped_by.empty()) json["stopped_by"] = result.stopped_by;
  return json;
}

// Pickle state: every field a Result attribute exposes, in a fixed order (the hull is not kept).
constexpr int kStateVersion = 3;

py::tuple result_state(const Result& r) {
  const std::vector<double> normal(r.nearest_normal.data(), r.nearest_normal.data() + r.nearest_normal.size());
  return py::make_tuple(kStateVersion, std::string(to_string(r.status)), r.message,
                        std::string(to_string(r.algorithm)), r.dimension, r.points, r.quality, r.force_closure,
                        r.certified, r.lower_bound, r.upper_bound, r.error_bound, r.nearest_facet, normal,
                        r.nearest_offset, r.witness_indices, r.witness_weights, r.definition4_distance,
                        py::make_tuple(r.stats.points_added, r.stats.hyperplanes_created, r.stats.distance_tests,
                                       r.stats.iterations, r.stats.terminated_early, r.stats.seconds),
                        r.skipped_points, r.threshold, r.above.has_value() ? (*r.above ? 1 : 0) : -1, r.stopped_by,
                        r.coned_dents);
}

Result result_from_state(const py::tuple& state) {
  if (state.size() != 24 || state[0].cast<int>() != kStateVersion) throw py::value_error("pqh.Result: unknown pickle state");
  Result r;
  r.status = status_named(state[1].cast<std::string>());
  r.message = state[2].cast<std::string>();
  if (!parse_algorithm(state[3].cast<std::string>(), r.algorithm)) throw py::value_error("pqh.Result: unknown algorithm");
  r.dimension = state[4].cast<int>();
  r.points = state[5].cast<std::int64_t>();
  r.quality = state[6].cast<double>();
  r.force_closure = state[7].cast<bool>();
  r.certified = state[8].cast<bool>();
  r.lower_bound = state[9].cast<double>();
  r.upper_bound = state[10].cast<double>();
  r.error_bound = state[11].cast<double>();
  r.nearest_facet = state[12].cast<std::vector<std::int32_t>>();
  const auto normal = state[13].cast<std::vector<double>>();
  r.nearest_normal = Eigen::Map<const Eigen::VectorXd>(normal.data(), static_cast<Eigen::Index>(normal.size()));
  r.nearest_offset = state[14].cast<double>();
  r.witness_indices = state[15].cast<std::vector<std::int32_t>>();
  r.witness_weights = state[16].cast<std::vector<double>>();
  r.definition4_distance = state[17].cast<double>();
  const auto stats = state[18].cast<py::tuple>();
  r.stats.points_added = stats[0].cast<std::int64_t>();
  r.stats.hyperplanes_created = stats[1].cast<std::int64_t>();
  r.stats.distance_tests = stats[2].cast<std::int64_t>();
  r.stats.iterations = stats[3].cast<std::int64_t>();
  r.stats.terminated_early = stats[4].cast<bool>();
  r.stats.seconds = stats[5].cast<double>();
  r.skipped_points = state[19].cast<std::vector<std::int32_t>>();
  r.threshold = state[20].cast<double>();
  if (const int above = state[21].cast<int>(); above >= 0) r.above = above == 1;
  r.stopped_by = state[22].cast<std::string>();
  r.coned_dents = state[23].cast<std::vector<std::int32_t>>();
  return r;
}

void bind_result(py::module_& module) {
  py::class_<Result>(module, "Result",
                     "The quality of a point set: the attributes are the JSON keys of `pqh quality`.")
      .def_property_readonly("quality", [](const Result& r) { return r.quality; },
                             "Signed Ferrari-Canny quality (DESIGN.md's sign convention)")
      .def_property_readonly("force_closure", [](const Result& r) { return r.force_closure; })
      .def_property_readonly("status", [](const Result& r) { return std::string(to_string(r.status)); })
      .def_property_readonly("message", [](const Result& r) { return r.message; })
      .def_property_readonly("algorithm", [](const Result& r) { return std::string(to_string(r.algorithm)); })
      .def_property_readonly("dimension", [](const Result& r) { return r.dimension; })
      .def_property_readonly("points", [](const Result& r) { return r.points; })
      .def_property_readonly("points_added", [](const Result& r) { return r.stats.points_added; })
      .def_property_readonly("hyperplanes_created", [](const Result& r) { return r.stats.hyperplanes_created; })
      .def_property_readonly("distance_tests", [](const Result& r) { return r.stats.distance_tests; })
      .def_property_readonly("iterations", [](const Result& r) { return r.stats.iterations; })
      .def_property_readonly("terminated_early", [](const Result& r) { return r.stats.terminated_early; })
      .def_property_readonly("error_bound", [](const Result& r) { return r.error_bound; },
                             "A bound on |quality - exact quality|")
      .def_property_readonly("certified", [](const Result& r) { return r.certified; })
      .def_property_readonly("lower_bound", [](const Result& r) { return r.lower_bound; })
      .def_property_readonly("upper_bound", [](const Result& r) { return r.upper_bound; })
      .def_property_readonly("nearest_facet", [](const Result& r) { return index_array(r.nearest_facet); },
                             "Row indices of the facet nearest the origin")
      .def_property_readonly("nearest_normal", [](const Result& r) {
        return float_array(r.nearest_normal.data(), static_cast<std::size_t>(r.nearest_normal.size()));
      })
      .def_property_readonly("nearest_offset", [](const Result& r) { return r.nearest_offset; })
      .def_property_readonly("witness_indices", [](const Result& r) { return index_array(r.witness_indices); },
                             "Outside or flat: rows of the min-norm point's support")
      .def_property_readonly("witness_weights", [](const Result& r) {
        return float_array(r.witness_weights.data(), r.witness_weights.size());
      })
      .def_property_readonly("definition4_distance", [](const Result& r) { return r.definition4_distance; })
      .def_property_readonly("seconds", [](const Result& r) { return r.stats.seconds; })
      .def_property_readonly("skipped_points", [](const Result& r) { return index_array(r.skipped_points); })
      .def_property_readonly("coned_dents", [](const Result& r) { return index_array(r.coned_dents); })
      .def_property_readonly("threshold", [](const Result& r) { return r.threshold; },
                             "The threshold asked (NaN: none)")
      .def_property_readonly("above", [](const Result& r) -> py::object {
        if (!r.above.has_value()) return py::none();
        return py::bool_(*r.above);
      }, "Is Q > threshold? True/False when proved, None when undecided or no threshold was asked")
      .def_property_readonly("stopped_by", [](const Result& r) -> py::object {
        if (r.stopped_by.empty()) return py::none();
        return py::str(r.stopped_by);
      }, "\"threshold\" or \"max_expansions\" when the run stopped early, else None")
      .def("to_dict", &result_dict, "The JSON object `pqh quality` prints, as plain Python values")
      .def("__repr__", &result_repr)
      .def(py::pickle([](const Result& r) { return result_state(r); },
                      [](const py::tuple& state) { return result_from_state(state); }));
}

// ---- quality, batch -----------------------------------------------------------------------------

// Options::threshold and max_expansions from Python values already checked by pqh/__init__.py
// (None: not asked).
Options query_options(Algorithm algorithm, const py::object& threshold, const py::object& max_expansions) {
  Options options;
  if (!threshold.is_none()) options.threshold = threshold.cast<double>();
  if (!max_expansions.is_none()) options.max_expansions = max_expansions.cast<std::int64_t>();
  if (algorithm == Algorithm::qhull && (!threshold.is_none() || !max_expansions.is_none())) {
    throw py::value_error("threshold and max_expansions need a core algorithm; qhull computes the whole hull");
  }
  return options;
}

Result quality_of(const py::array& rows, const py::object& algorithm_name, const py::object& threshold,
                  const py::object& max_expansions) {
  const Algorithm algorithm = algorithm_named(algorithm_name);
  const Options options = query_options(algorithm, threshold, max_expansions);
  const Points points = to_points(rows);
  require_valid(points);
  py::gil_scoped_release release;
  return bench::evaluate(points, algorithm, options);
}

int thread_count(int threads) {
  if (threads < 0) throw py::value_error("threads: must be >= 0 (0: one per core)");
  if (threads == 0) return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return threads;
}

// Sets from a list (each item ready, or converted by `convert`) or one (m, n, d) array.
std::vector<Points> points_of(const py::object& sets, const py::function& convert) {
  std::vector<Points> result;
  if (py::isinstance<py::array>(sets)) {
    const auto stack = py::reinterpret_borrow<py::array>(sets);  // (m, n, d), C-ordered float64
    const py::ssize_t m = stack.shape(0);
    const auto n = static_cast<Eigen::Index>(stack.shape(1));
    const auto d = static_cast<Eigen::Index>(stack.shape(2));
    result.reserve(static_cast<std::size_t>(m));
    const auto* data = static_cast<const double*>(stack.data());
    for (py::ssize_t i = 0; i < m; ++i) {
      Points points(d, n);
      if (n * d > 0) std::memcpy(points.data(), data + i * n * d, sizeof(double) * static_cast<std::size_t>(n * d));
      result.push_back(std::move(points));
    }
  } else {
    const auto list = py::reinterpret_borrow<py::list>(sets);
    result.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const py::handle item = list[i];
      if (is_ready(item)) {
        result.push_back(to_points(py::reinterpret_borrow<py::array>(item)));
      } else {
        result.push_back(to_points(convert(item, "set " + std::to_string(i)).cast<py::array>()));
      }
    }
  }
  for (std::size_t i = 0; i < result.size(); ++i) require_valid(result[i], "set " + std::to_string(i) + ": ");
  return result;
}

py::list quality_batch(const py::object& sets, const py::object& algorithm_name, int threads,
                       const py::function& convert, const py::object& threshold) {
  const Algorithm algorithm = algorithm_named(algorithm_name);
  const Options options = query_options(algorithm, threshold, py::none());
  const int workers = thread_count(threads);
  const std::vector<Points> points = points_of(sets, convert);
  std::vector<Result> results;
  {
    py::gil_scoped_release release;
    results = bench::evaluate_batch(points, algorithm, options, workers);
  }
  py::list list(results.size());
  for (std::size_t i = 0; i < results.size(); ++i) list[i] = py::cast(std::move(results[i]));
  return list;
}

// The C++ batch alone on the same sets: wall seconds of `repeats` calls of evaluate_batch(), for
// comparing quality_batch()'s throughput with it (python/bench/bench_batch.py).
std::vector<double> time_cpp_batch(const py::object& sets, const py::object& algorithm_name, int threads,
                                   int repeats, const py::function& convert) {
  const Algorithm algorithm = algorithm_named(algorithm_name);
  const int workers = thread_count(threads);
  const std::vector<Points> points = points_of(sets, convert);
  std::vector<double> seconds;
  py::gil_scoped_release release;
  for (int round = 0; round < repeats; ++round) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Result> results = bench::evaluate_batch(points, algorithm, Options{}, workers);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return seconds;
}

// ---- exact, check -------------------------------------------------------------------------------

py::dict exact_dict(const oracle::ExactResult& exact) {
  py::dict json;
  json["quality"] = exact.quality;
  json["sign"] = exact.sign;
  json["squared_distance"] = exact.squared_distance;
  json["force_closure"] = exact.force_closure;
  json["status"] = std::string(to_string(exact.status));
  json["message"] = exact.message;
  json["dimension"] = exact.dimension;
  json["points"] = exact.points;
  json["affine_dimension"] = exact.affine_dimension;
  json["nearest_facet"] = index_array(exact.nearest_facet);
  json["support"] = index_array(exact.support);
  json["support_weights"] = float_array(exact.support_weights.data(), exact.support_weights.size());
  json["hull_facets"] = exact.hull_facets;
  json["seconds"] = exact.seconds.total;
  return json;
}

py::dict exact_of(const py::array& rows) {
  const Points points = to_points(rows);
  require_valid(points);
  oracle::ExactResult exact;
  {
    py::gil_scoped_release release;
    exact = oracle::exact_quality(points);
  }
  if (exact.status == Status::invalid_input) throw py::value_error(exact.message);
  return exact_dict(exact);
}

py::list findings_list(const std::vector<oracle::Finding>& findings) {
  py::list list;
  for (const oracle::Finding& finding : findings) {
    list.append(py::make_tuple(std::string(to_string(finding.failure)), finding.message));
  }
  return list;
}

// `pqh check` for one set (tools/pqh/cmd_check.cpp): the core, the oracle, verify() and compare().
py::dict check_of(const py::array& rows, const py::object& algorithm_name) {
  const Algorithm algorithm = algorithm_named(algorithm_name);
  const Points points = to_points(rows);
  require_valid(points);
  Result core;
  oracle::ExactResult exact;
  oracle::Verdict verdict;
  oracle::Agreement agreement;
  {
    py::gil_scoped_release release;
    core = bench::evaluate(points, algorithm);
    exact = oracle::exact_quality(points);
    verdict = oracle::verify(points, core);
    agreement = oracle::compare(points, core, exact);
  }
  py::dict json;
  json["agree"] = verdict.ok && agreement.agree;
  json["core"] = py::cast(std::move(core));
  json["exact"] = exact_dict(exact);
  py::dict verify;
  verify["ok"] = verdict.ok;
  verify["certificate"] = verdict.certificate;
  verify["lower_bound"] = verdict.lower_bound;
  verify["upper_bound"] = verdict.upper_bound;
  verify["tolerance"] = verdict.tolerance;
  verify["findings"] = findings_list(verdict.findings);
  json["verify"] = verify;
  py::dict compare;
  compare["agree"] = agreement.agree;
  compare["error"] = agreement.error;
  compare["scale"] = agreement.scale;
  compare["tolerance"] = agreement.tolerance;
  compare["findings"] = findings_list(agreement.findings);
  json["compare"] = compare;
  return json;
}

// ---- grasps -------------------------------------------------------------------------------------

WrenchSet wrench_set_named(const std::string& name) {
  if (name == "union") return WrenchSet::union_of_edges;
  if (name == "minkowski") return WrenchSet::minkowski;
  throw py::value_error("wrench_set: '" + name + "' is not union or minkowski");
}

FloatArray wrenches_of(const Grasp& grasp) {
  WrenchResult wrenches;
  {
    py::gil_scoped_release release;
    wrenches = build_wrenches(grasp);
  }
  if (!wrenches.outcome.is_ok()) throw py::value_error(wrenches.outcome.message);
  return to_rows(wrenches.wrenches);
}

// A grasp from the package's checked arrays and parameters. @throws ValueError naming the field.
Grasp grasp_from(const py::array& positions, const py::array& normals, double friction, int edges,
                 const std::string& model, double torque_scale, double torsion, const std::string& wrench_set) {
  Grasp grasp;
  const auto* p = static_cast<const double*>(positions.data());
  const auto* n = static_cast<const double*>(normals.data());
  const auto count = static_cast<std::size_t>(positions.shape(0));
  grasp.contacts.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    grasp.contacts[i].position = Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    grasp.contacts[i].normal = Eigen::Vector3d(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
  }
  grasp.friction = friction;
  grasp.edges = edges;
  if (model == "hard") {
    grasp.model = ContactModel::hard;
  } else if (model == "frictionless") {
    grasp.model = ContactModel::frictionless;
  } else if (model == "soft") {
    grasp.model = ContactModel::soft;
  } else {
    throw py::value_error("model: '" + model + "' is not hard, frictionless or soft");
  }
  grasp.torque_scale = torque_scale;
  grasp.torsion = torsion;
  grasp.wrench_set = wrench_set_named(wrench_set);
  const Outcome outcome = validate_grasp(grasp);
  if (!outcome.is_ok()) throw py::value_error(outcome.message);
  return grasp;
}

FloatArray grasp_wrenches(const py::array& positions, const py::array& normals, double friction, int edges,
                          const std::string& model, double torque_scale, double torsion,
                          const std::string& wrench_set) {
  return wrenches_of(grasp_from(positions, normals, friction, edges, model, torque_scale, torsion, wrench_set));
}

// `pqh grasp --object O --contacts N --edges K --friction MU --seed S --wrench-set W` (cmd_grasp.cpp).
py::tuple sample_grasp_of(const std::string& object_name, int contacts, int edges, double friction,
                          std::uint64_t seed, const std::string& wrench_set) {
  Object object{};
  if (!parse_object(object_name, object)) {
    throw py::value_error("object: '" + object_name + "' is not bar, box, cylinder or sphere");
  }
  const WrenchLimits limits;
  if (contacts < 1 || contacts > limits.max_contacts) {
    throw py::value_error("contacts: " + std::to_string(contacts) + " is outside 1.." + std::to_string(limits.max_contacts));
  }
  const Grasp grasp = sample_grasp(object, contacts, edges, friction, seed, wrench_set_named(wrench_set));
  const Outcome outcome = validate_grasp(grasp, limits);
  if (!outcome.is_ok()) throw py::value_error(outcome.message);
  FloatArray positions({static_cast<py::ssize_t>(contacts), py::ssize_t{3}});
  FloatArray normals({static_cast<py::ssize_t>(contacts), py::ssize_t{3}});
  for (int i = 0; i < contacts; ++i) {
    for (int j = 0; j < 3; ++j) {
      positions.mutable_at(i, j) = grasp.contacts[static_cast<std::size_t>(i)].position[j];
      normals.mutable_at(i, j) = grasp.contacts[static_cast<std::size_t>(i)].normal[j];
    }
  }
  return py::make_tuple(wrenches_of(grasp), positions, normals);
}

}  // namespace

void bind_cone_bracket(py::module_& module);  // at the end of this file

}  // namespace pqh::python

PYBIND11_MODULE(_pqh, module) {
  using namespace pqh::python;
  module.doc() = "The C++ core of the pqh package; use `import pqh`.";
  bind_result(module);
  module.def("quality", &quality_of, py::arg("rows"), py::arg("algorithm"), py::arg("threshold"),
             py::arg("max_expansions"));
  module.def("quality_batch", &quality_batch, py::arg("sets"), py::arg("algorithm"), py::arg("threads"),
             py::arg("convert"), py::arg("threshold"));
  module.def("time_cpp_batch", &time_cpp_batch, py::arg("sets"), py::arg("algorithm"), py::arg("threads"),
             py::arg("repeats"), py::arg("convert"));
  module.def("exact", &exact_of, py::arg("rows"));
  module.def("check", &check_of, py::arg("rows"), py::arg("algorithm"));
  module.def("grasp_wrenches", &grasp_wrenches, py::arg("positions"), py::arg("normals"), py::arg("friction"),
             py::arg("edges"), py::arg("model"), py::arg("torque_scale"), py::arg("torsion"), py::arg("wrench_set"));
  module.def("sample_grasp", &sample_grasp_of, py::arg("object"), py::arg("contacts"), py::arg("edges"),
             py::arg("friction"), py::arg("seed"), py::arg("wrench_set"));
  module.attr("default_algorithm") = std::string(pqh::to_string(pqh::Algorithm::pqh_fast));
  module.attr("min_dimension") = pqh::kMinDimension;
  module.attr("max_dimension") = pqh::kMaxDimension;
  bind_cone_bracket(module);
}

// ---- the true-cone bracket (pqh/cone_bracket.h) -------------------------------------------------

namespace pqh::python {
namespace {

py::dict pyramid_dict(const Result& result, double friction) {
  py::dict json;
  json["quality"] = result.quality;
  json["lower_bound"] = result.lower_bound;
  json["upper_bound"] = result.upper_bound;
  json["certified"] = result.certified;
  json["friction"] = friction;
  json["status"] = std::string(to_string(result.status));
  json["seconds"] = result.stats.seconds;
  return json;
}

// `pqh grasp --cone-bracket`'s keys (tools/pqh/cone_json.h) for a grasp given as arrays.
py::dict cone_bracket_of(const py::array& positions, const py::array& normals, double friction, int edges,
                         const std::string& model, double torque_scale, double torsion, const std::string& wrench_set,
                         const py::object& algorithm_name) {
  const Algorithm algorithm = algorithm_named(algorithm_name);
  const Grasp grasp = grasp_from(positions, normals, friction, edges, model, torque_scale, torsion, wrench_set);
  ConeBracket bracket;
  {
    py::gil_scoped_release release;
    bracket = cone_bracket(grasp, algorithm);
  }
  if (bracket.outcome.status == Status::invalid_input) throw py::value_error(bracket.outcome.message);
  py::dict json;
  json["true_cone_lower"] = bracket.true_cone_lower;
  json["true_cone_upper"] = bracket.true_cone_upper;
  json["certified"] = bracket.certified;
  json["inscribed"] = pyramid_dict(bracket.inscribed, bracket.inscribed_friction);
  json["circumscribed"] = pyramid_dict(bracket.circumscribed, bracket.circumscribed_friction);
  json["edges"] = grasp.edges;
  json["friction"] = grasp.friction;
  json["status"] = std::string(to_string(bracket.outcome.status));
  json["message"] = bracket.outcome.message;
  return json;
}

}  // namespace

void bind_cone_bracket(py::module_& module) {
  module.def("cone_bracket", &cone_bracket_of, py::arg("positions"), py::arg("normals"), py::arg("friction"),
             py::arg("edges"), py::arg("model"), py::arg("torque_scale"), py::arg("torsion"), py::arg("wrench_set"),
             py::arg("algorithm"));
}

}  // namespace pqh::python
