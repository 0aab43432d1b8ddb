// CGAL's readers (OFF, OBJ, STL, PLY) fill bounded containers; what they read becomes the polygon
// soup, and where a reader stops, the line it stopped on is named. A CGAL translation unit.
#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include "mesh_detail.h"

namespace pqh::io::detail {
namespace {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

// ---- bounded containers -------------------------------------------------------------------------
// CGAL's readers size their containers from counts in the file (OFF's header, a polygon's corner
// count). These containers refuse to grow past a per-read limit, so a count cannot allocate more
// than the limits allow; the refusal unwinds through CGAL's reader as an exception.

enum class Item { vertices, faces, face_vertices };

struct TooMany {
  Item item;
  std::size_t requested;
  std::size_t limit;
};

template <class T, Item kItem>
class Bounded {
 public:
  using value_type = T;
  using size_type = std::size_t;
  using difference_type = std::ptrdiff_t;
  using reference = T&;
  using const_reference = const T&;
  using iterator = typename std::vector<T>::iterator;
  using const_iterator = typename std::vector<T>::const_iterator;

  static inline thread_local std::size_t limit = 0;

  void resize(std::size_t n) {
    check(n);
    items_.resize(n);
  }
  void reserve(std::size_t n) {
    check(n);
    items_.reserve(n);
  }
  void push_back(const T& item) {
    check(items_.size() + 1);
    items_.push_back(item);
  }
  template <class... Arguments>
  T& emplace_back(Arguments&&... arguments) {
    check(items_.size() + 1);
    return items_.emplace_back(std::forward<Arguments>(arguments)...);
  }
  void clear() { items_.clear(); }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T& back() { return items_.back(); }
  const T& back() const { return items_.back(); }
  iterator begin() { return items_.begin(); }
  iterator end() { return items_.end(); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  std::vector<T>& items() { return items_; }

 private:
  static void check(std::size_t n) {
    if (n > limit) throw TooMany{kItem, n, limit};
  }
  std::vector<T> items_;
};

using Polygon = Bounded<std::size_t, Item::face_vertices>;
template <class P>
using PointList = Bounded<P, Item::vertices>;
using PolygonList = Bounded<Polygon, Item::faces>;

// STL readers merge equal corners through a std::map of points; a binary STL may hold NaN, which
// breaks the ordering of CGAL's points, so STL goes through this point with a total order.
struct StlPoint {
  std::array<double, 3> xyz{};
  double& operator[](std::size_t i) { return xyz[i]; }
  double operator[](std::size_t i) const { return xyz[i]; }
  std::size_t size() const { return 3; }
  friend bool operator<(const StlPoint& a, const StlPoint& b) {
    // Adding +0.0 turns -0.0 into +0.0, so the two zeros are one corner.
    for (int i = 0; i < 3; ++i) {
      const auto x = std::bit_cast<std::uint64_t>(a.xyz[i] + 0.0);
      const auto y = std::bit_cast<std::uint64_t>(b.xyz[i] + 0.0);
      if (x != y) return x < y;
    }
    return false;
  }
};

// ---- messages -----------------------------------------------------------------------------------

std::string item_name(Item item) {
  switch (item) {
    case Item::vertices: return "vertices";
    case Item::faces: return "faces";
    case Item::face_vertices: return "corners in one face";
  }
  return "items";
}

std::string format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::off: return "OFF";
    case MeshFormat::obj: return "OBJ";
    case MeshFormat::stl: return "STL";
    case MeshFormat::ply: return "PLY";
  }
  return "mesh";
}

std::size_t line_of(std::string_view bytes, std::size_t position) {
  position = std::min(position, bytes.size());
  return 1 + static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(position), '\n'));
}

// ---- reading ------------------------------------------------------------------------------------

