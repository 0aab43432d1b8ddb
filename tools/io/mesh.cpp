// The mesh reader: CGAL's readers fill bounded containers, then CGAL's Polygon_mesh_processing
// checks what was read. The only CGAL translation unit of tools/.
#include "mesh.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

namespace pqh::io {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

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

// An index as text: exact for integers below 2^53, else in exponent form.
std::string index_text(double value) {
  if (std::abs(value) < 0x1p53) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(7);
  out << value;
  return out.str();
}

std::size_t line_of(std::string_view bytes, std::size_t position) {
  position = std::min(position, bytes.size());
  return 1 + static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(position), '\n'));
}

bool is_blank(std::string_view bytes) {
  return std::all_of(bytes.begin(), bytes.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

// ---- what each format's header promises, checked before CGAL reads it ---------------------------

// OFF's records, line by line as CGAL's scanner reads them. CGAL reads every entry as a double and
// casts indices to size_t and colours to unsigned char, which is undefined for negative or huge
// values, so each face index must be an integer in [0, vertices) and each colour an integer in
// [0, 255] or a fraction in [0, 1].
Outcome check_off_records(std::string_view bytes, std::size_t position, const std::string& keyword,
                          std::int64_t vertices, std::int64_t faces, const MeshLimits& limits) {
  const bool homogeneous = keyword.find('4') != std::string::npos;
  const bool normals = keyword.find('N') != std::string::npos;
  const bool texture = keyword.find("ST") != std::string::npos;
  const bool vertex_colours = keyword.find('C') != std::string::npos;
  std::size_t line = 1 + static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(position), '\n'));
  std::size_t end = bytes.find('\n', position);
  position = end == std::string_view::npos ? bytes.size() : end + 1;  // past the counts' line
  std::int64_t record = 0;
  std::vector<double> values;
  const auto where = [&]() { return "line " + std::to_string(line) + ": "; };
  const auto colours_ok = [](const double* first, std::size_t n) {
    if (n != 0 && n != 3 && n != 4) return false;
    bool integers = true;
    for (std::size_t c = 0; c < std::min<std::size_t>(n, 3); ++c) integers = integers && std::floor(first[c]) == first[c];
    for (std::size_t c = 0; c < std::min<std::size_t>(n, 3); ++c) {
      if (!(first[c] >= 0.0 && first[c] <= (integers ? 255.0 : 1.0))) return false;
    }
    return true;
  };
  while (position < bytes.size() && record < vertices + faces) {
    ++line;
    end = bytes.find('\n', position);
    if (end == std::string_view::npos) end = bytes.size();
    std::string_view text = bytes.substr(position, end - position);
    position = end + 1;
    text = text.substr(0, text.find('#'));
    values.clear();
    std::size_t k = 0;
    while (k < text.size()) {
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      if (k >= text.size()) break;
      std::size_t stop = k;
      while (stop < text.size() && !std::isspace(static_cast<unsigned char>(text[stop]))) ++stop;
      const std::string token(text.substr(k, stop - k));
      char* parsed = nullptr;
      const double value = std::strtod(token.c_str(), &parsed);
      if (parsed != token.c_str() + token.size() || token.find_first_of("nNiIxX") != std::string::npos) {
        return Outcome::invalid(where() + "'" + token.substr(0, 40) + "' is not a number");
      }
      if (!std::isfinite(value)) return Outcome::invalid(where() + "the number '" + token + "' overflows a double (Inf)");
      values.push_back(value);
      k = stop;
    }
    if (values.empty()) continue;  // blank or comment-only lines hold no record
    if (record < vertices) {
      const std::size_t coordinates = homogeneous ? 4 : 3;
      const std::size_t colours = coordinates + (normals ? 3 : 0) + (texture ? 2 : 0);
      if (values.size() < coordinates) return Outcome::invalid(where() + "a vertex needs " + std::to_string(coordinates) + " coordinates");
      // CGAL's scanner reads every entry the keyword announces, past the end of a short line.
      if (values.size() < colours + (vertex_colours ? 3 : 0)) {
        return Outcome::invalid(where() + "a vertex needs " + std::to_string(colours + (vertex_colours ? 3 : 0)) +
                                " entries for its keyword's coordinates, normal, texture and colour");
      }
      if (vertex_colours && !colours_ok(values.data() + colours, values.size() - colours)) {
        return Outcome::invalid(where() + "a vertex colour must be 3 or 4 integers in 0..255 or fractions in 0..1");
      }
    } else {
      const double corners = values[0];
      if (!(corners >= 0.0) || std::floor(corners) != corners || corners > static_cast<double>(limits.max_face_vertices)) {
        return Outcome::invalid(where() + "a face's corner count must be an integer in 0.." +
                                std::to_string(limits.max_face_vertices));
      }
      const auto n = static_cast<std::size_t>(corners);
      if (values.size() < n + 1) return Outcome::invalid(where() + "the face lists fewer than its " + std::to_string(n) + " corners");
      for (std::size_t c = 1; c <= n; ++c) {
        const double index = values[c];
        if (std::floor(index) != index) return Outcome::invalid(where() + "a face index is not an integer");
        if (index < 0.0) return Outcome::invalid(where() + "face with a negative vertex index " + index_text(index));
        if (index >= static_cast<double>(vertices)) {
          return Outcome::invalid(where() + "face refers to vertex " + index_text(index) + ", but the file has " +
                                  std::to_string(vertices) + " vertices");
        }
      }
      if (!colours_ok(values.data() + n + 1, values.size() - n - 1)) {
        return Outcome::invalid(where() + "a face colour must be 3 or 4 integers in 0..255 or fractions in 0..1");
      }
    }
    ++record;
  }
  return Outcome::success();
}

