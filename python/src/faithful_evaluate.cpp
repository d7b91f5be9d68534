#include "faithful_evaluate.hpp"

#include <gmp.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "qwell/model/constants.hpp"
#include "qwell/model/maximal_energy_first_pass.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::python {

ExactDecimal exact_decimal_of(double x) {
  if (x == 0) return *ExactDecimal::parse("0");
  int e = 0;
  const double m = std::frexp(std::fabs(x), &e);  // |x| = m 2^e, m in [1/2, 1)
  auto M = static_cast<std::uint64_t>(std::ldexp(m, 53));  // exact: 53 bits
  e -= 53;
  while ((M & 1) == 0) {
    M >>= 1;
    ++e;
  }
  mpz_t t;
  mpz_init_set_ui(t, M);
  std::string text = x < 0 ? "-" : "";
  if (e >= 0) {
    mpz_mul_2exp(t, t, static_cast<mp_bitcnt_t>(e));
  } else {
    // M 2^-k = M 5^k 10^-k: exactly k decimals.
    mpz_t five;
    mpz_init(five);
    mpz_ui_pow_ui(five, 5, static_cast<unsigned long>(-e));
    mpz_mul(t, t, five);
    mpz_clear(five);
  }
  std::vector<char> buffer(mpz_sizeinbase(t, 10) + 2);
  text += mpz_get_str(buffer.data(), 10, t);
  mpz_clear(t);
  if (e < 0) text += "e" + std::to_string(e);
  return *ExactDecimal::parse(text);
}

namespace {

// The faithful double of every point of x, or nothing when x holds points with different pairs.
std::optional<double> faithful_double(const Interval& x) {
  const auto* v = x.backend().data();
  if (mpfr_nan_p(&v->left) || mpfr_nan_p(&v->right)) return std::nullopt;
  const double down_lo = mpfr_get_d(&v->left, MPFR_RNDD), down_hi = mpfr_get_d(&v->right, MPFR_RNDD);
  const double up_lo = mpfr_get_d(&v->left, MPFR_RNDU), up_hi = mpfr_get_d(&v->right, MPFR_RNDU);
  if (down_lo != down_hi || up_lo != up_hi) return std::nullopt;
  // One of the pair: the nearest double to lo (the nearest to the true value whenever hi's agrees).
  return mpfr_get_d(&v->left, MPFR_RNDN);
}

struct Element {
  double value = std::nan("");
  ElementStatus status = ElementStatus::not_certified;
};

// The certify loop's schedule (certify.cpp) with the faithful-double test instead of a decimal rounding.
Element escalate(const FunctionSpec& spec, const std::vector<ExactDecimal>& args) {
  long bits = bits_for_digits(17);
  for (int attempt = 0; attempt < kPrecisionAttempts; ++attempt) {
    const PrecisionScope scope(Precision::of_bits(bits));
    try {
      if (auto d = faithful_double(spec.evaluate(args, scope.precision()).value)) return {*d, ElementStatus::faithful};
    } catch (const PrecisionTooLow&) {
    } catch (const RoutesDisagree&) {
      return {};
    }
    bits += 32L << (2 * attempt + 1);
  }
  return {};
}

bool is_xi_tilde(const FunctionSpec& spec) { return spec.name == "xi_tilde" && spec.params.size() == 2; }

void evaluate_slice(const FunctionSpec& spec, const Columns& c, std::size_t begin, std::size_t end, double* out,
                    std::int8_t* status) {
  const std::size_t arity = spec.params.size();
  const bool binary = !c.doubles.empty();
  const bool interval_first_pass = binary && is_xi_tilde(spec);
  std::vector<ExactDecimal> args(arity, *ExactDecimal::parse("0"));
  std::vector<double> point(arity);
  const PrecisionScope first_pass_scope(Precision::of_bits(64));  // the first pass of `qwell check`
  Interval Omega, f;
  const WellParameters w = well_parameters(first_pass_scope.precision());  // once per slice
  auto fail = [&](std::size_t i, ElementStatus why) {
    out[i] = std::nan("");
    status[i] = static_cast<std::int8_t>(why);
  };
  for (std::size_t i = begin; i < end; ++i) {
    std::optional<double> fast;
    if (binary) {
      bool finite = true;
      for (std::size_t a = 0; a < arity; ++a) finite = finite && std::isfinite(point[a] = c.doubles[a][i]);
      if (!finite) {
        fail(i, ElementStatus::not_finite);
        continue;
      }
      // The catalogue's domain rules at the exact doubles (the same as validate's).
      if (!spec.in_domain_binary(point)) {
        fail(i, ElementStatus::outside_domain);
        continue;
      }
      if (interval_first_pass) {
        // The exact doubles, exactly (53 bits fit in 64).
        mpfi_set_d(Omega.backend().data(), point[0]);
        mpfi_set_d(f.backend().data(), point[1]);
        try {
          if (auto m = maximal_transient_energy_from_seed(Omega, f, w)) fast = faithful_double(m->xi);
        } catch (const std::domain_error&) {
          // undecided here: the full path reports a domain rule the validator missed
        } catch (const std::logic_error&) {
          throw;  // a broken invariant is a bug, reported, never an undecided first pass
        } catch (const std::exception&) {
          // undecided here: the full path decides or reports it
        }
        if (fast) {
          out[i] = *fast;
          status[i] = static_cast<std::int8_t>(ElementStatus::faithful);
          continue;
        }
      }
      for (std::size_t a = 0; a < arity; ++a) args[a] = exact_decimal_of(point[a]);
    } else {
      for (std::size_t a = 0; a < arity; ++a) args[a] = (*c.decimals[a])[i];
      try {
        spec.validate(args);
      } catch (const ExpressionError&) {
        fail(i, ElementStatus::outside_domain);
        continue;
      }
    }
    if (!interval_first_pass)
      if (auto first = evaluate_once(spec, args, first_pass_scope.precision())) fast = faithful_double(first->value);
    const Element e = fast ? Element{*fast, ElementStatus::faithful} : escalate(spec, args);
    out[i] = e.value;
    status[i] = static_cast<std::int8_t>(e.status);
  }
}

}  // namespace

void evaluate_faithfully(const FunctionSpec& spec, const Columns& columns, double* out, std::int8_t* status,
                         int threads) {
  const std::size_t n = columns.n;
  const std::size_t slices = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads), n));
  std::mutex failure_mutex;
  std::string failure;
  auto run = [&](std::size_t k) {
    try {
      evaluate_slice(spec, columns, k * n / slices, (k + 1) * n / slices, out, status);
    } catch (const std::exception& e) {
      std::lock_guard lock(failure_mutex);
      if (failure.empty()) failure = spec.signature() + ": " + e.what();
    }
  };
  if (slices == 1) {
    run(0);
  } else {
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < slices; ++k) workers.emplace_back(run, k);
    for (auto& w : workers) w.join();
  }
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace qwell::python