// Names what is wrong on the line where CGAL's reader stopped (or the line before, when it
// stopped at a line's start): a face's out-of-range or negative index, or a number that overflows.
// `removed_lines`: blank lines dropped before the text, added to the line numbers.
std::string diagnose_line(std::string_view bytes, std::size_t position, std::size_t vertices,
                          std::size_t removed_lines) {
  position = std::min(position, bytes.size());
  std::size_t start = bytes.rfind('\n', position == 0 ? 0 : position - 1);
  if (position > 0 && bytes[position - 1] == '\n') start = position >= 2 ? bytes.rfind('\n', position - 2) : std::string_view::npos;
  start = start == std::string_view::npos ? 0 : start + 1;
  std::size_t end = bytes.find('\n', start);
  if (end == std::string_view::npos) end = bytes.size();
  const std::string text(bytes.substr(start, end - start));
  const std::string line = "line " + std::to_string(removed_lines + line_of(bytes, start));
  std::istringstream words(text.substr(0, text.find('#')));
  std::vector<std::string> tokens;
  for (std::string word; words >> word && tokens.size() < 64;) tokens.push_back(word);
  const auto is_integer = [](const std::string& word) {
    return !word.empty() && word.find_first_not_of("-0123456789") == std::string::npos &&
           word.find('-', 1) == std::string::npos && word != "-";
  };
  for (const std::string& word : tokens) {
    if (word.find_first_not_of("+-.0123456789eE") != std::string::npos) continue;
    const double value = std::strtod(word.c_str(), nullptr);
    if (!std::isfinite(value)) return line + ": the number '" + word + "' overflows a double (Inf)";
  }
  // A face line: a corner count k > 0, then at least k integers.
  if (!tokens.empty() && is_integer(tokens[0]) && tokens[0][0] != '-' && tokens[0].size() < 10) {
    const std::size_t corners = std::stoul(tokens[0]);
    if (corners > 0 && tokens.size() > corners &&
        std::all_of(tokens.begin() + 1, tokens.begin() + 1 + static_cast<std::ptrdiff_t>(corners), is_integer)) {
      for (std::size_t i = 1; i <= corners; ++i) {
        if (tokens[i][0] == '-') return line + ": face with a negative vertex index " + tokens[i];
        if (tokens[i].size() > 18 || std::stoull(tokens[i]) >= vertices) {
          return line + ": face refers to vertex " + tokens[i] + ", but the file has " + std::to_string(vertices) +
                 " vertices";
        }
      }
    }
  }
  return "";
}

// Where OFF's keyword ends, found as CGAL's header reader finds it (find_off_keyword; check_off()
// refuses a file whose first word holds no "OFF"). @return text.size() if there is no keyword.
std::size_t keyword_end(const std::string& text) {
  std::size_t start = 0, end = 0;
  return find_off_keyword(text, start, end) ? end : text.size();
}

