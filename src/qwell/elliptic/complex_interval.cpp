#include "qwell/elliptic/complex_interval.hpp"

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

ComplexInterval operator+(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re + b.re, a.im + b.im};
}
ComplexInterval operator-(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re - b.re, a.im - b.im};
}
ComplexInterval operator*(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
ComplexInterval operator*(const Interval& a, const ComplexInterval& b) { return {a * b.re, a * b.im}; }
ComplexInterval operator/(const ComplexInterval& a, const ComplexInterval& b) {
  Interval d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
ComplexInterval operator/(const ComplexInterval& a, const Interval& b) { return {a.re / b, a.im / b}; }

ComplexInterval exp(const ComplexInterval& z) {
  Interval m = exp_ball(z.re);
  return {m * cos(z.im), m * sin(z.im)};
}

Interval abs(const ComplexInterval& z) { return sqrt(z.re * z.re + z.im * z.im); }

}  // namespace qwell
