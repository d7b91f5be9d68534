// The Python-side value types: Certified (an enclosure proved to contain the
// true value, with its correctly rounded decimal) and Converged (a reference
// computation's decimal, to the digits two runs agree on).
#pragma once

#include <cmath>
#include <string>

#include "qwell/precision/certify.hpp"

namespace qwell::python {

struct Certified {
  std::string value;   // correctly rounded to `digits` significant digits iff certified
  std::string radius;  // the true value lies in [value - radius, value + radius]
  long digits = 0;
  bool certified = false;
  std::string reason;     // why not certified, when not
  std::string mechanism;  // xi_tilde, f_esc, ...: the mechanism that sets it ("" where none)
  bool escaped = false;
  std::string lower, upper;  // the enclosure's bounds, rounded outward to 20 digits ("" if none)
  double nearest = std::nan("");  // the nearest double to the true value, when the enclosure decides it
  std::string repr() const;
};

// From a certify() result: the nearest double is decided from its enclosure.
Certified certified_from(const CertifiedValue& v, long digits);

// An enclosure in hand (an escape proof's t_escape, max |q|): as many correct
// digits as it decides (at most 20), correctly rounded, with its radius.
Certified certified_enclosure(const Interval& x);

struct Converged {
  std::string value;  // the decimal two runs agree on
  long digits = 0;    // the digits they agree on
  double number = std::nan("");
  std::string repr() const { return "Converged('" + value + "', digits=" + std::to_string(digits) + ")"; }
};

}  // namespace qwell::python
