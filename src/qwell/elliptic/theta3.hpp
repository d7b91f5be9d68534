// Jacobi's theta_3(q) = 1 + 2 sum_{n>=1} q^(n^2) for a real nome 0 < q <= 1/2.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// Enclosure of theta_3(q). The sum stops at the first n whose term is below
// 2^-(bits+8); the tail is bounded rigorously by
//   sum_{n>N} q^(n^2) <= q^((N+1)^2) / (1 - q^(2N+3)) <= 2 q^((N+1)^2)   (q <= 1/2)
// and added as [0, 2*2*q^((N+1)^2)]. One upward-rounded product chain with its
// relative error tracked gives both bounds. Later terms are computed at the lower
// precision their size allows, so the cost is about 2/3 of the full-precision
// product count. Throws std::domain_error unless 0 < q <= 1/2.
Interval theta3(const Interval& q);

}  // namespace qwell
