#include "qwell/model/function_catalogue.hpp"

#include <algorithm>
#include <cctype>

#include "qwell/model/action_angle.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/fourier_coefficients.hpp"
#include "qwell/model/frequency_response.hpp"
#include "qwell/model/maximal_energy.hpp"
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

constexpr long kMaxHarmonic = 100000;

// Exact-decimal domain checks by parameter name.
void check_argument(const std::string& function, const std::string& param, const ExactDecimal& x) {
  auto fail = [&](const std::string& expected) {
    throw ExpressionError(function + ": argument " + param + " = " + x.text() + " is outside the domain; expected " +
                          expected);
  };
  if (param == "Omega") {
    if (x.negative() || x.is_zero()) fail("Omega > 0");
  } else if (param == "f") {
    if (x.negative()) fail("f >= 0");
  } else if (param == "xi") {
    if (x.negative() || x.compare(1) > 0) fail("0 <= xi <= 1");
  } else if (param == "k") {
    const std::string r = x.rational_string();
    if (r.find('/') != std::string::npos || x.negative() || x.is_zero())
      fail("a positive whole number");
    if (x.compare(kMaxHarmonic) > 0) fail("k <= " + std::to_string(kMaxHarmonic));
  }
}

Interval arg(const std::vector<ExactDecimal>& a, std::size_t i) { return a.at(i).to_interval(); }
long integer_arg(const std::vector<ExactDecimal>& a, std::size_t i) { return std::stol(a.at(i).rational_string()); }

FunctionSpec make(std::string name, std::vector<std::string> params, std::string equation, std::string domain,
                  std::string description, std::function<Evaluation(const std::vector<ExactDecimal>&)> f) {
  FunctionSpec s;
  s.name = std::move(name);
  s.params = std::move(params);
  s.equation = std::move(equation);
  s.domain = std::move(domain);
  s.description = std::move(description);
  s.evaluate = std::move(f);
  const std::string fn = s.name;
  const std::vector<std::string> ps = s.params;
  s.validate = [fn, ps](const std::vector<ExactDecimal>& a) {
    for (std::size_t i = 0; i < ps.size(); ++i) check_argument(fn, ps[i], a[i]);
  };
  return s;
}

Evaluation plain(Interval v) { return {std::move(v), {}, false}; }

