#include "qwell/precision/certified_root.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

Interval at_precision(const Interval& x, long bits) {
  Interval r = x;
  mpfi_round_prec(r.backend().data(), static_cast<mpfr_prec_t>(bits));
  return r;
}

namespace {

const mpfr_t& lo_of(const Interval& x) { return reinterpret_cast<const mpfr_t&>(x.backend().data()->left); }
const mpfr_t& hi_of(const Interval& x) { return reinterpret_cast<const mpfr_t&>(x.backend().data()->right); }

// +1 or -1 when every point of v has that sign, 0 when v contains 0.
int strict_sign(const Interval& v) {
  if (mpfr_sgn(lo_of(v)) > 0) return 1;
  if (mpfr_sgn(hi_of(v)) < 0) return -1;
  return 0;
}

bool strictly_inside(const Interval& inner, const Interval& outer) {
  return mpfr_cmp(lo_of(inner), lo_of(outer)) > 0 && mpfr_cmp(hi_of(inner), hi_of(outer)) < 0;
}

// |x| * 2^-k for the magnitude of an interval endpoint: the scale of a step.
Real scaled(const mpfr_t& x, long k) {
  Real r;
  mpfr_set_prec(r.backend().data(), mpfr_get_prec(x));
  mpfr_abs(r.backend().data(), x, MPFR_RNDU);
  mpfr_mul_2si(r.backend().data(), r.backend().data(), -k, MPFR_RNDU);
  return r;
}

Real endpoint(const mpfr_t& x) {
  Real r;
  mpfr_set_prec(r.backend().data(), mpfr_get_prec(x));
  mpfr_set(r.backend().data(), x, MPFR_RNDN);  // exact: same precision
  return r;
}

// Width of x relative to its magnitude, as a binary exponent (-inf ~ point).
long relative_width_exponent(const Interval& x) {
  Real w;
  mpfr_set_prec(w.backend().data(), 64);
  mpfi_diam(w.backend().data(), x.backend().data());
  if (mpfr_zero_p(w.backend().data())) return -(1L << 40);
  return static_cast<long>(mpfr_get_exp(w.backend().data()));
}

// Binary exponent of the width of x relative to its magnitude.
long relative_exponent(const Interval& x) {
  const long w = relative_width_exponent(x);
  const mpfr_t& big = mpfr_cmpabs(lo_of(x), hi_of(x)) > 0 ? lo_of(x) : hi_of(x);
  if (mpfr_zero_p(big)) return w;
  return w - static_cast<long>(mpfr_get_exp(big));
}

struct Search {
  const BitsFunction& g;
  const BitsFunction& dg;
  const char* what;
  long bits;
  // Slope and quotient at the precision the step needs: N(Y) = m - g(m)/g'(Y)
  // with |g(m)/g'(Y)| ~ width(Y), so the quotient needs only
  // bits - log2(|m|/width(Y)) bits of its own for the step to be as tight as
  // at full precision (the residual g(m) is still evaluated at `bits`).
  // Outward rounding at any precision keeps N(Y) an enclosure.
  // Never below 128 bits, nor above the working precision.
  long slope_bits(const Interval& y) const { return std::min(bits, std::max(128L, bits + relative_exponent(y) + 64)); }

  // An enclosure of g' over y, at slope_bits(y).
  Interval slope_of(const Interval& y) const {
    const long low = slope_bits(y);
    if (low == bits) return dg(y, bits);
    PrecisionScope scope(low);
    return dg(at_precision(y, low), low);
  }

  // N(Y) = m - g(m) / slope, the quotient at the slope's precision.
  Interval newton(const Real& m, const Interval& slope) const {
    const Interval residual = g(point(m), bits);
    const auto low = static_cast<long>(mpfi_get_prec(slope.backend().data()));
    if (low >= bits) return point(m) - residual / slope;
    Interval quotient;
    {
      PrecisionScope scope(low);
      quotient = at_precision(residual, low) / slope;
    }
    return point(m) - quotient;
  }

