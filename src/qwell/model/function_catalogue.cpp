#include "qwell/model/function_catalogue.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "qwell/model/action_angle.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/fourier_coefficients.hpp"
#include "qwell/model/frequency_response.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/maximal_energy_first_pass.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

std::string FunctionSpec::signature() const {
  if (params.empty()) return name;
  std::string s = name + "(";
  for (std::size_t i = 0; i < params.size(); ++i) s += (i ? ", " : "") + params[i];
  return s + ")";
}

std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& known,
                                       std::size_t how_many) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                          std::tolower(static_cast<unsigned char>(b[j - 1]));
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  };
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& k : known)
    if (std::none_of(scored.begin(), scored.end(), [&](const auto& p) { return p.second == k; }))
      scored.emplace_back(distance(name, k), k);
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < how_many; ++i) out.push_back(scored[i].second);
  return out;
}

namespace {

// What an argument must be. Evaluation relies on exactly these rules, and
// `qwell check` validates its input with them, so the two never disagree.
enum class Domain { any, positive, nonnegative, unit_interval, harmonic };

struct Param {
  std::string name;
  Domain domain;
};

std::string domain_text(const Param& p) {
  switch (p.domain) {
    case Domain::any: return "";
    case Domain::positive: return p.name + " > 0";
    case Domain::nonnegative: return p.name + " >= 0";
    case Domain::unit_interval: return "0 <= " + p.name + " <= 1";
    case Domain::harmonic: return p.name + " whole, 1 <= " + p.name + " <= " + std::to_string(kMaxHarmonic);
  }
  return "";
}

bool in_domain(Domain d, const ExactDecimal& x) {
  switch (d) {
    case Domain::any: return true;
    case Domain::positive: return !x.negative() && !x.is_zero();
    case Domain::nonnegative: return !x.negative();
    case Domain::unit_interval: return !x.negative() && x.compare(1) <= 0;
    case Domain::harmonic:
      return x.rational_string().find('/') == std::string::npos && x.compare(1) >= 0 && x.compare(kMaxHarmonic) <= 0;
  }
  return false;
}

bool in_domain(Domain d, double x) {
  switch (d) {
    case Domain::any: return true;
    case Domain::positive: return x > 0;
    case Domain::nonnegative: return x >= 0;
    case Domain::unit_interval: return x >= 0 && x <= 1;
    case Domain::harmonic: return x == std::floor(x) && x >= 1 && x <= static_cast<double>(kMaxHarmonic);
  }
  return false;
}

Interval arg(const std::vector<ExactDecimal>& a, std::size_t i, const Precision& p) { return a.at(i).to_interval(p); }
long integer_arg(const std::vector<ExactDecimal>& a, std::size_t i) { return std::stol(a.at(i).rational_string()); }

FunctionSpec make(std::string name, std::vector<Param> params, std::string equation, std::string description,
                  std::function<Evaluation(const std::vector<ExactDecimal>&, const Precision&)> f) {
  FunctionSpec s;
  s.name = std::move(name);
  for (const Param& p : params) {
    s.params.push_back(p.name);
    const std::string d = domain_text(p);
    if (!d.empty()) s.domain += (s.domain.empty() ? "" : ", ") + d;
  }
  s.equation = std::move(equation);
  s.description = std::move(description);
  s.evaluate = std::move(f);
  const std::string signature = s.signature();
  s.validate = [signature, params](const std::vector<ExactDecimal>& a) {
    for (std::size_t i = 0; i < params.size(); ++i)
      if (!in_domain(params[i].domain, a.at(i)))
        throw ExpressionError(signature + ": " + params[i].name + " must satisfy " + domain_text(params[i]) +
                              ", got " + a[i].text());
  };
  s.in_domain_binary = [params](const std::vector<double>& a) {
    for (std::size_t i = 0; i < params.size(); ++i)
      if (!in_domain(params[i].domain, a.at(i))) return false;
    return true;
  };
  return s;
}

Evaluation plain(Interval v) { return {std::move(v), {}, false}; }

std::vector<FunctionSpec> build() {
  std::vector<FunctionSpec> v;
  const Interval one(1);
  const Param xi_{"xi", Domain::unit_interval}, Omega_{"Omega", Domain::positive}, f_{"f", Domain::nonnegative},
      f_positive_{"f", Domain::positive}, k_{"k", Domain::harmonic}, nu_{"nu", Domain::any};
  v.push_back(make("J", {xi_}, "Eq. (12)", "averaged action J = beta xi^(3/4)",
                   [](const auto& a, const Precision& p) { return plain(averaged_action(arg(a, 0, p), well_parameters(p).beta)); }));
  v.push_back(make("omega", {xi_}, "Eq. (13)", "response frequency (pi/K(1/sqrt2)) xi^(1/4)",
                   [](const auto& a, const Precision& p) { return plain(response_frequency(arg(a, 0, p), well_parameters(p).beta)); }));
  v.push_back(make("a1", {xi_}, "Eq. (16)", "first Fourier amplitude alpha xi^(1/4)",
                   [](const auto& a, const Precision& p) { return plain(first_fourier_amplitude(arg(a, 0, p), well_parameters(p).alpha)); }));
  v.push_back(make("a", {k_, xi_}, "(A.7)",
                   "amplitude of sin(k theta) in q(theta, xi): b(k) xi^(1/4)",
                   [](const auto& a, const Precision& p) { return plain(orbit_fourier_amplitude(integer_arg(a, 0), arg(a, 1, p), p)); }));
  v.push_back(make("b", {k_}, "(A.5)",
                   "coefficient of sin(k theta) in q(theta, 1) (zero for even k)",
                   [](const auto& a, const Precision& p) { return plain(orbit_fourier_coefficient(integer_arg(a, 0), p)); }));
  v.push_back(make("C", {nu_, xi_, Omega_, f_}, "Eq. (17)",
                   "resonance manifold xi - (f/2) a1(xi) cos(nu) - Omega J(xi)", [](const auto& a, const Precision& p) {
                     return plain(resonance_manifold(arg(a, 0, p), arg(a, 1, p), arg(a, 2, p), arg(a, 3, p), well_parameters(p)));
                   }));
  v.push_back(make("xi_s", {Omega_}, "Eq. (20)", "saddle energy (2 beta/3)^4 Omega^4",
                   [](const auto& a, const Precision& p) { return plain(saddle_energy(arg(a, 0, p), well_parameters(p).beta)); }));
  v.push_back(make("f_s", {Omega_}, "Eq. (22)", "saddle-mechanism amplitude 8 beta^3 Omega^3/(27 alpha)",
                   [](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(critical_amplitude_saddle(arg(a, 0, p), w.beta, w.alpha));
                   }));
  v.push_back(make("f_m0", {Omega_}, "Eq. (29)", "MM0 escape amplitude (2/alpha)(1 - beta Omega)",
                   [one](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(critical_amplitude_maximum_zero(arg(a, 0, p), one, w.beta, w.alpha));
                   }));
  v.push_back(make("f_m0", {Omega_, xi_}, "Eq. (25)",
                   "MM0 amplitude reaching xi: (2/alpha)(xi^(3/4) - beta Omega xi^(1/2))", [](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(critical_amplitude_maximum_zero(arg(a, 0, p), arg(a, 1, p), w.beta, w.alpha));
                   }));
  v.push_back(make("f_mpi", {Omega_}, "Eq. (30)", "MMpi escape amplitude -(2/alpha)(1 - beta Omega)",
                   [one](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(critical_amplitude_maximum_pi(arg(a, 0, p), one, w.beta, w.alpha));
                   }));
  v.push_back(make("f_mpi", {Omega_, xi_}, "Eq. (27)",
                   "MMpi amplitude reaching xi: -(2/alpha)(xi^(3/4) - beta Omega xi^(1/2))", [](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(critical_amplitude_maximum_pi(arg(a, 0, p), arg(a, 1, p), w.beta, w.alpha));
                   }));
  v.push_back(make("f_esc", {Omega_}, "Sec. 5",
                   "escape envelope: max(f_m0, f_s) for Omega <= Omega_hat, f_mpi beyond", [](const auto& a, const Precision& p) {
                     EscapeThreshold t = escape_amplitude(arg(a, 0, p), well_parameters(p));
                     return Evaluation{t.f, mechanism_name(t.mechanism), false};
                   }));
  v.push_back(make("xi_tilde", {Omega_, f_}, "Eq. (28)",
                   "maximal transient energy (clipped at 1: escape)", [](const auto& a, const Precision& p) {
                     MaximalEnergy m = maximal_transient_energy(arg(a, 0, p), arg(a, 1, p), well_parameters(p));
                     return Evaluation{m.xi, mechanism_name(m.mechanism), m.escaped};
                   }));
  v.back().first_pass = [](const std::vector<ExactDecimal>& a, const Precision& p) -> std::optional<Evaluation> {
    auto m = maximal_transient_energy_from_seed(arg(a, 0, p), arg(a, 1, p), well_parameters(p));
    if (!m) return std::nullopt;
    return Evaluation{m->xi, mechanism_name(m->mechanism), m->escaped};
  };
  v.push_back(make("Omega_jump", {f_positive_}, "Sec. 6",
                   "frequency of the saddle-mechanism jump of the response at amplitude f: f_s(Omega) = f",
                   [](const auto& a, const Precision& p) { return plain(saddle_jump_frequency(arg(a, 0, p), well_parameters(p))); }));
  v.push_back(make("xi_jump_saddle", {f_positive_}, "Sec. 6",
                   "response energy on the MMpi side of the jump: xi_s(Omega_jump(f)) (not clipped)",
                   [](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     return plain(saddle_energy(saddle_jump_frequency(arg(a, 0, p), w), w.beta));
                   }));
  v.push_back(make("xi_jump_mm0", {f_positive_}, "Sec. 6",
                   "response energy on the MM0 side of the jump: the MM0 root at Omega_jump(f), clipped at 1",
                   [](const auto& a, const Precision& p) {
                     auto w = well_parameters(p);
                     const Interval f = arg(a, 0, p);
                     Interval s = branch_root(saddle_jump_frequency(f, w), f, Mechanism::maximum_zero, w);
                     const bool escaped = certified_compare(s, Interval(1), "whether the jump escapes") > 0;
                     Interval s2 = s * s;
                     return Evaluation{escaped ? Interval(1) : Interval(s2 * s2), "MM0", escaped};
                   }));
  v.push_back(make("Omega_m0_zero", {}, "Eq. (29)", "the zero of f_m0: Omega = 1/beta",
                   [](const auto&, const Precision& p) { return plain(1 / well_parameters(p).beta); }));
  for (const auto& c : constant_specs()) {
    const Constant handle = c.handle;
    v.push_back(make(c.name, {}, c.equation, c.description,
                     [handle](const auto&, const Precision& p) { return plain(constant_value(handle, p)); }));
  }
  return v;
}

}  // namespace