std::vector<FunctionSpec> build() {
  std::vector<FunctionSpec> v;
  const Interval one(1);
  v.push_back(make("J", {"xi"}, "Eq. (12)", "0 <= xi <= 1", "averaged action J = beta xi^(3/4)",
                   [](const auto& a) { return plain(averaged_action(arg(a, 0), well_parameters().beta)); }));
  v.push_back(make("omega", {"xi"}, "Eq. (13)", "0 <= xi <= 1", "response frequency (pi/K(1/sqrt2)) xi^(1/4)",
                   [](const auto& a) { return plain(response_frequency(arg(a, 0), well_parameters().beta)); }));
  v.push_back(make("a1", {"xi"}, "Eq. (16)", "0 <= xi <= 1", "first Fourier amplitude alpha xi^(1/4)",
                   [](const auto& a) { return plain(first_fourier_amplitude(arg(a, 0), well_parameters().alpha)); }));
  v.push_back(make("a", {"k", "xi"}, "(A.7)", "k >= 1 whole, 0 <= xi <= 1",
                   "amplitude of sin(k theta) in q(theta, xi): b(k) xi^(1/4)",
                   [](const auto& a) { return plain(orbit_fourier_amplitude(integer_arg(a, 0), arg(a, 1))); }));
  v.push_back(make("b", {"k"}, "(A.5)", "k >= 1 whole",
                   "coefficient of sin(k theta) in q(theta, 1) (zero for even k)",
                   [](const auto& a) { return plain(orbit_fourier_coefficient(integer_arg(a, 0))); }));
  v.push_back(make("C", {"nu", "xi", "Omega", "f"}, "Eq. (17)", "0 <= xi <= 1, Omega > 0, f >= 0",
                   "resonance manifold xi - (f/2) a1(xi) cos(nu) - Omega J(xi)", [](const auto& a) {
                     return plain(resonance_manifold(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3), well_parameters()));
                   }));
  v.push_back(make("xi_s", {"Omega"}, "Eq. (20)", "Omega > 0", "saddle energy (2 beta/3)^4 Omega^4",
                   [](const auto& a) { return plain(saddle_energy(arg(a, 0), well_parameters().beta)); }));
  v.push_back(make("f_s", {"Omega"}, "Eq. (22)", "Omega > 0", "saddle-mechanism amplitude 8 beta^3 Omega^3/(27 alpha)",
                   [](const auto& a) {
                     auto w = well_parameters();
                     return plain(critical_amplitude_saddle(arg(a, 0), w.beta, w.alpha));
                   }));
  v.push_back(make("f_m0", {"Omega"}, "Eq. (29)", "Omega > 0", "MM0 escape amplitude (2/alpha)(1 - beta Omega)",
                   [one](const auto& a) {
                     auto w = well_parameters();
                     return plain(critical_amplitude_maximum_zero(arg(a, 0), one, w.beta, w.alpha));
                   }));
  v.push_back(make("f_m0", {"Omega", "xi"}, "Eq. (25)", "Omega > 0, 0 <= xi <= 1",
                   "MM0 amplitude reaching xi: (2/alpha)(xi^(3/4) - beta Omega xi^(1/2))", [](const auto& a) {
                     auto w = well_parameters();
                     return plain(critical_amplitude_maximum_zero(arg(a, 0), arg(a, 1), w.beta, w.alpha));
                   }));
  v.push_back(make("f_mpi", {"Omega"}, "Eq. (30)", "Omega > 0", "MMpi escape amplitude -(2/alpha)(1 - beta Omega)",
                   [one](const auto& a) {
                     auto w = well_parameters();
                     return plain(critical_amplitude_maximum_pi(arg(a, 0), one, w.beta, w.alpha));
                   }));
  v.push_back(make("f_mpi", {"Omega", "xi"}, "Eq. (27)", "Omega > 0, 0 <= xi <= 1",
                   "MMpi amplitude reaching xi: -(2/alpha)(xi^(3/4) - beta Omega xi^(1/2))", [](const auto& a) {
                     auto w = well_parameters();
                     return plain(critical_amplitude_maximum_pi(arg(a, 0), arg(a, 1), w.beta, w.alpha));
                   }));
  v.push_back(make("f_esc", {"Omega"}, "Sec. 5", "Omega > 0",
                   "escape envelope: max(f_m0, f_s) for Omega <= Omega_hat, f_mpi beyond", [](const auto& a) {
                     EscapeThreshold t = escape_amplitude(arg(a, 0), well_parameters());
                     return Evaluation{t.f, mechanism_name(t.mechanism), false};
                   }));
  v.push_back(make("xi_tilde", {"Omega", "f"}, "Eq. (28)", "Omega > 0, f >= 0",
                   "maximal transient energy (clipped at 1: escape)", [](const auto& a) {
                     MaximalEnergy m = maximal_transient_energy(arg(a, 0), arg(a, 1), well_parameters());
                     return Evaluation{m.xi, mechanism_name(m.mechanism), m.escaped};
                   }));
  v.push_back(make("Omega_jump", {"f"}, "Sec. 6", "f > 0",
                   "frequency of the saddle-mechanism jump of the response at amplitude f: f_s(Omega) = f",
                   [](const auto& a) { return plain(saddle_jump_frequency(arg(a, 0), well_parameters())); }));
  v.push_back(make("xi_jump_saddle", {"f"}, "Sec. 6", "f > 0",
                   "response energy on the MMpi side of the jump: xi_s(Omega_jump(f)) (not clipped)",
                   [](const auto& a) {
                     auto w = well_parameters();
                     return plain(saddle_energy(saddle_jump_frequency(arg(a, 0), w), w.beta));
                   }));
  v.push_back(make("xi_jump_mm0", {"f"}, "Sec. 6", "f > 0",
                   "response energy on the MM0 side of the jump: the MM0 root at Omega_jump(f), clipped at 1",
                   [](const auto& a) {
                     auto w = well_parameters();
                     const Interval f = arg(a, 0);
                     Interval s = branch_root(saddle_jump_frequency(f, w), f, Mechanism::maximum_zero, w);
                     const bool escaped = certified_compare(s, Interval(1), "whether the jump escapes") > 0;
                     Interval s2 = s * s;
                     return Evaluation{escaped ? Interval(1) : Interval(s2 * s2), "MM0", escaped};
                   }));
  v.push_back(make("Omega_m0_zero", {}, "Eq. (29)", "", "the zero of f_m0: Omega = 1/beta",
                   [](const auto&) { return plain(1 / well_parameters().beta); }));
  for (const auto& c : constant_specs()) {
    const std::string name = c.name;
    v.push_back(make(c.name, {}, c.equation, "", c.description,
                     [name](const auto&) { return plain(constant_value(name)); }));
  }
  return v;
}

}  // namespace

const std::vector<FunctionSpec>& function_specs() {
  static const std::vector<FunctionSpec> specs = build();
  return specs;
}

const FunctionSpec& resolve(const Call& call) {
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

CallResult evaluate_call(const Call& call, long digits) {
  const FunctionSpec& spec = resolve(call);
  spec.validate(call.args);
  CallResult result;
  result.spec = &spec;
  try {
    result.value = certify(
        [&] {
          Evaluation e = spec.evaluate(call.args);
          result.mechanism = e.mechanism;
          result.escaped = e.escaped;
          return e.value;
        },
        digits);
  } catch (const std::domain_error& e) {
    throw ExpressionError(call.text + ": " + e.what());
  }
  return result;
}

}  // namespace qwell
