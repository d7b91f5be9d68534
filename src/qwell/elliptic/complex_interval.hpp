// Rectangular complex intervals: enough arithmetic for the complex nome of the
// modulus k = i (A.5). Every operation encloses the exact complex result.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

struct ComplexInterval {
  Interval re;
  Interval im;
};

ComplexInterval operator+(const ComplexInterval& a, const ComplexInterval& b);
ComplexInterval operator-(const ComplexInterval& a, const ComplexInterval& b);
ComplexInterval operator*(const ComplexInterval& a, const ComplexInterval& b);
ComplexInterval operator*(const Interval& a, const ComplexInterval& b);
ComplexInterval operator/(const ComplexInterval& a, const ComplexInterval& b);
ComplexInterval operator/(const ComplexInterval& a, const Interval& b);
// exp(x + iy) = e^x (cos y + i sin y).
ComplexInterval exp(const ComplexInterval& z);
// |z| = sqrt(re^2 + im^2).
Interval abs(const ComplexInterval& z);

}  // namespace qwell