// Runs CGAL's reader for the format. @return "" or why it failed.
template <class PointType>
std::string run_reader(std::string_view bytes, MeshFormat format, PointList<PointType>& points,
                       PolygonList& polygons) {
  std::string text(bytes);
  std::size_t removed_lines = 0;
  if (format == MeshFormat::off) {
    // CGAL's OFF scanner wants the keyword at the start and apart from the counts ("OFF8 6 12").
    const std::size_t blank = std::min(text.size(), text.find_first_not_of(" \t\r\n"));
    removed_lines = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(blank), '\n'));
    text.erase(0, blank);
    const std::size_t keyword = text.find("OFF");
    if (keyword != std::string::npos && keyword < text.find('\n') && keyword + 3 < text.size() &&
        std::isdigit(static_cast<unsigned char>(text[keyword + 3]))) {
      text.insert(keyword + 3, "\n");
    }
    // CGAL's header reader takes the one character after the keyword as the keyword's end, so a
    // '#' there does not start a comment for it, and it would read counts from the comment that
    // check_off() skipped ("OFF#4 4 0"); a space keeps the comment a comment for both.
    const std::size_t end = keyword_end(text);
    if (end < text.size() && text[end] == '#') text.insert(end, " ");
  }
  std::istringstream stream{text, std::ios::in | std::ios::binary};
  bool ok = false;
  if constexpr (std::is_same_v<PointType, StlPoint>) {
    if (is_binary_stl(bytes)) {
      CGAL::IO::set_mode(stream, CGAL::IO::BINARY);
      ok = CGAL::IO::internal::parse_binary_STL(stream, points, polygons);
    } else {
      std::size_t first = bytes.find_first_not_of(" \t\r\n");
      if (first == std::string_view::npos || bytes.substr(first, 5) != "solid") {
        std::uint32_t count = 0;
        if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, sizeof count);
        return bytes.size() >= 84 ? "neither ASCII STL (no 'solid') nor binary STL (" + std::to_string(count) +
                                        " triangles need " + std::to_string(84 + 50 * std::uint64_t{count}) +
                                        " bytes, the file has " + std::to_string(bytes.size()) + ")"
                                  : "neither ASCII STL (no 'solid') nor binary STL (shorter than 84 bytes)";
      }
      CGAL::IO::set_mode(stream, CGAL::IO::ASCII);
      ok = CGAL::IO::internal::parse_ASCII_STL(stream, points, polygons);
    }
  } else if (format == MeshFormat::off) {
    ok = CGAL::IO::read_OFF(stream, points, polygons);
  } else if (format == MeshFormat::obj) {
    ok = CGAL::IO::read_OBJ(stream, points, polygons);
  } else {
    ok = CGAL::IO::read_PLY(stream, points, polygons);
  }
  if (ok) return "";
  if (format == MeshFormat::obj && points.empty() != polygons.empty()) return "";  // the checks below name it
  const bool at_end = stream.eof();
  if (points.empty() && polygons.empty() && at_end) return "";
  stream.clear();
  const auto position = stream.tellg();
  const std::string where =
      position >= 0 ? " (stopped near line " +
                          std::to_string(removed_lines + line_of(text, static_cast<std::size_t>(position))) + ")"
                    : "";
  if (format == MeshFormat::obj && at_end) return "";  // read to the end: an index check failed
  if (position >= 0) {
    const std::string diagnosis =
        diagnose_line(text, static_cast<std::size_t>(position), points.size(), removed_lines);
    if (!diagnosis.empty()) return diagnosis;
  }
  return "unreadable or damaged " + format_name(format) + " file: CGAL's reader failed" + where;
}

// One reader's points: CGAL's for OFF, OBJ and PLY, StlPoint for STL.
template <class PointType>
Outcome read_points(std::string_view bytes, MeshFormat format, const MeshLimits& limits, Soup& soup) {
  const auto bound = [&](std::int64_t limit) {
    return static_cast<std::size_t>(std::min<std::int64_t>(limit, static_cast<std::int64_t>(bytes.size() / 2 + 3)));
  };
  PointList<PointType>::limit = bound(limits.max_vertices);
  PolygonList::limit = bound(limits.max_faces);
  Polygon::limit = bound(limits.max_face_vertices);
  PointList<PointType> points;
  PolygonList polygons;
  std::string problem;
  // CGAL's PLY reader writes its complaints to std::cerr; the reader's one line says what is wrong.
  struct Silence {
    std::streambuf* saved = std::cerr.rdbuf(nullptr);
    ~Silence() { std::cerr.rdbuf(saved); }
  } silence;
  try {
    problem = run_reader(bytes, format, points, polygons);
  } catch (const TooMany& e) {
    return Outcome::invalid("the file asks for " + std::to_string(e.requested) + " " + item_name(e.item) +
                            ", more than the limit of " + std::to_string(e.limit) + " for a file of " +
                            std::to_string(bytes.size()) + " bytes");
  } catch (const std::exception& e) {
    return Outcome::invalid("unreadable or damaged " + format_name(format) + " file: " + e.what());
  }
  if (!problem.empty()) return Outcome::invalid(problem);
  soup.points.reserve(points.size());
  for (const PointType& p : points) {
    if constexpr (std::is_same_v<PointType, StlPoint>) {
      soup.points.push_back({p[0], p[1], p[2]});
    } else {
      soup.points.push_back({p.x(), p.y(), p.z()});
    }
  }
  soup.polygons.reserve(polygons.size());
  for (Polygon& polygon : polygons) soup.polygons.push_back(std::move(polygon.items()));
  return Outcome::success();
}

}  // namespace

Outcome read_soup(std::string_view bytes, MeshFormat format, const MeshLimits& limits, Soup& soup) {
  return format == MeshFormat::stl ? read_points<StlPoint>(bytes, format, limits, soup)
                                   : read_points<Point>(bytes, format, limits, soup);
}

}  // namespace pqh::io::detail
