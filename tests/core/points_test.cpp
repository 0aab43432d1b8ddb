// Tests for core/src/points.cpp: the qhull text format, one test per malformed-input class.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pqh/points.h"

namespace pqh {
namespace {

// Asserts that parsing fails with invalid_input and a message containing `needle`.
void expect_invalid(std::string_view text, std::string_view needle) {
  const PointFile file = parse_qhull(text);
  EXPECT_EQ(file.outcome.status, Status::invalid_input) << "input: " << text;
  EXPECT_NE(file.outcome.message.find(needle), std::string::npos)
      << "message '" << file.outcome.message << "' lacks '" << needle << "'";
}

TEST(ParseQhull, ReadsRboxOutputWithCommentAndBlankLines) {
  const PointFile file = parse_qhull("3 rbox 2 D3\n\n2\n1 2 3\n\n-1.5e-3 0x1p-2 +4\n\n");
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  EXPECT_EQ(file.comment, "rbox 2 D3");
  ASSERT_EQ(file.points.rows(), 3);
  ASSERT_EQ(file.points.cols(), 2);
  EXPECT_EQ(file.points(0, 0), 1.0);
  EXPECT_EQ(file.points(2, 0), 3.0);
  EXPECT_EQ(file.points(0, 1), -1.5e-3);
  EXPECT_EQ(file.points(1, 1), 0.25);
  EXPECT_EQ(file.points(2, 1), 4.0);
}

TEST(ParseQhull, AcceptsWindowsLineEndings) {
  const PointFile file = parse_qhull("2\r\n1\r\n0.5 -0.5\r\n");
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  EXPECT_EQ(file.points(1, 0), -0.5);
}

TEST(ParseQhull, KeepsTinyAndHugeMagnitudes) {
  const PointFile file = parse_qhull("2\n2\n1e-150 1e150\n4.9e-324 -1.7976931348623157e308\n");
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  EXPECT_EQ(file.points(0, 0), 1e-150);
  EXPECT_EQ(file.points(1, 0), 1e150);
  EXPECT_EQ(file.points(0, 1), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(file.points(1, 1), -std::numeric_limits<double>::max());
}

TEST(ParseQhull, RejectsEmptyInput) {
  expect_invalid("", "empty input");
  expect_invalid("  \n\n", "empty input");
}

TEST(ParseQhull, RejectsDimensionOutsideRange) {
  expect_invalid("1\n1\n0\n", "dimension 1 is outside 2..8");
  expect_invalid("9\n1\n0 0 0 0 0 0 0 0 0\n", "dimension 9 is outside 2..8");
  expect_invalid("99999999999999999999999 rbox\n1\n0 0\n", "dimension 99999999999999999999999 is outside 2..8");
  expect_invalid("x\n1\n0 0\n", "line 1: dimension 'x'");
}

TEST(ParseQhull, RejectsBadCount) {
  expect_invalid("2\n", "missing point count");
  expect_invalid("2\nthree\n", "line 2: point count 'three'");
  expect_invalid("2\n-1\n", "point count '-1'");
  expect_invalid("2\n0\n", "point count is 0");
}

TEST(ParseQhull, RejectsAbsurdCountBeforeAllocating) {
  expect_invalid("6\n99999999999999\n1 2 3 4 5 6\n", "point count 99999999999999 exceeds the limit of 67108864");
  expect_invalid("6\n99999999999999999999999999\n", "exceeds the limit");
  expect_invalid("6\n60000000\n1 2 3 4 5 6\n", "fewer points than the count: expected 60000000, found 1");
}

TEST(ParseQhull, RejectsFewerOrMorePointsThanCount) {
  expect_invalid("2\n3\n1 2\n3 4\n" "                    \n", "fewer points than the count: expected 3, found 2");
  expect_invalid("2\n1\n1 2\n3 4\n", "line 4: more points than the count 1");
}

TEST(ParseQhull, RejectsWrongNumberOfCoordinates) {
  expect_invalid("3\n2\n1 2 3\n1 2\n", "line 4: point 1 has 2 coordinates, expected 3");
  expect_invalid("2\n1\n1 2 3\n", "point 0 has 3 coordinates, expected 2");
}

TEST(ParseQhull, RejectsNonNumericText) {
  expect_invalid("2\n1\n1 abc\n", "line 3: point 0, coordinate 2: 'abc' is not a number");
  expect_invalid("2\n1\n1 2x\n", "'2x' is not a number");
}

TEST(ParseQhull, RejectsNanAndInf) {
  expect_invalid("2\n1\nnan 0\n", "coordinate 1: NaN is not allowed");
  expect_invalid("2\n1\n0 -inf\n", "coordinate 2: Inf is not allowed");
  expect_invalid("2\n1\n0 Infinity\n", "Inf is not allowed");
  expect_invalid("2\n1\n1e400 0\n", "'1e400' overflows a double");
}

TEST(ParseQhull, RejectsOverlongNumberText) {
  expect_invalid("2\n1\n" + std::string(500, '1') + " 0\n", "longer than 400 characters");
}

TEST(WriteQhull, RoundTripsBitForBit) {
  Points points(3, 4);
  points << 0.1, -1e-300, 1.0 / 3.0, 6.02e23, std::nextafter(1.0, 2.0), -0.0,
      std::numeric_limits<double>::denorm_min(), 123456789.123456789, -7.0, 2.0, 3.0, 4.0;
  const std::string text = write_qhull(points, "a comment\nwith a newline");
  EXPECT_EQ(text.substr(0, text.find('\n')), "3 a comment with a newline");
  const PointFile file = parse_qhull(text);
  ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
  ASSERT_EQ(file.points.rows(), 3);
  ASSERT_EQ(file.points.cols(), 4);
  for (Eigen::Index j = 0; j < 4; ++j) {
    for (Eigen::Index i = 0; i < 3; ++i) {
      EXPECT_EQ(std::signbit(file.points(i, j)), std::signbit(points(i, j)));
      EXPECT_EQ(file.points(i, j), points(i, j)) << "entry " << i << "," << j;
    }
  }
}

TEST(ValidatePoints, NamesTheOffendingEntry) {
  Points points = Points::Zero(3, 4);
  EXPECT_EQ(validate_points(points).status, Status::ok);
  points(2, 3) = std::numeric_limits<double>::quiet_NaN();
  const Outcome nan = validate_points(points);
  EXPECT_EQ(nan.status, Status::invalid_input);
  EXPECT_EQ(nan.message, "point 3, coordinate 3: NaN is not allowed");
  points(2, 3) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(validate_points(points).message, "point 3, coordinate 3: Inf is not allowed");
  EXPECT_EQ(validate_points(Points::Zero(9, 2)).message, "dimension 9 is outside 2..8");
  EXPECT_EQ(validate_points(Points::Zero(1, 2)).message, "dimension 1 is outside 2..8");
  EXPECT_EQ(validate_points(Points::Zero(3, 0)).message, "empty input: no points");
}

}  // namespace
}  // namespace pqh

#include "pqh/objects.h"
#include "pqh/wrench.h"

namespace pqh {
namespace {

// What `pqh grasp` prints parses back to the same wrenches, bit for bit.
TEST(WriteQhull, GraspWrenchesRoundTripBitForBit) {
  for (Object object : {Object::bar, Object::box, Object::cylinder, Object::sphere}) {
    const WrenchResult wrenches = build_wrenches(sample_grasp(object, 4, 32, 0.5, 1));
    ASSERT_EQ(wrenches.outcome.status, Status::ok);
    const PointFile file = parse_qhull(write_qhull(wrenches.wrenches, "grasp"));
    ASSERT_EQ(file.outcome.status, Status::ok) << file.outcome.message;
    EXPECT_TRUE(file.points == wrenches.wrenches);
  }
}

}  // namespace
}  // namespace pqh

namespace pqh {
namespace {

// The parse fuzzer's input corpus/parse/regression-count-overflow.txt: a 19-digit count must not
// overflow int64 while it is read (UBSan would report a signed overflow in parse_count).
TEST(ParseQhullRegression, NineteenDigitCountDoesNotOverflow) {
  const PointFile file = parse_qhull("6\n9999999994999999997\n77777777777\t7\n1\n");
  EXPECT_EQ(file.outcome.status, Status::invalid_input);
  EXPECT_EQ(file.outcome.message, "line 2: point count 9999999994999999997 exceeds the limit of 67108864");
}

}  // namespace
}  // namespace pqh
