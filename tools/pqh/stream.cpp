// A stream of point sets: qhull-format sets back to back in one text (`pqh quality --stream`),
// e.g. `for s in 1 2 3; do rbox 100 D6 t$s; done | pqh quality --stream -`.
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string_view>

#include "cli.h"

namespace pqh::cli {
namespace {

bool blank(std::string_view line) {
  for (char c : line) {
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// The count line of a set, or -1 when it is not a plain non-negative integer (parse_qhull then
// names the problem).
long long count_of(std::string_view line) {
  std::string text(line);
  char* end = nullptr;
  errno = 0;
  const long long count = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || errno != 0 || count < 0) return -1;
  for (; *end != '\0'; ++end) {
    if (!std::isspace(static_cast<unsigned char>(*end))) return -1;
  }
  return count;
}

}  // namespace

std::vector<Input> load_stream(const std::string& path) {
  const std::string text = read_text(path);
  // Line starts, so that a set is a contiguous slice of the text.
  std::vector<std::size_t> starts;
  for (std::size_t at = 0; at < text.size();) {
    starts.push_back(at);
    const std::size_t newline = text.find('\n', at);
    at = newline == std::string::npos ? text.size() : newline + 1;
  }
  const auto line = [&](std::size_t k) {
    const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : text.size();
    return std::string_view(text).substr(starts[k], end - starts[k]);
  };
  std::vector<Input> sets;
  std::size_t k = 0;
  while (true) {
    while (k < starts.size() && blank(line(k))) ++k;
    if (k == starts.size()) break;
    const std::size_t header = k++;
    while (k < starts.size() && blank(line(k))) ++k;
    long long remaining = k < starts.size() ? count_of(line(k)) : -1;
    if (k < starts.size()) ++k;
    // The set's points: the next `count` non-blank lines (all that is left when there are fewer).
    while (remaining > 0 && k < starts.size()) {
      if (!blank(line(k))) --remaining;
      ++k;
    }
    const std::size_t end = k < starts.size() ? starts[k] : text.size();
    const std::string name = path + ": set " + std::to_string(sets.size() + 1) + " (line " + std::to_string(header + 1) + ")";
    PointFile file = parse_qhull(std::string_view(text).substr(starts[header], end - starts[header]));
    if (!file.outcome.is_ok()) throw InputError(name + ": " + file.outcome.message);
    sets.push_back({name, std::move(file.points)});
  }
  if (sets.empty()) throw InputError(path + ": the stream holds no point set");
  return sets;
}

}  // namespace pqh::cli