// OFF's header counts: CGAL's header reader turns nv + nf into an int estimate of half-edges and
// doubles the edge count in int, so counts beyond the limits are refused before it reads them.
// Binary OFF is refused (its records need a binary scanner of their own), and so is n-dimensional OFF.
Outcome check_off(std::string_view bytes, const MeshLimits& limits) {
  std::size_t i = 0;
  const auto skip_blanks_and_comments = [&]() {
    while (i < bytes.size()) {
      if (std::isspace(static_cast<unsigned char>(bytes[i]))) {
        ++i;
      } else if (bytes[i] == '#') {
        while (i < bytes.size() && bytes[i] != '\n') ++i;
      } else {
        break;
      }
    }
  };
  skip_blanks_and_comments();
  const std::size_t start = i;
  while (i < bytes.size() && std::isalnum(static_cast<unsigned char>(bytes[i]))) ++i;
  // The keyword ([ST][C][N][4][n]OFF) may run into the first count, as in "OFF8 6 12".
  const std::size_t off = bytes.substr(start, i - start).find("OFF");
  if (off == std::string_view::npos) return Outcome::invalid("not an OFF file: it does not start with the OFF keyword");
  const std::string keyword(bytes.substr(start, off + 3));
  i = start + off + 3;
  if (keyword.find('n') != std::string::npos) return Outcome::invalid("n-dimensional OFF (nOFF) is not supported");
  std::size_t end_of_line = bytes.find('\n', i);
  if (end_of_line == std::string_view::npos) end_of_line = bytes.size();
  std::string rest(bytes.substr(i, end_of_line - i));
  std::transform(rest.begin(), rest.end(), rest.begin(), [](unsigned char c) { return std::tolower(c); });
  if (rest.find("binary") != std::string::npos) return Outcome::invalid("binary OFF is not supported (use ASCII OFF)");
  const auto bound = [&](std::int64_t limit) {
    return std::min<std::int64_t>(limit, static_cast<std::int64_t>(bytes.size() / 2 + 3));
  };
  const std::int64_t bounds[3] = {bound(limits.max_vertices), bound(limits.max_faces),
                                  static_cast<std::int64_t>(bytes.size())};
  static const char* const kNames[3] = {"vertices", "faces", "edges"};
  std::int64_t counts[3] = {-1, -1, -1};
  // The three counts share one line (after the keyword, or on a later line), so that the records
  // start on the next line for CGAL's scanner and for check_off_records alike.
  const auto skip_spaces = [&]() {
    while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t')) ++i;
  };
  const std::string expected = "OFF header: expected the vertex, face and edge counts on one line";
  for (int count = 0; count < 3; ++count) {
    if (count == 0) {
      skip_spaces();
      if (i >= bytes.size() || bytes[i] == '\n' || bytes[i] == '\r' || bytes[i] == '#') skip_blanks_and_comments();
    } else {
      skip_spaces();
    }
    const std::size_t first = i;
    if (i < bytes.size() && (bytes[i] == '-' || bytes[i] == '+')) ++i;
    while (i < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[i]))) ++i;
    const std::string token(bytes.substr(first, i - first));
    if (token.empty() || token.find_first_of("0123456789") == std::string::npos ||
        (i < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[i])) && bytes[i] != '#')) {
      return Outcome::invalid(expected);
    }
    if (token[0] == '-') return Outcome::invalid("OFF header: a negative count of " + std::string(kNames[count]));
    const std::string digits = token.substr(token[0] == '+' ? 1 : 0);
    const std::int64_t value = digits.size() > 18 ? std::numeric_limits<std::int64_t>::max() : std::stoll(digits);
    if (value > bounds[count]) {
      return Outcome::invalid("the file asks for " + digits + " " + kNames[count] + ", more than the limit of " +
                              std::to_string(bounds[count]) + " for a file of " + std::to_string(bytes.size()) +
                              " bytes");
    }
    counts[count] = value;
  }
  skip_spaces();
  if (i < bytes.size() && bytes[i] != '\n' && bytes[i] != '\r' && bytes[i] != '#') return Outcome::invalid(expected);
  return check_off_records(bytes, i, keyword, counts[0], counts[1], limits);
}

