// Precision is explicit (issue 23 item 1): a computation is handed its
// Precision, numbers keep the precision they were made with, and what a
// thread's default happens to be outside a computation changes nothing.
// Each test compares against a run made under a different ambient default,
// so a function that still read the default would fail here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "qwell/model/constants.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {
long bits_of(const Interval& x) { return static_cast<long>(mpfi_get_prec(x.backend().data())); }

// The exact endpoints, as MPFR's hexadecimal text: equal strings, equal numbers.
std::string endpoints(const Interval& x) {
  std::string out;
  for (const __mpfr_struct* end : {&x.backend().data()->left, &x.backend().data()->right}) {
    char* text = nullptr;
    mpfr_asprintf(&text, "%Ra ", end);
    out += text;
    mpfr_free_str(text);
  }
  return out + std::to_string(bits_of(x));
}
}  // namespace

TEST(PrecisionContext, BitsAreTheBitsOfEveryNumberMadeUnderIt) {
  for (long asked = 2; asked <= 3000; asked += 7) {
    const Precision p = Precision::of_bits(asked);
    EXPECT_GE(p.bits(), asked);
    const PrecisionScope scope(p);
    EXPECT_EQ(bits_of(Interval(1)), p.bits()) << asked;
    EXPECT_EQ(static_cast<long>(mpfr_get_prec(Real(1).backend().data())), p.bits()) << asked;
  }
  EXPECT_EQ(Precision::for_digits(30).bits(), Precision::of_bits(bits_for_digits(30)).bits());
  EXPECT_EQ(Precision::for_digits(30).digits(), digits_for_bits(Precision::for_digits(30).bits()));
}

TEST(PrecisionContext, ResultsKeepTheirPrecisionOutsideTheirScope) {
  Interval made;
  {
    const PrecisionScope scope(Precision::of_bits(1000));
    made = sqrt(Interval(2));
  }
  const PrecisionScope narrow(Precision::of_bits(64));
  const Interval copied = made;   // copy construction
  Interval assigned(3);           // at 64 bits ...
  assigned = made;                // ... takes the source's precision
  const Interval moved = Interval(made);
  for (const Interval* x : std::vector<const Interval*>{&made, &copied, &assigned, &moved})
    EXPECT_EQ(endpoints(*x), endpoints(made));
  EXPECT_GE(bits_of(copied), 1000);
  // Arithmetic keeps the larger precision of its operands, not the default.
  EXPECT_EQ(bits_of(copied * copied), bits_of(made));
}

TEST(PrecisionContext, TheWellsConstantsDoNotDependOnTheAmbientDefault) {
  for (long digits : {20L, 57L, 300L}) {
    const Precision p = Precision::for_digits(digits);
    const WellParameters at_home = [&] {
      const PrecisionScope scope(p);
      return well_parameters(p);
    }();
    const WellParameters elsewhere = [&] {
      const PrecisionScope scope(Precision::of_bits(5000));
      return well_parameters(p);
    }();
    EXPECT_EQ(bits_of(at_home.beta), p.bits());
    EXPECT_EQ(endpoints(at_home.beta), endpoints(elsewhere.beta)) << digits;
    EXPECT_EQ(endpoints(at_home.alpha), endpoints(elsewhere.alpha)) << digits;
    const PrecisionScope scope(Precision::of_bits(24));
    EXPECT_EQ(endpoints(constant_value(Constant::Omega_star, p)),
              endpoints([&] {
                const PrecisionScope home(p);
                return constant_value(Constant::Omega_star, p);
              }()));
  }
}

TEST(PrecisionContext, TheModelComputesAtItsContextsPrecision) {
  const Precision p = Precision::for_digits(40);
  const WellParameters w = well_parameters(p);
  const Interval Omega = ExactDecimal::parse("1.115")->to_interval(p), f = ExactDecimal::parse("0.219")->to_interval(p);
  const MaximalEnergy at_home = [&] {
    const PrecisionScope scope(p);
    return maximal_transient_energy(Omega, f, w);
  }();
  for (long ambient : {24L, 64L, 4000L}) {
    const PrecisionScope scope(Precision::of_bits(ambient));
    const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
    EXPECT_EQ(endpoints(m.xi), endpoints(at_home.xi)) << ambient;
    EXPECT_EQ(m.mechanism, at_home.mechanism);
  }
}

TEST(PrecisionContext, EvaluationsDoNotDependOnTheAmbientDefault) {
  const std::vector<std::string> calls = {"beta", "f_s(1.184)", "xi_tilde(1.184, 0.25)", "C(0.3, 0.5, 1.1, 0.2)",
                                          "b(7)", "f_esc(1.5)", "xi_jump_mm0(0.3)"};
  for (const std::string& text : calls) {
    const CallResult reference = evaluate_call(parse_call(text), 35);
    for (long ambient : {24L, 3000L}) {
      const PrecisionScope scope(Precision::of_bits(ambient));
      const CallResult r = evaluate_call(parse_call(text), 35);
      EXPECT_EQ(r.value.value, reference.value.value) << text << " " << ambient;
      EXPECT_EQ(r.value.radius, reference.value.radius) << text << " " << ambient;
      EXPECT_EQ(endpoints(r.value.enclosure), endpoints(reference.value.enclosure)) << text << " " << ambient;
      const Precision p = Precision::of_bits(128);
      const auto once = evaluate_once(resolve(parse_call(text)), parse_call(text).args, p);
      const auto home = [&] {
        const PrecisionScope at(p);
        return evaluate_once(resolve(parse_call(text)), parse_call(text).args, p);
      }();
      ASSERT_EQ(once.has_value(), home.has_value()) << text;
      if (once) {
        EXPECT_EQ(endpoints(once->value), endpoints(home->value)) << text;
      }
    }
  }
}

}  // namespace qwell