  int sign_at(const Real& x) const { return strict_sign(g(point(x), bits)); }

  // A split point of [lo, hi]: geometric where the bracket spans many
  // binades (an exponential search from 0), arithmetic otherwise.
  Real split(const Interval& x, long& zero_search) const {
    const mpfr_t& lo = lo_of(x);
    const mpfr_t& hi = hi_of(x);
    if (mpfr_sgn(lo) == 0 && mpfr_sgn(hi) > 0) {
      zero_search = std::min(2 * zero_search, 1L << 24);
      return scaled(hi, zero_search);
    }
    if (mpfr_sgn(lo) > 0 && mpfr_get_exp(hi) - mpfr_get_exp(lo) > 4) {
      // 2^((e_lo + e_hi) / 2): the geometric mean to within a factor 2.
      Real m;
      mpfr_set_prec(m.backend().data(), static_cast<mpfr_prec_t>(bits));
      mpfr_set_ui_2exp(m.backend().data(), 1, (mpfr_get_exp(lo) + mpfr_get_exp(hi)) / 2, MPFR_RNDN);
      return m;
    }
    return midpoint(x);
  }

  // Narrows x, which contains a root, by interval Newton steps where g' has
  // a sign and by bisection elsewhere. Every step keeps every root of x.
  Interval narrow(Interval x, int sign_lo) const {
    long zero_search = 1;
    // Probes from 0 that land above the root: each such probe restarts the
    // exponential search from the new upper end (hi / 4, hi / 16, ...), a
    // search in steps of two bits. After kRestartedProbes of them the root is
    // more than 2^64 below where the bracket began, and the search keeps
    // doubling instead (2^-2, 2^-4, 2^-8, ... of the upper end), so a root
    // 10^-50000 below its bracket's end is reached in tens of probes rather
    // than hundreds of thousands.
    constexpr long kRestartedProbes = 32;
    long restarts = 0;
    for (int iteration = 0; iteration < 20000; ++iteration) {
      const long before = relative_width_exponent(x);
      // At the working precision; never while x still reaches 0, where the
      // width is absolute (mpfi_diam) and says nothing of a root 10^-3000
      // below x's upper end: stopping there left [0, 1e-1952] to the proof.
      if (before < 8 - bits && mpfr_sgn(lo_of(x)) * mpfr_sgn(hi_of(x)) > 0) return x;
      const Interval slope = slope_of(x);
      if (strict_sign(slope) != 0) {
        const Real m = midpoint(x);
        Interval n = newton(m, slope);
        Interval next;
        mpfi_intersect(next.backend().data(), n.backend().data(), x.backend().data());
        // N(x) holds every root in x, and x holds one (a proved sign change of
        // a continuous g, kept by every step): empty means g or g' is not an
        // enclosure. A bug, which more bits would only hide.
        if (mpfi_is_empty(next.backend().data()))
          throw std::logic_error(std::string("certified_root: an empty interval Newton step for ") + what +
                                 " (g or its derivative is not an enclosure)");
        x = next;
        if (relative_width_exponent(x) < before) continue;  // at least halved: Newton is converging
      }
      // g' undecided on x, or Newton too slow while g' varies much over x.
      const Real m = split(x, zero_search);
      const int s = sign_at(m);
      if (s == 0) return x;  // m is a root to within rounding: the proof decides
      x = s == sign_lo ? from_bounds(m, endpoint(hi_of(x))) : from_bounds(endpoint(lo_of(x)), m);
      if (s != sign_lo && ++restarts <= kRestartedProbes) zero_search = 1;
    }
    return x;
  }