// OBJ numbers vertices from 1 and counts back from -1; CGAL's reader takes 0 as "the next vertex".
Outcome check_obj(std::string_view bytes) {
  std::size_t line = 1;
  std::size_t position = 0;
  while (position < bytes.size()) {
    std::size_t end = bytes.find('\n', position);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view text = bytes.substr(position, end - position);
    std::size_t first = 0;
    while (first < text.size() && (text[first] == ' ' || text[first] == '\t')) ++first;
    if (text.size() > first + 1 && text[first] == 'f' && (text[first + 1] == ' ' || text[first + 1] == '\t')) {
      std::istringstream words{std::string(text.substr(first + 2))};
      std::string word;
      while (words >> word) {
        const std::size_t digits = word.find_first_not_of("+-0123456789");
        const std::string index = word.substr(0, digits);
        if (!index.empty() && index.find_first_not_of("+-0") == std::string::npos && index.find('0') != std::string::npos) {
          return Outcome::invalid("line " + std::to_string(line) + ": face index 0 (OBJ indices start at 1)");
        }
      }
    }
    position = end + 1;
    ++line;
  }
  return Outcome::success();
}

// CGAL's PLY reader loops over each element's item count and sizes each list from its count field:
// the counts must fit the file and list counts must be at most 16 bits wide.
Outcome check_ply(std::string_view bytes) {
  if (bytes.substr(0, 3) != "ply") return Outcome::invalid("not a PLY file: it does not start with 'ply'");
  // The header ends, as for CGAL, at the first line whose first word is end_header.
  std::istringstream header{std::string(bytes)};
  std::string line;
  bool ended = false;
  std::size_t number = 0;
  static const char* const kNarrowCounts[] = {"char", "uchar", "int8", "uint8", "short", "ushort", "int16", "uint16"};
  // CGAL reads a vertex's x, y and z from scalar properties and leaves a point unset without them.
  std::string element;
  int coordinates = 0;
  const auto vertex_complete = [&]() {
    return !(element == "vertex" || element == "vertices") || coordinates == 7;  // bits x, y, z
  };
  while (std::getline(header, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") {
      ended = true;
      break;
    }
    if (word == "element") {
      if (!vertex_complete()) return Outcome::invalid("PLY header: the vertex element lacks scalar x, y and z");
      std::string name;
      std::string count;
      words >> name >> count;
      element = name;
      coordinates = 0;
      if (count.empty() || count.size() > 18 || count.find_first_not_of("0123456789") != std::string::npos) {
        return Outcome::invalid("PLY header line " + std::to_string(number) + ": element '" + name +
                                "' has no valid count");
      }
      const std::size_t items = std::stoull(count);
      if (items > bytes.size()) {
        return Outcome::invalid("PLY header line " + std::to_string(number) + ": element '" + name + "' claims " +
                                count + " items, more than the file's " + std::to_string(bytes.size()) +
                                " bytes can hold");
      }
    } else if (word == "property") {
      if (element.empty()) {
        return Outcome::invalid("PLY header line " + std::to_string(number) + ": a property before any element");
      }
      std::string kind;
      words >> kind;
      if (kind == "list") {
        std::string count_type;
        words >> count_type;
        if (std::find(std::begin(kNarrowCounts), std::end(kNarrowCounts), count_type) == std::end(kNarrowCounts)) {
          return Outcome::invalid("PLY header line " + std::to_string(number) + ": list count type '" + count_type +
                                  "' is not supported (use uchar or ushort)");
        }
      } else {
        std::string name;
        words >> name;
        // CGAL's point reader takes coordinates of type float or double only.
        const bool vertex = element == "vertex" || element == "vertices";
        if (vertex && (name == "x" || name == "y" || name == "z") && kind != "float" && kind != "float32" &&
            kind != "double" && kind != "float64") {
          return Outcome::invalid("PLY header line " + std::to_string(number) + ": vertex coordinate " + name +
                                  " has type '" + kind + "' (float or double needed)");
        }
        if (name == "x") coordinates |= 1;
        if (name == "y") coordinates |= 2;
        if (name == "z") coordinates |= 4;
      }
    }
  }
  if (!ended) return Outcome::invalid("PLY header has no end_header line");
  if (!vertex_complete()) return Outcome::invalid("PLY header: the vertex element lacks scalar x, y and z");
  return Outcome::success();
}

