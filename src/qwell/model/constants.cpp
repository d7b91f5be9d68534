#include "qwell/model/constants.hpp"

#include <algorithm>
#include <chrono>
#include <future>
#include <map>
#include <stdexcept>

#include "qwell/elliptic/agm.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/elliptic/nome.hpp"
#include "qwell/elliptic/nome_series.hpp"
#include "qwell/model/action_angle.hpp"
#include "qwell/model/free_orbit.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

// Digit limits of the routes whose cost grows fastest (measured on the
// project's 2-core machine; see bench/). The set that runs at each size keeps
// a route sharing no code with the AGM routes for K(1/sqrt2) (theta, and
// Gamma where it is cheap: 0.09 s of 0.1 s at 10^3 digits, so it stops at
// 400), and one sharing no exp_ball with the others for eta and alpha (the
// complex nome, to 10^4 digits).
constexpr long kGammaMaxDigits = 400;        // mpfr_gamma: 0.09 s at 10^3 digits, ~40 s at 10^4
constexpr long kThetaMaxDigits = 200000;     // ~sqrt(N) full products
constexpr long kComplexNomeMaxDigits = 10000;  // cos and sin at full precision: 1.2 s of 3 s at 10^5

RouteSpec certified(Route handle, std::string id, std::string formula, std::function<Interval(ConstantEngine&, const Precision&)> f,
                    long max_digits = 0) {
  RouteSpec r;
  r.handle = handle;
  r.id = std::move(id);
  r.formula = std::move(formula);
  r.kind = RouteKind::certified;
  r.max_digits = max_digits;
  r.enclose = std::move(f);
  return r;
}

RouteSpec primary(RouteSpec r) {
  r.primary = true;
  return r;
}

RouteSpec estimate(std::string id, std::string formula, std::function<Real(long)> f, long digits) {
  RouteSpec r;
  r.id = std::move(id);
  r.formula = std::move(formula);
  r.kind = RouteKind::estimate;
  r.max_digits = 0;
  r.estimate = std::move(f);
  r.estimate_digits = digits;
  return r;
}

Interval sqrt2() { return sqrt(Interval(2)); }

// Intermediates several routes share, memoized by the engine.
enum Intermediate { agm_1_sqrt2, nome_inv_sqrt2_value, exp_half_pi };
const char* const kIntermediateNames[] = {"agm_1_sqrt2", "nome_inv_sqrt2", "exp_minus_half_pi"};

// AGM(1, sqrt2), which K(i) = K(m = -1) and the second route to K(1/sqrt2)
// both use: one full-precision AGM instead of two.
Interval agm_one_sqrt2(ConstantEngine& e, const Precision& p) {
  return e.shared(agm_1_sqrt2, p, [] { return agm(Interval(1), sqrt2()); });
}

// exp(-pi/2): eta's closed form, and squared the nome e^-pi of the theta
// route to K(1/sqrt2) (an AGM-free route either way): one exponential.
Interval exp_minus_half_pi(ConstantEngine& e, const Precision& p) {
  return e.shared(exp_half_pi, p, [] { return exp_ball(-pi_interval() / 2); });
}

// q(1/sqrt2) = exp(-pi K'/K), K' = K(k') evaluated by the other AGM route; an
// exponential at full precision, so computed once for eta and alpha.
Interval real_nome(ConstantEngine& e, const Precision& p) {
  return e.shared(nome_inv_sqrt2_value, p, [&] {
    return nome_inv_sqrt2(e.value(Constant::K_inv_sqrt2, p), e.route(Route::K_inv_sqrt2_agm_sqrt2, p));
  });
}

