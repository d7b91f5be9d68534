#include "qwell/model/free_orbit.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <utility>

#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

// Taylor coefficients of (q, p) for q' = p, p' = -4 q^3 about a point.
struct Taylor {
  std::vector<Real> q, p;
  Taylor(const Real& q0, const Real& p0, int order) : q(order + 1), p(order + 1) {
    std::vector<Real> square(order + 1);
    q[0] = q0;
    p[0] = p0;
    for (int k = 0; k < order; ++k) {
      Real s = 0, c = 0;
      for (int i = 0; i <= k; ++i) s += q[i] * q[k - i];
      square[k] = s;
      for (int i = 0; i <= k; ++i) c += square[i] * q[k - i];
      q[k + 1] = p[k] / (k + 1);
      p[k + 1] = -4 * c / (k + 1);
    }
  }
  static Real horner(const std::vector<Real>& c, const Real& h) {
    Real v = 0;
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * h + *it;
    return v;
  }
  static Real horner_derivative(const std::vector<Real>& c, const Real& h) {
    Real v = 0;
    for (std::size_t k = c.size() - 1; k >= 1; --k) v = v * h + c[k] * static_cast<long>(k);
    return v;
  }
};

FreeOrbitSpectrum integrate_free_orbit(long digits, long harmonics);

}  // namespace

FreeOrbitSpectrum free_orbit_spectrum(long digits, long harmonics) {
  // Several routes ask for the same orbit; integrate it once per request. The
  // constants engine computes routes on several threads (constants --threads),
  // so the cache is locked; the integration is deterministic, so which thread
  // computes an entry does not matter.
  static std::mutex mutex;
  static std::map<std::pair<long, long>, FreeOrbitSpectrum> cache;
  const auto key = std::make_pair(digits, harmonics);
  std::lock_guard lock(mutex);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  FreeOrbitSpectrum s = integrate_free_orbit(digits, harmonics);
  cache.emplace(key, s);
  return s;
}

namespace {
FreeOrbitSpectrum integrate_free_orbit(long digits, long harmonics) {
  const long bits = bits_for_digits(digits + 15);
  PrecisionScope scope(bits);
  const Real pi = boost::math::constants::pi<Real>();
  // The orbit's nearest complex singularity is about 0.9 from the real axis;
  // steps of at most 0.03 gain about 1.5 digits per Taylor order.
  long samples = 128;
  while (samples < 4 * (2 * harmonics + 1)) samples *= 2;
  const int order = static_cast<int>(static_cast<double>(digits + 25) / 1.4) + 6;

  // Quarter period: advance until p changes sign, then solve p(t) = 0 on the
  // last step's Taylor polynomial with Boost's Newton iteration.
  Real q = 0, p = sqrt(Real(2)), t = 0;
  const Real h = Real(1) / 32;
  Real quarter;
  for (;;) {
    Taylor step(q, p, order);
    Real p_next = Taylor::horner(step.p, h);
    if (p_next <= 0) {
      auto f = [&](const Real& s) -> std::pair<Real, Real> {
        return {Taylor::horner(step.p, s), Taylor::horner_derivative(step.p, s)};
      };
      std::uintmax_t iterations = 200;
      Real s = boost::math::tools::newton_raphson_iterate(f, Real(h / 2), Real(0), h,
                                                         static_cast<int>(bits - 8), iterations);
      quarter = t + s;
      break;
    }
    q = Taylor::horner(step.q, h);
    p = p_next;
    t += h;
  }

  FreeOrbitSpectrum out;
  out.digits = digits;
  out.period = 4 * quarter;
  const Real dt = out.period / samples;
  std::vector<Real> values(static_cast<std::size_t>(samples));
  q = 0;
  p = sqrt(Real(2));
  for (long j = 0; j < samples; ++j) {
    values[static_cast<std::size_t>(j)] = q;
    Taylor step(q, p, order);
    q = Taylor::horner(step.q, dt);
    p = Taylor::horner(step.p, dt);
  }
  auto dft = [&](long k, bool sine) {
    Real sum = 0;
    for (long j = 0; j < samples; ++j) {
      const Real angle = 2 * pi * ((k * j) % samples) / samples;
      sum += values[static_cast<std::size_t>(j)] * (sine ? sin(angle) : cos(angle));
    }
    return Real((k == 0 ? 1 : 2) * sum / samples);
  };
  out.largest_other = 0;
  for (long k = 0; k <= 2 * harmonics; ++k) {
    if (k % 2 == 1) out.coefficients.push_back(dft(k, true));
    Real other = abs(dft(k, false));
    if (k % 2 == 0 && k > 0) other = std::max(other, Real(abs(dft(k, true))));
    out.largest_other = std::max(out.largest_other, other);
  }
  return out;
}
}  // namespace

}  // namespace qwell