// Binary STL is 80 header bytes, a 32-bit triangle count and 50 bytes per triangle; a file of
// exactly that size is binary whatever its header says ("solid ..." headers are common).
bool is_binary_stl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);
  return 84 + 50 * static_cast<std::uint64_t>(count) == bytes.size();
}

// ---- reading ------------------------------------------------------------------------------------

struct Soup {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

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

template <class PointType>
Outcome read_soup(std::string_view bytes, MeshFormat format, const MeshLimits& limits, Soup& soup) {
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
      soup.points.push_back(Point(p[0], p[1], p[2]));
    } else {
      soup.points.push_back(p);
    }
  }
  soup.polygons.reserve(polygons.size());
  for (Polygon& polygon : polygons) soup.polygons.push_back(std::move(polygon.items()));
  return Outcome::success();
}

// ---- checks of the soup and the surface ---------------------------------------------------------

// CAD exporters write one corner with different float roundings in neighbouring triangles, which
// leaves hairline cracks; vertices within 2^-20 (about 1e-6) of the largest coordinate are one.
// Each grid cell of that size keeps one representative, so merging costs O(n log n) on any input.
void merge_close_vertices(Soup& soup, std::vector<std::string>& notes) {
  constexpr double kMergeTolerance = 0x1p-20;
  double scale = 0.0;
  for (const Point& p : soup.points) scale = std::max({scale, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
  const double tolerance = kMergeTolerance * scale;
  const bool exact = !(tolerance >= std::numeric_limits<double>::min());
  using Cell = std::array<std::int64_t, 3>;
  std::map<Cell, std::vector<std::size_t>> representatives;  // one per cell, more only through rounding
  std::vector<Point> kept;
  std::vector<std::size_t> new_index(soup.points.size());
  std::size_t close = 0;
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Point& p = soup.points[i];
    const double coordinates[3] = {p.x(), p.y(), p.z()};
    // Below the normal range the tolerance underflows: cells are then single doubles, so only
    // equal points merge and no cell collects many points.
    Cell cell{};
    for (int k = 0; k < 3; ++k) {
      cell[static_cast<std::size_t>(k)] = exact ? std::bit_cast<std::int64_t>(coordinates[k] + 0.0)
                                                : static_cast<std::int64_t>(std::floor(coordinates[k] / tolerance));
    }
    bool merged = false;
    for (int dx = -1; dx <= 1 && !merged; ++dx) {
      for (int dy = -1; dy <= 1 && !merged; ++dy) {
        for (int dz = -1; dz <= 1 && !merged; ++dz) {
          const auto found = representatives.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (found == representatives.end()) continue;
          for (const std::size_t k : found->second) {
            const Point& q = kept[k];
            if (std::abs(p.x() - q.x()) <= tolerance && std::abs(p.y() - q.y()) <= tolerance &&
                std::abs(p.z() - q.z()) <= tolerance) {
              new_index[i] = k;
              close += p == q ? 0 : 1;
              merged = true;
              break;
            }
          }
        }
      }
    }
    if (merged) continue;
    new_index[i] = kept.size();
    representatives[cell].push_back(kept.size());
    kept.push_back(p);
  }
  for (auto& polygon : soup.polygons) {
    for (std::size_t& index : polygon) index = new_index[index];
  }
  soup.points = std::move(kept);
  if (close > 0) {
    notes.push_back("merged " + std::to_string(close) + " vertices lying within " + number(tolerance) +
                    " of another (hairline cracks between faces)");
  }
}

// Polygons become triangle fans from a corner whose fan triangles all turn the polygon's way
// (its Newell normal): any corner of a convex polygon, a reflex corner of a non-convex quad. A
// polygon no corner fans is refused rather than handed to a general triangulator, whose cost and
// robustness on hostile polygons are not bounded.
Outcome triangulate(Soup& soup) {
  std::vector<std::vector<std::size_t>> triangles;
  triangles.reserve(soup.polygons.size());
  const auto at = [&](std::size_t index) {
    const Point& p = soup.points[index];
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    const std::size_t k = polygon.size();
    if (k == 3) {
      triangles.push_back(polygon);
      continue;
    }
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method
    for (std::size_t i = 0; i < k; ++i) normal += at(polygon[i]).cross(at(polygon[(i + 1) % k]));
    if (!(normal.squaredNorm() > 0.0)) {
      return Outcome::invalid("face " + std::to_string(f) + " is degenerate: its " + std::to_string(k) +
                              " corners enclose no area");
    }
    bool done = false;
    for (std::size_t root = 0; root < k && !done; ++root) {
      const Eigen::Vector3d origin = at(polygon[root]);
      bool turns = true;
      for (std::size_t i = 1; i + 1 < k && turns; ++i) {
        const Eigen::Vector3d b = at(polygon[(root + i) % k]) - origin;
        const Eigen::Vector3d c = at(polygon[(root + i + 1) % k]) - origin;
        turns = b.cross(c).dot(normal) > 0.0;
      }
      if (!turns) continue;
      for (std::size_t i = 1; i + 1 < k; ++i) {
        triangles.push_back({polygon[root], polygon[(root + i) % k], polygon[(root + i + 1) % k]});
      }
      done = true;
    }
    if (!done) {
      return Outcome::invalid("face " + std::to_string(f) + ": a polygon of " + std::to_string(k) +
                              " corners that no corner fans into triangles (split it into convex faces)");
    }
  }
  soup.polygons = std::move(triangles);
  return Outcome::success();
}

Outcome check_soup(Soup& soup, std::vector<std::string>& notes) {
  if (soup.polygons.empty()) {
    return Outcome::invalid(soup.points.empty() ? "empty: the file holds no vertices and no faces"
                                                : "empty: the file holds " + std::to_string(soup.points.size()) +
                                                      " vertices but no faces");
  }
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Point& p = soup.points[v];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      return Outcome::invalid("vertex " + std::to_string(v) + " has a coordinate that is NaN or Inf (" +
                              number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + ")");
    }
  }
  const std::size_t n = soup.points.size();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    if (polygon.size() < 3) {
      return Outcome::invalid("face " + std::to_string(f) + " has " + std::to_string(polygon.size()) +
                              (polygon.size() == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
    }
    for (const std::size_t index : polygon) {
      if (index >= n) {
        const auto signed_index = static_cast<std::int64_t>(index);
        return Outcome::invalid(signed_index < 0 ? "face " + std::to_string(f) +
                                                       " refers to a vertex before the first (a negative index)"
                                                 : "face " + std::to_string(f) + " refers to vertex " +
                                                       std::to_string(index) + ", but the file has " +
                                                       std::to_string(n) + " vertices");
      }
    }
  }
  merge_close_vertices(soup, notes);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    std::vector<std::size_t> corners = soup.polygons[f];
    std::sort(corners.begin(), corners.end());
    const auto repeated = std::adjacent_find(corners.begin(), corners.end());
    if (repeated != corners.end()) {
      return Outcome::invalid("face " + std::to_string(f) + " uses one vertex twice (at " + number(soup.points[*repeated].x()) +
                              " " + number(soup.points[*repeated].y()) + " " + number(soup.points[*repeated].z()) +
                              "): a degenerate face");
    }
  }
  // Each undirected edge must bound exactly two faces: one means a hole, three or more a fin.
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for (const auto& polygon : soup.polygons) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const std::size_t a = polygon[i];
      const std::size_t b = polygon[(i + 1) % polygon.size()];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::size_t border = 0;
  for (const auto& [edge, faces] : edges) {
    if (faces > 2) {
      const Point& p = soup.points[edge.first];
      return Outcome::invalid("non-manifold surface: an edge at " + number(p.x()) + " " + number(p.y()) + " " +
                              number(p.z()) + " bounds " + std::to_string(faces) + " faces");
    }
    border += faces == 1 ? 1 : 0;
  }
  if (border > 0) {
    return Outcome::invalid("open surface: " + std::to_string(border) + " edges bound only one face (holes)");
  }
  return triangulate(soup);
}