  // Existence and uniqueness: an epsilon-inflated Y with N(Y) inside Y;
  // nothing when this precision cannot show it.
  std::optional<Interval> prove(const Interval& x) const {
    for (long k = 0; k < 4; ++k) {
      Real w;
      mpfr_set_prec(w.backend().data(), 64);
      mpfi_diam_abs(w.backend().data(), x.backend().data());
      const Real magnitude = scaled(mpfr_cmpabs(lo_of(x), hi_of(x)) > 0 ? lo_of(x) : hi_of(x), bits - 4 - 8 * k);
      Real inflate = w > magnitude ? w : magnitude;
      mpfr_mul_2si(inflate.backend().data(), inflate.backend().data(), 4 * k, MPFR_RNDU);
      Interval y = ball(midpoint(x), Real(inflate + w));
      const Interval slope = slope_of(y);
      if (strict_sign(slope) == 0) continue;
      const Real m = midpoint(y);
      Interval n = newton(m, slope);
      if (strictly_inside(n, y)) return n;
    }
    return std::nullopt;
  }
};

}  // namespace

EnclosureOutcome certified_root_outcome(const BitsFunction& g, const BitsFunction& dg, const Interval& bracket,
                                        const char* what, const Precision& precision) {
  try {
    const long target = precision.bits();
    Interval x = bracket;
    int sign_lo = 0;  // the sign of g left of the root, once the bracket's ends decide it
    // The precision ladder: target / 2^k down to 64 bits, so the last-but-one
    // level has half the bits (a doubling ladder can end at 262144 then 332264
    // bits: two levels of nearly full cost); at 64 bits or less, one level.
    std::vector<long> ladder;
    for (long b = target; b > 64; b = (b + 1) / 2) ladder.push_back(b);
    if (ladder.empty()) ladder.push_back(target);
    std::reverse(ladder.begin(), ladder.end());
    for (std::size_t level_index = 0; level_index < ladder.size(); ++level_index) {
      const long bits = ladder[level_index];
      PrecisionScope scope(bits);
      // Slopes and quotients run at the precision each step needs.
      const Search search{g, dg, what, bits};
      Interval level = at_precision(x, bits);
      if (sign_lo == 0) {
        // At the bracket's own ends (exact points; `level` is rounded outward):
        // a decided sign is proved there, and no precision changes it.
        const int at_lo = search.sign_at(endpoint(lo_of(bracket)));
        const int at_hi = search.sign_at(endpoint(hi_of(bracket)));
        if (at_lo != 0 && at_lo == at_hi)
          return EnclosureOutcome::refuted(std::string("no sign change of ") + what + " across its bracket");
        if (at_lo == 0 || at_hi == 0) {
          // An end too close to a root to tell at this precision: try the next.
          if (bits == target) return EnclosureOutcome::needs_more_bits(std::string("cannot yet bracket ") + what);
          continue;
        }
        sign_lo = at_lo;
      }
      // Every step of narrow keeps the root, so the next level starts from x.
      // The last level proves straight from the previous level's enclosure
      // when it is already narrow (one full-precision residual instead of
      // narrowing first).
      if (bits == target && level_index > 0 && relative_exponent(level) < 64 - bits / 2) {
        if (auto proved = search.prove(level); proved && relative_exponent(*proved) < 32 - bits)
          return EnclosureOutcome::enclosed(*proved);
        // Not proved, or proved too wide to pin the root to the working
        // precision: narrow at full precision first.
      }
      x = search.narrow(level, sign_lo);
      if (bits == target) {
        if (auto proved = search.prove(x)) return EnclosureOutcome::enclosed(*proved);
        return EnclosureOutcome::needs_more_bits(std::string("cannot yet prove a unique root of ") + what);
      }
    }
  } catch (const PrecisionTooLow& e) {  // from g or dg: the same outcome
    return EnclosureOutcome::needs_more_bits(e.what());
  }
  throw std::logic_error("certified_root: the ladder ends below the working precision");
}

Interval certified_root(const BitsFunction& g, const BitsFunction& dg, const Interval& bracket, const char* what,
                        const Precision& precision) {
  const EnclosureOutcome root = certified_root_outcome(g, dg, bracket, what, precision);
  if (root.kind() == EnclosureOutcome::Kind::refuted)
    throw std::logic_error("certified_root: " + root.reason() + " (the caller's bracket is wrong: a bug)");
  return root.value();
}

}  // namespace qwell