std::vector<ConstantSpec> build_specs() {
  std::vector<ConstantSpec> specs;
  specs.push_back(
      {Constant::K_inv_sqrt2, "K_inv_sqrt2", "K(1/sqrt2)", "Eq. (12)",
       "complete elliptic integral of the first kind at modulus 1/sqrt2",
       {primary(certified(Route::K_inv_sqrt2_agm, "agm", "pi / (2 AGM(1, 1/sqrt2))",
                  [](ConstantEngine&, const Precision&) { return complete_k_agm(rational(1, 2)); })),
        certified(Route::K_inv_sqrt2_agm_sqrt2, "agm_sqrt2", "sqrt2 pi / (2 AGM(1, sqrt2)) (AGM homogeneity)",
                  [](ConstantEngine& e, const Precision& p) { return sqrt2() * pi_interval() / (2 * agm_one_sqrt2(e, p)); }),
        certified(Route::K_inv_sqrt2_gamma, "gamma", "Gamma(1/4)^2 / (4 sqrt(pi))",
                  [](ConstantEngine&, const Precision&) { return complete_k_inv_sqrt2_gamma(); }, kGammaMaxDigits),
        certified(Route::K_inv_sqrt2_theta, "theta", "(pi/2) theta_3(e^-pi)^2, tail bounded",
                  [](ConstantEngine& e, const Precision& p) { return complete_k_inv_sqrt2_theta_from_exp_half_pi(exp_minus_half_pi(e, p)); },
                  kThetaMaxDigits),
        estimate("boost_ellint_1", "Boost.Math ellint_1(1/sqrt2), 110-digit type",
                 [](long) { return complete_k_inv_sqrt2_boost_estimate(); }, kBoostEstimateDigits)}});
  specs.push_back(
      {Constant::K_i, "K_i", "K(i)", "Eq. (16)", "complete elliptic integral at modulus i (parameter m = -1)",
       {primary(certified(Route::K_i_agm, "agm", "pi / (2 AGM(1, sqrt2))",
                  [](ConstantEngine& e, const Precision& p) { return pi_interval() / (2 * agm_one_sqrt2(e, p)); })),
        certified(Route::K_i_imaginary_modulus, "imaginary_modulus", "K(1/sqrt2) / sqrt2 (DLMF 19.7.2), K(1/sqrt2) by AGM(1, 1/sqrt2)",
                  [](ConstantEngine& e, const Precision& p) { return complete_k_i_from_inv_sqrt2(e.route(Route::K_inv_sqrt2_agm, p)); }),
        estimate("boost_carlson", "Boost.Math ellint_rf(0, 2, 1), 110-digit type",
                 [](long) { return complete_k_i_boost_estimate(); }, kBoostEstimateDigits)}});
  specs.push_back(
      {Constant::eta, "eta", "eta", "(A.7)", "sqrt(|Q(i)|), the modulus of the square root of the nome at k = i",
       {certified(Route::eta_complex_nome, "complex_nome", "sqrt(|exp(-pi K'(i)/K(i))|), K'(i) = K(sqrt2) complex (DLMF 19.7.3)",
                  [](ConstantEngine& e, const Precision& p) {
                    return sqrt(abs(nome_power_imaginary_modulus(e.value(Constant::K_inv_sqrt2, p), e.value(Constant::K_i, p),
                                                                 Interval(1))));
                  },
                  kComplexNomeMaxDigits),
        certified(Route::eta_real_nome, "real_nome", "sqrt(q(1/sqrt2)), |Q(i)| = q(1/sqrt2) by the imaginary-modulus transformation",
                  [](ConstantEngine& e, const Precision& p) { return sqrt(real_nome(e, p)); }),
        primary(certified(Route::eta_exp, "exp", "exp(-pi/2)", [](ConstantEngine& e, const Precision& p) { return exp_minus_half_pi(e, p); }))}});
  specs.push_back(
      {Constant::beta, "beta", "beta", "Eq. (12)", "J(xi) = beta xi^(3/4)",
       {primary(certified(Route::beta_eq12, "eq12", "4 K(1/sqrt2) / (3 pi)",
                  [](ConstantEngine& e, const Precision& p) { return beta_from_k(e.value(Constant::K_inv_sqrt2, p)); })),
        certified(Route::beta_eq12_k_i, "eq12_k_i", "4 sqrt2 K(i) / (3 pi)",
                  [](ConstantEngine& e, const Precision& p) { return beta_from_k(sqrt2() * e.route(Route::K_i_agm, p)); }),
        estimate("action_integral", "(A.1): (2 sqrt2/pi) int_0^1 sqrt(1-u^4) du, tanh-sinh",
                 [](long) { return beta_action_integral_estimate(); }, kQuadratureDigits)}});
  specs.push_back(
      {Constant::omega_coef, "omega_coef", "pi/K(1/sqrt2)", "Eq. (13)", "omega(xi) = omega_coef xi^(1/4)",
       {primary(certified(Route::omega_coef_eq13, "eq13", "pi / K(1/sqrt2)",
                  [](ConstantEngine& e, const Precision& p) { return omega_coefficient_from_k(e.value(Constant::K_inv_sqrt2, p)); })),
        certified(Route::omega_coef_dJ_dxi, "dJ_dxi", "(dJ/dxi)^-1 at xi = 1: 4 / (3 beta)",
                  [](ConstantEngine& e, const Precision& p) { return response_frequency(Interval(1), e.value(Constant::beta, p)); }),
        estimate("period", "2 pi / T, T the period of q'' = -4q^3 at energy 1 (Taylor integration)",
                 [](long d) {
                   FreeOrbitSpectrum s = free_orbit_spectrum(std::min(d + 5, kFreeOrbitMaxDigits), 1);
                   PrecisionScope scope(bits_for_digits(s.digits + 15));
                   return Real(2 * midpoint(pi_interval()) / s.period);
                 },
                 kFreeOrbitMaxDigits - 10)}});
  specs.push_back(
      {Constant::alpha, "alpha", "alpha", "Eq. (16)", "a_1(xi) = alpha xi^(1/4), first Fourier coefficient",
       {certified(Route::alpha_complex_nome, "complex_nome", "(A.5) at k = i: Re[2 pi/(K(i) i) Q^(1/2)/(1 - Q)]",
                  [](ConstantEngine& e, const Precision& p) {
                    return fourier_coefficient_complex_nome(0, e.value(Constant::K_inv_sqrt2, p), e.value(Constant::K_i, p)).value;
                  },
                  kComplexNomeMaxDigits),
        certified(Route::alpha_sd_series, "sd_series", "sn(u,i) = sd(sqrt2 u, 1/sqrt2)/sqrt2: 2 sqrt2 pi q^(1/2) / (K (1 + q))",
                  [](ConstantEngine& e, const Precision& p) {
                    return fourier_coefficient_sd_series(0, e.value(Constant::K_inv_sqrt2, p), real_nome(e, p));
                  }),
        primary(certified(Route::alpha_eq16, "eq16", "2 pi eta / (K(i) (1 + eta^2))",
                  [](ConstantEngine& e, const Precision& p) { return alpha_closed_form(e.value(Constant::K_i, p), e.value(Constant::eta, p)); })),
        estimate("dft", "trapezoidal DFT of the integrated free orbit (no elliptic functions)",
                 [](long d) {
                   return free_orbit_spectrum(std::min(d + 5, kFreeOrbitMaxDigits), 1).coefficients.at(0);
                 },
                 kFreeOrbitMaxDigits - 10)}});
  specs.push_back(
      {Constant::Omega_hat, "Omega_hat", "Omega_hat", "Eq. (21)", "frequency at which the saddle point reaches xi = 1",
       {primary(certified(Route::Omega_hat_eq21, "eq21", "3 / (2 beta)",
                  [](ConstantEngine& e, const Precision& p) { return saddle_vanishing_frequency(e.value(Constant::beta, p)); })),
        certified(Route::Omega_hat_root, "root", "certified root of xi_s(Omega) = 1, Eq. (20)",
                  [](ConstantEngine& e, const Precision& p) { return saddle_vanishing_frequency_root(e.value(Constant::beta, p), p); })}});
  specs.push_back(
      {Constant::f_hat, "f_hat", "f_hat", "Eq. (23)", "critical amplitude where the saddle mechanism ceases",
       {primary(certified(Route::f_hat_eq23, "eq23", "1 / alpha", [](ConstantEngine& e, const Precision& p) { return saddle_vanishing_amplitude(e.value(Constant::alpha, p)); })),
        certified(Route::f_hat_f_s_at_Omega_hat, "f_s_at_Omega_hat", "f_s(Omega_hat), Eq. (22), Omega_hat by its root",
                  [](ConstantEngine& e, const Precision& p) {
                    return critical_amplitude_saddle(e.route(Route::Omega_hat_root, p), e.value(Constant::beta, p),
                                                     e.value(Constant::alpha, p));
                  })}});
  specs.push_back(
      {Constant::Omega_star, "Omega_star", "Omega*", "Eq. (31)", "frequency where MM0 and SM coexist",
       {primary(certified(Route::Omega_star_cardano, "cardano", "(3/beta)(c/2 - 1/(2c)), c = cbrt(1 + sqrt2)",
                  [](ConstantEngine& e, const Precision& p) { return coexistence_frequency(e.value(Constant::beta, p)); })),
        certified(Route::Omega_star_root, "root", "certified root of f_m0(Omega) = f_s(Omega), Eqs. (29), (22)",
                  [](ConstantEngine& e, const Precision& p) { return coexistence_frequency_root(e.value(Constant::beta, p), e.value(Constant::alpha, p), p); })}});
  specs.push_back(
      {Constant::f_star, "f_star", "f*", "Eq. (32)", "critical amplitude where MM0 and SM coexist",
       {primary(certified(Route::f_star_eq32, "eq32", "(8/alpha)(c/2 - 1/(2c))^3",
                  [](ConstantEngine& e, const Precision& p) { return coexistence_amplitude(e.value(Constant::alpha, p)); })),
        certified(Route::f_star_f_s_at_Omega_star, "f_s_at_Omega_star", "f_s(Omega*), Eq. (22), Omega* by its root",
                  [](ConstantEngine& e, const Precision& p) {
                    return critical_amplitude_saddle(e.route(Route::Omega_star_root, p), e.value(Constant::beta, p),
                                                     e.value(Constant::alpha, p));
                  })}});
  return specs;
}

