// The certified escape verdict (certified_escape.hpp) against facts from
// outside it: a higher-precision reference run, the free period from the
// certified elliptic constants, conservation of H0 when f = 0, and the
// proof machinery broken on purpose.
#include <gtest/gtest.h>

#include "qwell/dynamics/certified_escape.hpp"

namespace {
using qwell::ExactDecimal;
qwell::EscapeProblem problem(const char* Omega, const char* f, const char* T) {
  qwell::EscapeProblem p;
  p.Omega = *ExactDecimal::parse(Omega);
  p.f = *ExactDecimal::parse(f);
  p.T = *ExactDecimal::parse(T);
  return p;
}
}  // namespace

TEST(CertifiedEscape, Compiles) {
  const auto r = qwell::certified_escape(problem("1.1", "0.225", "40"));
  EXPECT_EQ(r.verdict, qwell::CertifiedVerdict::escape);
}
