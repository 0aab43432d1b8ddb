#pragma once
// The core's kernels are templates on the dimension, so that their loops over coordinates unroll;
// with_dimension() picks the instance for a run-time d.

namespace pqh {

/// f.template operator()<D>() with D = d for 2 <= d <= 7, and D = 8 otherwise (validation keeps d
/// within 2..8 before any kernel runs).
template <class F>
decltype(auto) with_dimension(int d, F&& f) {
  switch (d) {
    case 2: return f.template operator()<2>();
    case 3: return f.template operator()<3>();
    case 4: return f.template operator()<4>();
    case 5: return f.template operator()<5>();
    case 6: return f.template operator()<6>();
    case 7: return f.template operator()<7>();
    default: return f.template operator()<8>();
  }
}

}  // namespace pqh