// True when the bounding boxes of at most `limit` pairs of triangles overlap.
bool overlapping_pairs_within(const SurfaceMesh& mesh, std::int64_t limit) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(mesh.number_of_faces());
  for (const auto face : mesh.faces()) {
    CGAL::Bbox_3 box;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) box += mesh.point(vertex).bbox();
    boxes.emplace_back(box, static_cast<std::size_t>(face));
  }
  struct OverBudget {};
  std::int64_t pairs = 0;
  try {
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(boxes.begin(), boxes.end(), [&](const Box&, const Box&) {
      if (++pairs > limit) throw OverBudget{};
    });
  } catch (const OverBudget&) {
    return false;
  }
  return true;
}

// Volume and centre of mass by the divergence theorem: signed tetrahedra from a reference point
// inside the bounding box (which keeps the determinants' terms small), summed face by face.
Outcome measure(Mesh& mesh) {
  const Eigen::Vector3d low = mesh.vertices.rowwise().minCoeff();
  const Eigen::Vector3d high = mesh.vertices.rowwise().maxCoeff();
  const Eigen::Vector3d reference = 0.5 * (low + high);
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t)) - reference;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t)) - reference;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t)) - reference;
    const double determinant = a.dot(b.cross(c));
    six_volume += determinant;
    moment += determinant * (a + b + c);  // tetrahedron (0, a, b, c): centroid (a + b + c) / 4
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  // Each determinant carries a rounding error below 8 u r^3 (r: the largest distance from the
  // reference), so a sum below that times the face count cannot be told from zero.
  const double radius = (mesh.vertices.colwise() - reference).colwise().norm().maxCoeff();
  const double floor = 8.0 * std::numeric_limits<double>::epsilon() * static_cast<double>(mesh.triangles.cols()) *
                       radius * radius * radius;
  if (!(std::abs(six_volume) > floor)) {
    return Outcome::invalid("zero volume: the closed surface encloses no solid (6 V = " + number(six_volume) + ")");
  }
  if (six_volume < 0.0) {
    mesh.triangles.row(1).swap(mesh.triangles.row(2));
    six_volume = -six_volume;
    moment = -moment;
    mesh.notes.push_back("faces pointed inward; reversed them to face outward");
  }
  mesh.volume = six_volume / 6.0;
  mesh.centre_of_mass = reference + moment / (4.0 * six_volume);
  mesh.area = area;
  return Outcome::success();
}

