// What each format's header and records promise, checked on the bytes before CGAL reads them:
// CGAL's scanners trust counts, indices and colours that a damaged or hostile file gets wrong.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "mesh_detail.h"

namespace pqh::io::detail {
namespace {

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

// OFF's records, line by line as CGAL's scanner reads them. CGAL reads every entry as a double and
// casts indices to size_t and colours to unsigned char, which is undefined for negative or huge
// values, so each face index must be an integer in [0, vertices) and each colour an integer in
// [0, 255] or a fraction in [0, 1].
Outcome check_off_records(std::string_view bytes, std::size_t position, const std::string& keyword,
                          std::int64_t vertices, std::int64_t faces, const MeshLimits& limits) {
  const bool homogeneous = keyword.find('4') != std::string::npos;
  const bool normals = keyword.find('N') != std::string::npos;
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
      // CGAL's layout: x y z [w], then a normal of as many entries, then the colour.
      const std::size_t coordinates = homogeneous ? 4 : 3;
      const std::size_t colours = coordinates + (normals ? coordinates : 0);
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
  // Past the end of the file CGAL's scanner still reads the records the header announces: for a
  // vertex it never read, it takes the colour and texture from an empty line's entries.
  if (record < vertices) {
    return Outcome::invalid("the file ends after " + std::to_string(record) + " of the " + std::to_string(vertices) +
                            " vertices its OFF header announces");
  }
  if (record < vertices + faces) {
    return Outcome::invalid("the file ends after " + std::to_string(record - vertices) + " of the " +
                            std::to_string(faces) + " faces its OFF header announces");
  }
  return Outcome::success();
}

}  // namespace

std::size_t skip_blanks_and_comments(std::string_view text, std::size_t i) {
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text[i] == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      break;
    }
  }
  return i;
}

bool find_off_keyword(std::string_view text, std::size_t& start, std::size_t& end) {
  start = skip_blanks_and_comments(text, 0);
  std::size_t i = start;
  while (i < text.size() && std::isalnum(static_cast<unsigned char>(text[i]))) ++i;
  const std::size_t off = text.substr(start, i - start).find("OFF");
  if (off == std::string_view::npos) return false;
  end = start + off + 3;
  return true;
}

// OFF's header counts: CGAL's header reader turns nv + nf into an int estimate of half-edges and
// doubles the edge count in int, so counts beyond the limits are refused before it reads them.
// Binary OFF is refused (its records need a binary scanner of their own), and so is n-dimensional OFF.
Outcome check_off(std::string_view bytes, const MeshLimits& limits) {
  std::size_t start = 0, i = 0;
  if (!find_off_keyword(bytes, start, i)) return Outcome::invalid("not an OFF file: it does not start with the OFF keyword");
  const std::string keyword(bytes.substr(start, i - start));
  if (keyword.find('n') != std::string::npos) return Outcome::invalid("n-dimensional OFF (nOFF) is not supported");
  // CGAL's scanner finds texture coordinates from the colour's place: after it, where the OFF
  // format puts them, only with a colour, and at an index it never set without one.
  if (keyword.find("ST") != std::string::npos) {
    return Outcome::invalid("OFF with texture coordinates (" + keyword + ") is not supported");
  }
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
      if (i >= bytes.size() || bytes[i] == '\n' || bytes[i] == '\r' || bytes[i] == '#') i = skip_blanks_and_comments(bytes, i);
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
  // CGAL reads the colours of vertices and faces when each channel has a uchar property under its
  // long or short name (red or r, ...), and then all three under the names red's kind picked,
  // through a null pointer for a channel of another type under that name. So every property of a
  // colour's name there must be a uchar.
  const auto colour_ok = [&](const std::string& name, const std::string& kind) {
    static const char* const kColours[] = {"red", "green", "blue", "r", "g", "b"};
    const bool read = element == "vertex" || element == "vertices" || element == "face" || element == "faces";
    return !read || std::find(std::begin(kColours), std::end(kColours), name) == std::end(kColours) ||
           kind == "uchar" || kind == "uint8";
  };
  while (std::getline(header, line)) {
    ++number;
    // CGAL reads line 2 as the format line whatever it holds, so an end_header, element or
    // property there is not one for CGAL either.
    if (number == 2) continue;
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
        // CGAL takes a coordinate from the first property of its name, as a number, whatever it is.
        std::string index_type;
        std::string name;
        words >> index_type >> name;
        if ((element == "vertex" || element == "vertices") && (name == "x" || name == "y" || name == "z")) {
          return Outcome::invalid("PLY header line " + std::to_string(number) + ": vertex coordinate " + name +
                                  " is a list (a scalar float or double needed)");
        }
        if (!colour_ok(name, kind)) {
          return Outcome::invalid("PLY header line " + std::to_string(number) + ": colour " + name +
                                  " is a list (a uchar needed)");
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
        if (!colour_ok(name, kind)) {
          return Outcome::invalid("PLY header line " + std::to_string(number) + ": colour " + name + " has type '" +
                                  kind + "' (uchar needed)");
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

}  // namespace pqh::io::detail
