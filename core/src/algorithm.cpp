#include "pqh/quality.h"

namespace pqh {

std::string_view to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::quickhull: return "quickhull";
    case Algorithm::pqh: return "pqh";
    case Algorithm::pqh_heap: return "pqh-heap";
    case Algorithm::pqh_fast: return "pqh-fast";
    case Algorithm::qhull: return "qhull";
  }
  return "unknown";
}

bool parse_algorithm(std::string_view name, Algorithm& algorithm) {
  for (Algorithm a : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast,
                      Algorithm::qhull}) {
    if (name == to_string(a)) {
      algorithm = a;
      return true;
    }
  }
  return false;
}

}  // namespace pqh