Outcome check_surface(Soup& soup, const MeshLimits& limits, Mesh& result) {
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    std::vector<Point> points = soup.points;
    if (!PMP::orient_polygon_soup(points, soup.polygons)) {
      return Outcome::invalid("non-manifold surface: a vertex joins faces that do not form one fan");
    }
    if (points.size() != soup.points.size()) return Outcome::invalid("non-manifold surface: a vertex is pinched");
    result.notes.push_back("faces were not consistently oriented; reoriented them consistently");
  }
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  if (!CGAL::is_closed(mesh)) return Outcome::invalid("open surface: the mesh has border edges");
  auto component = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  const std::size_t bodies = PMP::connected_components(mesh, component);
  if (bodies > 1) {
    return Outcome::invalid("several bodies: the file holds " + std::to_string(bodies) + " separate surfaces");
  }

  // Unused vertices are dropped: indices follow the mesh's vertex order.
  std::vector<int> index(mesh.number_of_vertices(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (const auto face : mesh.faces()) {
    Eigen::Vector3i triangle;
    int corner = 0;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      int& id = index[static_cast<std::size_t>(vertex)];
      if (id < 0) {
        id = static_cast<int>(vertices.size());
        const Point& p = mesh.point(vertex);
        vertices.emplace_back(p.x(), p.y(), p.z());
      }
      triangle[corner++] = id;
    }
    triangles.push_back(triangle);
  }
  result.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t v = 0; v < vertices.size(); ++v) result.vertices.col(static_cast<Eigen::Index>(v)) = vertices[v];
  result.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) result.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  // A flat closed surface also intersects itself; its volume names the problem better.
  const Outcome measured = measure(result);
  if (!measured.is_ok()) return measured;
  if (!overlapping_pairs_within(mesh, limits.max_overlapping_pairs)) {
    return Outcome::invalid("too many overlapping triangles for the self-intersection test (more than " +
                            std::to_string(limits.max_overlapping_pairs) + " pairs of bounding boxes)");
  }
  if (PMP::does_self_intersect(mesh)) return Outcome::invalid("the surface intersects itself");
  return Outcome::success();
}

}  // namespace

