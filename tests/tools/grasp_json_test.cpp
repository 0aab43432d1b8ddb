// Tests for tools/io/grasp_json.cpp: every malformed grasp JSON names its field.
#include <gtest/gtest.h>

#include "grasp_json.h"
#include "pqh/objects.h"

namespace pqh::io {
namespace {

constexpr const char* kContact = R"({"position":[0.5,0,0],"normal":[-1,0,0]})";

std::string grasp_with(const std::string& fields) {
  return std::string(R"({"contacts":[)") + kContact + "]" + (fields.empty() ? "" : "," + fields) + "}";
}

void expect_invalid(const std::string& text, const std::string& message) {
  const GraspFile file = parse_grasp_json(text);
  EXPECT_EQ(file.outcome.status, Status::invalid_input) << text;
  EXPECT_EQ(file.outcome.message, message) << text;
}

TEST(ParseGraspJson, ReadsEveryField) {
  const GraspFile file = parse_grasp_json(grasp_with(
      R"("friction":0.3,"edges":6,"model":"soft","torsion":0.05,"torque_scale":2,"wrench_set":"minkowski")"));
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  EXPECT_EQ(file.grasp.contacts.size(), 1u);
  EXPECT_EQ(file.grasp.contacts[0].normal, Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(file.grasp.friction, 0.3);
  EXPECT_EQ(file.grasp.edges, 6);
  EXPECT_EQ(file.grasp.model, ContactModel::soft);
  EXPECT_EQ(file.grasp.torsion, 0.05);
  EXPECT_EQ(file.grasp.torque_scale, 2.0);
  EXPECT_EQ(file.grasp.wrench_set, WrenchSet::minkowski);
}

TEST(ParseGraspJson, RejectsMalformedDocuments) {
  expect_invalid("", "grasp JSON: not valid JSON");
  expect_invalid("{\"contacts\":[", "grasp JSON: not valid JSON");
  expect_invalid("[1,2]", "grasp JSON: the top level must be an object");
  expect_invalid(std::string(100000, '[') + std::string(100000, ']'),
                 "grasp JSON: the top level must be an object");
  expect_invalid(grasp_with(R"("frction":0.5)"), "grasp JSON: unknown field 'frction'");
  expect_invalid(R"({"friction":0.5})", "contacts: expected an array of contacts");
}

TEST(ParseGraspJson, RejectsBadContacts) {
  expect_invalid(R"({"contacts":[{"position":[0,0],"normal":[1,0,0]}]})",
                 "contacts[0].position: expected an array of 3 numbers");
  expect_invalid(R"({"contacts":[{"position":[0,0,"a"],"normal":[1,0,0]}]})",
                 "contacts[0].position[2]: not a number");
  expect_invalid(R"({"contacts":[{"position":[0,0,0],"normal":[0,0,0]}]})",
                 "contacts[0].normal: zero normal");
  expect_invalid(R"({"contacts":[{"position":[0,0,0]}]})",
                 R"(contacts[0]: expected {"position":[x,y,z],"normal":[x,y,z]})");
  expect_invalid(R"({"contacts":[]})", "contacts: a grasp needs at least one contact");
}

TEST(ParseGraspJson, RejectsBadParameters) {
  expect_invalid(grasp_with(R"("friction":-0.5)"), "friction: mu must be finite and >= 0");
  expect_invalid(grasp_with(R"("friction":"high")"), "friction: not a number");
  expect_invalid(grasp_with(R"("edges":2)"), "edges: k must be >= 3");
  expect_invalid(grasp_with(R"("edges":4.5)"), "edges: expected an integer");
  expect_invalid(grasp_with(R"("model":"sticky")"), R"(model: expected "hard", "frictionless" or "soft")");
  expect_invalid(grasp_with(R"("wrench_set":"all")"), R"(wrench_set: expected "union" or "minkowski")");
  expect_invalid(grasp_with(R"("torque_scale":0)"), "torque_scale: must be finite and > 0");
}

TEST(GraspJson, TakesAMeshGraspsScaleAsTextAndNothingElse) {
  const GraspFile file = parse_grasp_json(grasp_with(R"("scale":"file units x 0.001")"));
  EXPECT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  expect_invalid(grasp_with(R"("scale":0.001)"), R"(scale: expected a string such as "as in the file")");
}

TEST(GraspJson, RoundTripsExactly) {
  const Grasp grasp = sample_grasp(Object::cylinder, 3, 9, 0.37, 99);
  const GraspFile file = parse_grasp_json(write_grasp_json(grasp));
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  ASSERT_EQ(file.grasp.contacts.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(file.grasp.contacts[i].position, grasp.contacts[i].position);
    EXPECT_EQ(file.grasp.contacts[i].normal, grasp.contacts[i].normal);
  }
  EXPECT_EQ(file.grasp.friction, 0.37);
  EXPECT_EQ(file.grasp.edges, 9);
}

}  // namespace
}  // namespace pqh::io
