#include "pqh/points.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace pqh {
namespace {

// Splits text into lines without copying; tracks 1-based line numbers for messages.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', position_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(position_, stop - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = stop + 1;
    ++number_;
    return true;
  }
  // Next line that holds anything but white space.
  bool next_nonblank(std::string_view& line) {
    while (next(line)) {
      if (line.find_first_not_of(" \t\f\v") != std::string_view::npos) return true;
    }
    return false;
  }
  [[nodiscard]] std::size_t line_number() const { return number_; }
  [[nodiscard]] std::size_t remaining_bytes() const {
    return position_ >= text_.size() ? 0 : text_.size() - position_;
  }

 private:
  std::string_view text_;
  std::size_t position_{0};
  std::size_t number_{0};
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

// Splits a line into white-space separated tokens.
std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// Reads a whole token as a double. strtod (C locale: the process never calls setlocale) accepts
// decimal, exponent and hex forms; it also accepts "nan" and "inf", which are rejected here.
// Gradual underflow is kept (strtod rounds correctly to a subnormal or zero); overflow is an error.
bool parse_coordinate(std::string_view token, double& value, std::string& why) {
  if (token.size() > 400) {
    why = "number text longer than 400 characters";
    return false;
  }
  char buffer[402];
  token.copy(buffer, token.size());
  buffer[token.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  value = std::strtod(buffer, &end);
  if (end == buffer || *end != '\0') {
    why = "'" + std::string(token) + "' is not a number";
    return false;
  }
  if (std::isnan(value)) {
    why = "NaN is not allowed";
    return false;
  }
  if (std::isinf(value)) {
    why = errno == ERANGE ? "'" + std::string(token) + "' overflows a double" : "Inf is not allowed";
    return false;
  }
  return true;
}

enum class CountParse { ok, not_integer, too_large };

// Reads a whole token as a non-negative integer no larger than `maximum`.
CountParse parse_count(std::string_view token, std::int64_t maximum, std::int64_t& value) {
  if (token.empty()) return CountParse::not_integer;
  value = 0;
  bool too_large = false;
  for (char c : token) {
    if (c < '0' || c > '9') return CountParse::not_integer;
    // Stop growing before value * 10 + digit could pass `maximum` (and so never overflow int64),
    // but keep scanning so that "12x" is still reported as not an integer.
    if (too_large || value > (maximum - (c - '0')) / 10) {
      too_large = true;
      continue;
    }
    value = value * 10 + (c - '0');
  }
  return too_large ? CountParse::too_large : CountParse::ok;
}

std::string at_line(std::size_t line) { return "line " + std::to_string(line) + ": "; }

}  // namespace

PointFile parse_qhull(std::string_view text, const ParseLimits& limits) {
  PointFile file;
  LineReader reader(text);
  std::string_view line;
  if (!reader.next_nonblank(line)) {
    file.outcome = Outcome::invalid("empty input: expected the dimension on line 1");
    return file;
  }
  auto header = tokens_of(line);
  std::int64_t dimension = 0;
  if (parse_count(header[0], kMaxDimension, dimension) == CountParse::not_integer) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "dimension '" +
                                    std::string(header[0]) + "' is not an integer in 2..8");
    return file;
  }
  if (dimension < kMinDimension || dimension > kMaxDimension) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "dimension " +
                                    std::string(header[0]) + " is outside 2..8");
    return file;
  }
  const std::size_t comment_start = line.find(header[0]) + header[0].size();
  const std::size_t first = line.find_first_not_of(" \t", comment_start);
  if (first != std::string_view::npos) file.comment = std::string(line.substr(first));

  if (!reader.next_nonblank(line)) {
    file.outcome = Outcome::invalid("missing point count after line " +
                                    std::to_string(reader.line_number()));
    return file;
  }
  auto count_tokens = tokens_of(line);
  std::int64_t count = 0;
  const CountParse parsed = count_tokens.size() == 1
                                ? parse_count(count_tokens[0], limits.max_points, count)
                                : CountParse::not_integer;
  if (parsed == CountParse::not_integer) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "point count '" +
                                    std::string(line) + "' is not a non-negative integer");
    return file;
  }
  if (parsed == CountParse::too_large) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "point count " +
                                    std::string(count_tokens[0]) + " exceeds the limit of " +
                                    std::to_string(limits.max_points));
    return file;
  }
  if (count == 0) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "point count is 0: no points");
    return file;
  }
  // Every point takes at least 2d - 1 bytes ("0 0 ... 0"), so no more columns than the remaining
  // text can hold are reserved: a hostile count makes the parser allocate nothing up front, and the
  // shortfall is reported as "fewer points than the count" once the text runs out.
  const auto d = static_cast<std::size_t>(dimension);
  const std::size_t can_hold = reader.remaining_bytes() / (2 * d - 1) + 1;
  std::vector<double> coordinates_read;
  coordinates_read.reserve(std::min<std::size_t>(static_cast<std::size_t>(count), can_hold) * d);
  std::string why;
  for (std::int64_t j = 0; j < count; ++j) {
    if (!reader.next_nonblank(line)) {
      file.outcome = Outcome::invalid("fewer points than the count: expected " +
                                      std::to_string(count) + ", found " + std::to_string(j));
      return file;
    }
    auto coordinates = tokens_of(line);
    if (coordinates.size() != d) {
      file.outcome = Outcome::invalid(at_line(reader.line_number()) + "point " + std::to_string(j) +
                                      " has " + std::to_string(coordinates.size()) +
                                      " coordinates, expected " + std::to_string(d));
      return file;
    }
    for (std::size_t i = 0; i < d; ++i) {
      double value = 0.0;
      if (!parse_coordinate(coordinates[i], value, why)) {
        file.outcome = Outcome::invalid(at_line(reader.line_number()) + "point " + std::to_string(j) +
                                        ", coordinate " + std::to_string(i + 1) + ": " + why);
        return file;
      }
      coordinates_read.push_back(value);
    }
  }
  if (reader.next_nonblank(line)) {
    file.outcome = Outcome::invalid(at_line(reader.line_number()) + "more points than the count " +
                                    std::to_string(count));
    return file;
  }
  file.points = Eigen::Map<const Points>(coordinates_read.data(), dimension, count);
  return file;
}

std::string write_qhull(const Points& points, std::string_view comment) {
  std::string out = std::to_string(points.rows());
  if (!comment.empty()) {
    std::string clean(comment);
    for (char& c : clean) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    out += ' ';
    out += clean;
  }
  out += '\n';
  out += std::to_string(points.cols());
  out += '\n';
  char buffer[32];
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      std::snprintf(buffer, sizeof buffer, "%.17g", points(i, j));
      if (i > 0) out += ' ';
      out += buffer;
    }
    out += '\n';
  }
  return out;
}

Outcome validate_points(const Points& points) {
  if (points.rows() < kMinDimension || points.rows() > kMaxDimension) {
    return Outcome::invalid("dimension " + std::to_string(points.rows()) + " is outside 2..8");
  }
  if (points.cols() < 1) return Outcome::invalid("empty input: no points");
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      if (!std::isfinite(points(i, j))) {
        return Outcome::invalid("point " + std::to_string(j) + ", coordinate " +
                                std::to_string(i + 1) + ": " +
                                (std::isnan(points(i, j)) ? "NaN" : "Inf") + " is not allowed");
      }
    }
  }
  return Outcome::success();
}

}  // namespace pqh