std::string_view to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::off: return "off";
    case MeshFormat::obj: return "obj";
    case MeshFormat::stl: return "stl";
    case MeshFormat::ply: return "ply";
  }
  return "?";
}

bool mesh_format_of(std::string_view path, MeshFormat& format) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos) return false;
  std::string extension(path.substr(dot + 1));
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == "off") format = MeshFormat::off;
  else if (extension == "obj") format = MeshFormat::obj;
  else if (extension == "stl") format = MeshFormat::stl;
  else if (extension == "ply") format = MeshFormat::ply;
  else return false;
  return true;
}

MeshFile read_mesh(std::string_view bytes, MeshFormat format, const MeshLimits& limits) {
  MeshFile file;
  if (static_cast<std::int64_t>(bytes.size()) > limits.max_bytes) {
    file.outcome = Outcome::invalid("the file has " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                                    std::to_string(limits.max_bytes));
    return file;
  }
  if (is_blank(bytes)) {
    file.outcome = Outcome::invalid("empty: the file holds no data");
    return file;
  }
  try {
    Outcome header = Outcome::success();
    if (format == MeshFormat::off) header = check_off(bytes, limits);
    if (format == MeshFormat::obj) header = check_obj(bytes);
    if (format == MeshFormat::ply) header = check_ply(bytes);
    if (!header.is_ok()) {
      file.outcome = header;
      return file;
    }
    Soup soup;
    file.outcome = format == MeshFormat::stl ? read_soup<StlPoint>(bytes, format, limits, soup)
                                             : read_soup<Point>(bytes, format, limits, soup);
    if (!file.outcome.is_ok()) return file;
    file.outcome = check_soup(soup, file.mesh.notes);
    if (!file.outcome.is_ok()) return file;
    file.outcome = check_surface(soup, limits, file.mesh);
  } catch (const std::bad_alloc&) {
    file.outcome = Outcome::invalid("out of memory while reading the mesh");
  } catch (const std::exception& e) {
    file.outcome = Outcome::invalid(std::string("the mesh could not be processed: ") + e.what());
  }
  if (!file.outcome.is_ok()) file.mesh = Mesh{};
  return file;
}

MeshFile read_mesh_file(const std::string& path, const MeshLimits& limits) {
  MeshFile file;
  MeshFormat format{};
  if (!mesh_format_of(path, format)) {
    file.outcome = Outcome::invalid("unknown mesh format: the extension must be .off, .obj, .stl or .ply");
    return file;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    file.outcome = Outcome::invalid("cannot open file");
    return file;
  }
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  if (size < 0) {
    file.outcome = Outcome::invalid("cannot read file");
    return file;
  }
  if (size > limits.max_bytes) {
    file.outcome = Outcome::invalid("the file has " + std::to_string(size) + " bytes, more than the limit of " +
                                    std::to_string(limits.max_bytes));
    return file;
  }
  stream.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!stream.read(bytes.data(), size)) {
    file.outcome = Outcome::invalid("cannot read file");
    return file;
  }
  return read_mesh(bytes, format, limits);
}

void scale_mesh(Mesh& mesh, double factor) {
  mesh.vertices *= factor;
  mesh.centre_of_mass *= factor;
  mesh.area *= factor * factor;
  mesh.volume *= factor * factor * factor;
}

}  // namespace pqh::io
