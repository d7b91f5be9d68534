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

RouteSpec certified(Route handle, std::string id, std::string formula, std::function<Interval(ConstantEngine&)> f,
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
Interval agm_one_sqrt2(ConstantEngine& e) {
  return e.shared(agm_1_sqrt2, [] { return agm(Interval(1), sqrt2()); });
}

// exp(-pi/2): eta's closed form, and squared the nome e^-pi of the theta
// route to K(1/sqrt2) (an AGM-free route either way): one exponential.
Interval exp_minus_half_pi(ConstantEngine& e) {
  return e.shared(exp_half_pi, [] { return exp_ball(-pi_interval() / 2); });
}

// q(1/sqrt2) = exp(-pi K'/K), K' = K(k') evaluated by the other AGM route; an
// exponential at full precision, so computed once for eta and alpha.
Interval real_nome(ConstantEngine& e) {
  return e.shared(nome_inv_sqrt2_value, [&] {
    return nome_inv_sqrt2(e.value(Constant::K_inv_sqrt2), e.route(Route::K_inv_sqrt2_agm_sqrt2));
  });
}

std::vector<ConstantSpec> build_specs() {
  std::vector<ConstantSpec> specs;
  specs.push_back(
      {Constant::K_inv_sqrt2, "K_inv_sqrt2", "K(1/sqrt2)", "Eq. (12)",
       "complete elliptic integral of the first kind at modulus 1/sqrt2",
       {primary(certified(Route::K_inv_sqrt2_agm, "agm", "pi / (2 AGM(1, 1/sqrt2))",
                  [](ConstantEngine&) { return complete_k_agm(rational(1, 2)); })),
        certified(Route::K_inv_sqrt2_agm_sqrt2, "agm_sqrt2", "sqrt2 pi / (2 AGM(1, sqrt2)) (AGM homogeneity)",
                  [](ConstantEngine& e) { return sqrt2() * pi_interval() / (2 * agm_one_sqrt2(e)); }),
        certified(Route::K_inv_sqrt2_gamma, "gamma", "Gamma(1/4)^2 / (4 sqrt(pi))",
                  [](ConstantEngine&) { return complete_k_inv_sqrt2_gamma(); }, kGammaMaxDigits),
        certified(Route::K_inv_sqrt2_theta, "theta", "(pi/2) theta_3(e^-pi)^2, tail bounded",
                  [](ConstantEngine& e) { return complete_k_inv_sqrt2_theta_from_exp_half_pi(exp_minus_half_pi(e)); },
                  kThetaMaxDigits),
        estimate("boost_ellint_1", "Boost.Math ellint_1(1/sqrt2), 110-digit type",
                 [](long) { return complete_k_inv_sqrt2_boost_estimate(); }, kBoostEstimateDigits)}});
  specs.push_back(
      {Constant::K_i, "K_i", "K(i)", "Eq. (16)", "complete elliptic integral at modulus i (parameter m = -1)",
       {primary(certified(Route::K_i_agm, "agm", "pi / (2 AGM(1, sqrt2))",
                  [](ConstantEngine& e) { return pi_interval() / (2 * agm_one_sqrt2(e)); })),
        certified(Route::K_i_imaginary_modulus, "imaginary_modulus", "K(1/sqrt2) / sqrt2 (DLMF 19.7.2), K(1/sqrt2) by AGM(1, 1/sqrt2)",
                  [](ConstantEngine& e) { return complete_k_i_from_inv_sqrt2(e.route(Route::K_inv_sqrt2_agm)); }),
        estimate("boost_carlson", "Boost.Math ellint_rf(0, 2, 1), 110-digit type",
                 [](long) { return complete_k_i_boost_estimate(); }, kBoostEstimateDigits)}});
  specs.push_back(
      {Constant::eta, "eta", "eta", "(A.7)", "sqrt(|Q(i)|), the modulus of the square root of the nome at k = i",
       {certified(Route::eta_complex_nome, "complex_nome", "sqrt(|exp(-pi K'(i)/K(i))|), K'(i) = K(sqrt2) complex (DLMF 19.7.3)",
                  [](ConstantEngine& e) {
                    return sqrt(abs(nome_power_imaginary_modulus(e.value(Constant::K_inv_sqrt2), e.value(Constant::K_i),
                                                                 Interval(1))));
                  },
                  kComplexNomeMaxDigits),
        certified(Route::eta_real_nome, "real_nome", "sqrt(q(1/sqrt2)), |Q(i)| = q(1/sqrt2) by the imaginary-modulus transformation",
                  [](ConstantEngine& e) { return sqrt(real_nome(e)); }),
        primary(certified(Route::eta_exp, "exp", "exp(-pi/2)", [](ConstantEngine& e) { return exp_minus_half_pi(e); }))}});
  specs.push_back(
      {Constant::beta, "beta", "beta", "Eq. (12)", "J(xi) = beta xi^(3/4)",
       {primary(certified(Route::beta_eq12, "eq12", "4 K(1/sqrt2) / (3 pi)",
                  [](ConstantEngine& e) { return beta_from_k(e.value(Constant::K_inv_sqrt2)); })),
        certified(Route::beta_eq12_k_i, "eq12_k_i", "4 sqrt2 K(i) / (3 pi)",
                  [](ConstantEngine& e) { return beta_from_k(sqrt2() * e.route(Route::K_i_agm)); }),
        estimate("action_integral", "(A.1): (2 sqrt2/pi) int_0^1 sqrt(1-u^4) du, tanh-sinh",
                 [](long) { return beta_action_integral_estimate(); }, kQuadratureDigits)}});
  specs.push_back(
      {Constant::omega_coef, "omega_coef", "pi/K(1/sqrt2)", "Eq. (13)", "omega(xi) = omega_coef xi^(1/4)",
       {primary(certified(Route::omega_coef_eq13, "eq13", "pi / K(1/sqrt2)",
                  [](ConstantEngine& e) { return omega_coefficient_from_k(e.value(Constant::K_inv_sqrt2)); })),
        certified(Route::omega_coef_dJ_dxi, "dJ_dxi", "(dJ/dxi)^-1 at xi = 1: 4 / (3 beta)",
                  [](ConstantEngine& e) { return response_frequency(Interval(1), e.value(Constant::beta)); }),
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
                  [](ConstantEngine& e) {
                    return fourier_coefficient_complex_nome(0, e.value(Constant::K_inv_sqrt2), e.value(Constant::K_i)).value;
                  },
                  kComplexNomeMaxDigits),
        certified(Route::alpha_sd_series, "sd_series", "sn(u,i) = sd(sqrt2 u, 1/sqrt2)/sqrt2: 2 sqrt2 pi q^(1/2) / (K (1 + q))",
                  [](ConstantEngine& e) {
                    return fourier_coefficient_sd_series(0, e.value(Constant::K_inv_sqrt2), real_nome(e));
                  }),
        primary(certified(Route::alpha_eq16, "eq16", "2 pi eta / (K(i) (1 + eta^2))",
                  [](ConstantEngine& e) { return alpha_closed_form(e.value(Constant::K_i), e.value(Constant::eta)); })),
        estimate("dft", "trapezoidal DFT of the integrated free orbit (no elliptic functions)",
                 [](long d) {
                   return free_orbit_spectrum(std::min(d + 5, kFreeOrbitMaxDigits), 1).coefficients.at(0);
                 },
                 kFreeOrbitMaxDigits - 10)}});
  specs.push_back(
      {Constant::Omega_hat, "Omega_hat", "Omega_hat", "Eq. (21)", "frequency at which the saddle point reaches xi = 1",
       {primary(certified(Route::Omega_hat_eq21, "eq21", "3 / (2 beta)",
                  [](ConstantEngine& e) { return saddle_vanishing_frequency(e.value(Constant::beta)); })),
        certified(Route::Omega_hat_root, "root", "certified root of xi_s(Omega) = 1, Eq. (20)",
                  [](ConstantEngine& e) { return saddle_vanishing_frequency_root(e.value(Constant::beta)); })}});
  specs.push_back(
      {Constant::f_hat, "f_hat", "f_hat", "Eq. (23)", "critical amplitude where the saddle mechanism ceases",
       {primary(certified(Route::f_hat_eq23, "eq23", "1 / alpha", [](ConstantEngine& e) { return saddle_vanishing_amplitude(e.value(Constant::alpha)); })),
        certified(Route::f_hat_f_s_at_Omega_hat, "f_s_at_Omega_hat", "f_s(Omega_hat), Eq. (22), Omega_hat by its root",
                  [](ConstantEngine& e) {
                    return critical_amplitude_saddle(e.route(Route::Omega_hat_root), e.value(Constant::beta),
                                                     e.value(Constant::alpha));
                  })}});
  specs.push_back(
      {Constant::Omega_star, "Omega_star", "Omega*", "Eq. (31)", "frequency where MM0 and SM coexist",
       {primary(certified(Route::Omega_star_cardano, "cardano", "(3/beta)(c/2 - 1/(2c)), c = cbrt(1 + sqrt2)",
                  [](ConstantEngine& e) { return coexistence_frequency(e.value(Constant::beta)); })),
        certified(Route::Omega_star_root, "root", "certified root of f_m0(Omega) = f_s(Omega), Eqs. (29), (22)",
                  [](ConstantEngine& e) { return coexistence_frequency_root(e.value(Constant::beta), e.value(Constant::alpha)); })}});
  specs.push_back(
      {Constant::f_star, "f_star", "f*", "Eq. (32)", "critical amplitude where MM0 and SM coexist",
       {primary(certified(Route::f_star_eq32, "eq32", "(8/alpha)(c/2 - 1/(2c))^3",
                  [](ConstantEngine& e) { return coexistence_amplitude(e.value(Constant::alpha)); })),
        certified(Route::f_star_f_s_at_Omega_star, "f_s_at_Omega_star", "f_s(Omega*), Eq. (22), Omega* by its root",
                  [](ConstantEngine& e) {
                    return critical_amplitude_saddle(e.route(Route::Omega_star_root), e.value(Constant::beta),
                                                     e.value(Constant::alpha));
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
Interval ConstantEngine::memoized(Map Level::*memo, const Key& key, const std::string& name,
                                  const std::function<Interval()>& compute) {
  std::promise<Interval> promise;
  std::shared_future<Interval> entry;
  bool mine = false;
  {
    std::lock_guard lock(mutex_);
    auto& m = level().*memo;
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
    Interval v = compute();
    const double seconds = seconds_since(start);
    {
      std::lock_guard lock(mutex_);
      if (!name.empty()) timings_.push_back({name, current_bits(), seconds});
    }
    promise.set_value(v);
    return v;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

Interval ConstantEngine::shared(int intermediate, const std::function<Interval()>& compute) {
  return memoized(&Level::shared, intermediate, std::string("shared/") + kIntermediateNames[intermediate], compute);
}

ConstantEngine::ConstantEngine(long digits, RouteSelection selection) : digits_(digits), selection_(selection) {}

std::vector<RouteTiming> ConstantEngine::timings() {
  std::lock_guard lock(mutex_);
  return timings_;
}
ConstantEngine::~ConstantEngine() = default;

ConstantEngine::Level& ConstantEngine::level() {
  const long bits = current_bits();
  for (auto& [b, l] : levels_)
    if (b == bits) return *l;
  levels_.emplace_back(bits, std::make_unique<Level>());
  return *levels_.back().second;
}

Interval ConstantEngine::route(Route r) {
  const auto [constant, spec] = route_spec(r);
  return memoized(&Level::routes, r, constant->name + "/" + spec->id, [&] { return spec->enclose(*this); });
}

Interval ConstantEngine::value(Constant c) {
  const ConstantSpec& spec = constant_spec(c);
  return memoized(&Level::values, c, std::string(), [&] {
    bool have = false;
    Interval v;
    for (const auto& r : spec.routes) {
      if (r.kind != RouteKind::certified || !route_runs(r, digits_) || !selected(r, selection_)) continue;
      Interval x = route(r.handle);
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
  const long bits = bits_for_digits(digits_);  // the certify loop's first attempt
  const auto n = static_cast<long>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    PrecisionScope scope(bits);
    try {
      route(tasks[static_cast<std::size_t>(i)]);
    } catch (...) {
      // Memoized with the entry; evaluate() meets it again in its own order.
    }
  }
}

ConstantReport ConstantEngine::evaluate(const ConstantSpec& spec, bool estimates) {
  ConstantReport report;
  report.spec = &spec;
  report.value = certify([&] { return value(spec.handle); }, digits_);
  PrecisionScope scope(report.value.bits);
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
      Interval x = route(r.handle);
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

Interval constant_value(Constant c) {
  // The engine keeps one set of results per working precision itself.
  return shared_engine(digits_for_bits(current_bits())).value(c);
}

}  // namespace qwell