bool route_runs(const RouteSpec& r, long digits) { return r.max_digits == 0 || digits <= r.max_digits; }

bool selected(const RouteSpec& r, RouteSelection selection) {
  return selection == RouteSelection::all || r.primary;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const std::vector<ConstantSpec>& constant_specs() {
  static const std::vector<ConstantSpec> specs = build_specs();
  return specs;
}

const ConstantSpec* find_constant(std::string_view name) {
  for (const auto& s : constant_specs())
    if (s.name == name) return &s;
  return nullptr;
}

const ConstantSpec& constant_spec(Constant c) {
  for (const auto& s : constant_specs())
    if (s.handle == c) return s;
  throw std::logic_error("a Constant without a spec");
}

namespace {
std::pair<const ConstantSpec*, const RouteSpec*> route_spec(Route r) {
  for (const auto& c : constant_specs())
    for (const auto& route : c.routes)
      if (route.kind == RouteKind::certified && route.handle == r) return {&c, &route};
  throw std::logic_error("a Route without a spec");
}
}  // namespace

struct ConstantEngine::Level {
  std::map<Route, std::shared_future<Interval>> routes;
  std::map<Constant, std::shared_future<Interval>> values;
  std::map<int, std::shared_future<Interval>> shared;
};

// The first caller for a key computes it, without the lock; later callers
// (on any thread) wait for that future. An exception (PrecisionTooLow,
// RoutesDisagree) is memoized like a value: at one precision it recurs.
template <class Map, class Key>
Interval ConstantEngine::memoized(Map Level::*memo, const Key& key, const Precision& precision, const std::string& name,
                                  const std::function<Interval()>& compute) {
  std::promise<Interval> promise;
  std::shared_future<Interval> entry;
  bool mine = false;
  {
    std::lock_guard lock(mutex_);
    auto& m = level(precision).*memo;
    if (auto it = m.find(key); it != m.end()) {
      entry = it->second;
    } else {
      entry = promise.get_future().share();
      m.emplace(key, entry);
      mine = true;
    }
  }
  if (!mine) return entry.get();
  try {
    const auto start = std::chrono::steady_clock::now();
    // The numbers a route makes from literals get the precision it was asked for.
    const PrecisionScope scope(precision);
    Interval v = compute();
    const double seconds = seconds_since(start);
    {
      std::lock_guard lock(mutex_);
      if (!name.empty()) timings_.push_back({name, precision.bits(), seconds});
    }
    promise.set_value(v);
    return v;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

Interval ConstantEngine::shared(int intermediate, const Precision& precision, const std::function<Interval()>& compute) {
  return memoized(&Level::shared, intermediate, precision, std::string("shared/") + kIntermediateNames[intermediate],
                  compute);
}

ConstantEngine::ConstantEngine(long digits, RouteSelection selection) : digits_(digits), selection_(selection) {}

std::vector<RouteTiming> ConstantEngine::timings() {
  std::lock_guard lock(mutex_);
  return timings_;
}
ConstantEngine::~ConstantEngine() = default;

ConstantEngine::Level& ConstantEngine::level(const Precision& precision) {
  const long bits = precision.bits();
  for (auto& [b, l] : levels_)
    if (b == bits) return *l;
  levels_.emplace_back(bits, std::make_unique<Level>());
  return *levels_.back().second;
}

Interval ConstantEngine::route(Route r, const Precision& precision) {
  const auto [constant, spec] = route_spec(r);
  return memoized(&Level::routes, r, precision, constant->name + "/" + spec->id,
                  [&] { return spec->enclose(*this, precision); });
}

Interval ConstantEngine::value(Constant c, const Precision& precision) {
  const ConstantSpec& spec = constant_spec(c);
  return memoized(&Level::values, c, precision, std::string(), [&] {
    bool have = false;
    Interval v;
    for (const auto& r : spec.routes) {
      if (r.kind != RouteKind::certified || !route_runs(r, digits_) || !selected(r, selection_)) continue;
      Interval x = route(r.handle, precision);
      if (have && !overlaps(v, x))
        throw RoutesDisagree("certified routes of " + spec.name + " disagree (route " + r.id + ")");
      v = have ? Interval(boost::multiprecision::intersect(v, x)) : x;
      have = true;
    }
    if (!have) throw std::logic_error("no certified route of " + spec.name + " runs at this precision");
    return v;
  });
}

void ConstantEngine::precompute(const std::vector<const ConstantSpec*>& constants, int threads) {
  // Routes with a digit limit grow fastest (theta, Gamma, the complex nome):
  // started first, the other thread meanwhile computes the cheap ones.
  std::vector<Route> tasks;
  for (int limited = 1; limited >= 0; --limited)
    for (const ConstantSpec* c : constants)
      for (const auto& r : c->routes)
        if (r.kind == RouteKind::certified && route_runs(r, digits_) && selected(r, selection_) &&
            (r.max_digits != 0) == (limited == 1))
          tasks.push_back(r.handle);
  const Precision first = Precision::for_digits(digits_);  // the certify loop's first attempt
  const auto n = static_cast<long>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    try {
      route(tasks[static_cast<std::size_t>(i)], first);
    } catch (...) {
      // Memoized with the entry; evaluate() meets it again in its own order.
    }
  }
}

ConstantReport ConstantEngine::evaluate(const ConstantSpec& spec, bool estimates) {
  ConstantReport report;
  report.spec = &spec;
  report.value = certify([&](const Precision& p) { return value(spec.handle, p); }, digits_);
  const Precision final_attempt = Precision::of_bits(report.value.bits);
  const PrecisionScope scope(final_attempt);  // for the estimates' agreement
  std::vector<std::pair<const RouteSpec*, Interval>> enclosures;
  for (const auto& r : spec.routes) {
    RouteReport rr;
    rr.spec = &r;
    rr.ran = route_runs(r, digits_) && (r.kind == RouteKind::certified ? selected(r, selection_) : estimates);
    if (!route_runs(r, digits_))
      rr.not_run = "runs up to " + std::to_string(r.max_digits) + " digits";
    else if (!rr.ran)
      rr.not_run = r.kind == RouteKind::certified ? "not with --routes primary" : "with --estimates";
    if (rr.ran && r.kind == RouteKind::certified) {
      Interval x = route(r.handle, final_attempt);
      rr.digits = accurate_digits(x, digits_);
      enclosures.emplace_back(&r, x);
      ++report.certified_routes_run;
    } else if (rr.ran) {
      const long d = std::min(digits_, r.estimate_digits);
      Real e = r.estimate(d);
      rr.digits = agreement_digits(e, report.value.enclosure, d);
      rr.value = format_real(e, std::max(1L, std::min(rr.digits + 2, d)));
    }
    report.routes.push_back(rr);
  }
  // Every pair of certified enclosures must share a point.
  for (auto& rr : report.routes) {
    if (!rr.ran || rr.spec->kind != RouteKind::certified) continue;
    const auto mine = std::find_if(enclosures.begin(), enclosures.end(),
                                   [&](const auto& p) { return p.first == rr.spec; });
    for (const auto& [other, x] : enclosures)
      if (other != rr.spec && !overlaps(mine->second, x)) rr.consistent = false;
    report.consistent = report.consistent && rr.consistent;
  }
  return report;
}

ConstantEngine& shared_engine(long digits) {
  static std::mutex mutex;
  static std::map<long, std::unique_ptr<ConstantEngine>> engines;  // never erased: references stay valid
  std::lock_guard lock(mutex);
  auto it = engines.find(digits);
  if (it == engines.end()) it = engines.emplace(digits, std::make_unique<ConstantEngine>(digits)).first;
  return *it->second;
}

Interval constant_value(Constant c, const Precision& precision) {
  // The engine keeps one set of results per working precision itself.
  return shared_engine(precision.digits()).value(c, precision);
}

}  // namespace qwell
