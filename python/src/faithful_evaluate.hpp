// qwell.evaluate: one catalogue function at many points, each result a
// faithful double. "Faithful": the returned double is one of the two doubles
// bracketing the true value at the exact input (the true value itself when it
// is a double), proved from a certified enclosure [lo, hi]: MPFR rounds both
// endpoints down and up to double, and only when both give the same pair
// (RD(lo) = RD(hi) and RU(lo) = RU(hi)) does every point of the enclosure
// have that pair, so the true value does. No double tolerance anywhere.
//
// The fast path is the 64-bit first pass of `qwell check` (evaluate_once, and
// for xi_tilde at binary inputs maximal_transient_energy_from_seed on the
// exact intervals); only the elements it does not decide are escalated to the
// certify loop's precision schedule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "qwell/model/function_catalogue.hpp"

namespace qwell::python {

// Why an element is (or is not) a number; the status array of evaluate.
enum class ElementStatus : std::int8_t {
  faithful = 0,        // proved faithful
  not_certified = 1,   // the precision budget did not decide it (NaN)
  outside_domain = 2,  // an argument outside the function's domain (NaN)
  not_finite = 3,      // an argument is NaN or infinite (NaN)
};

// The exact value of a finite double as an exact decimal (m * 5^k * 10^-k):
// 0.1 is 0.1000000000000000055511151231257827021181583404541015625.
ExactDecimal exact_decimal_of(double x);

// Arguments column by column, each of length n (already broadcast), either
// doubles (taken at their exact binary value) or exact decimals.
struct Columns {
  std::vector<const double*> doubles;                   // one per argument, or empty
  std::vector<const std::vector<ExactDecimal>*> decimals;  // one per argument, or empty
  std::size_t n = 0;
};

// Fills out[i], status[i] for i < n. `threads` >= 1 contiguous slices, one
// std::thread each (the library's precision is per thread). Call without the
// GIL. Throws std::runtime_error for an internal error met in any slice.
void evaluate_faithfully(const FunctionSpec& spec, const Columns& columns, double* out, std::int8_t* status,
                         int threads);

}  // namespace qwell::python