const std::vector<FunctionSpec>& function_specs() {
  static const std::vector<FunctionSpec> specs = build();
  return specs;
}

const FunctionSpec& resolve(const Call& call) {
  // The first spec of that name and arity; the lists below only for errors.
  for (const auto& s : function_specs())
    if (s.params.size() == call.args.size() && s.name == call.name) return s;
  std::vector<std::string> names;
  std::vector<const FunctionSpec*> same_name;
  for (const auto& s : function_specs()) {
    names.push_back(s.name);
    if (s.name == call.name) same_name.push_back(&s);
  }
  if (same_name.empty()) {
    std::string near;
    for (const auto& n : closest_names(call.name, names, 3)) near += (near.empty() ? "" : ", ") + n;
    throw ExpressionError("unknown name '" + call.name + "'; closest: " + near + " (qwell eval --list lists all)");
  }
  std::string accepted;
  for (const auto* s : same_name) {
    if (s->params.size() == call.args.size()) return *s;
    accepted += (accepted.empty() ? "" : " or ") + s->signature();
  }
  throw ExpressionError(call.name + " takes " + accepted + "; got " + std::to_string(call.args.size()) +
                        " argument" + (call.args.size() == 1 ? "" : "s"));
}

std::optional<Evaluation> evaluate_once(const FunctionSpec& spec, const std::vector<ExactDecimal>& args,
                                        const Precision& precision) {
  const PrecisionScope scope(precision);  // for the numbers the evaluation makes from literals
  try {
    if (spec.first_pass) return spec.first_pass(args, precision);
    return spec.evaluate(args, precision);
  } catch (const PrecisionTooLow&) {
    return std::nullopt;
  } catch (const RoutesDisagree&) {
    return std::nullopt;  // the full path reports it
  } catch (const std::domain_error&) {
    return std::nullopt;  // the full path reports a domain rule the validator missed
  } catch (const std::logic_error&) {
    throw;  // a broken invariant is a bug (exit 3), never an undecided first pass
  } catch (const std::exception&) {
    return std::nullopt;  // anything else: the full path meets and reports it
  }
}

CallResult evaluate_call(const Call& call, long digits) {
  const FunctionSpec& spec = resolve(call);
  spec.validate(call.args);
  CallResult result;
  result.spec = &spec;
  try {
    result.value = certify(
        [&](const Precision& p) {
          Evaluation e = spec.evaluate(call.args, p);
          result.mechanism = e.mechanism;
          result.escaped = e.escaped;
          return e.value;
        },
        digits);
  } catch (const std::domain_error& e) {
    // The validator above applies every domain rule: reaching here is a bug.
    throw std::logic_error(call.text + ": domain rule missing from the validator: " + e.what());
  }
  return result;
}

}  // namespace qwell
