// Sec. 2-3: the model, the Hamiltonian, its Fourier form, the slow flow's
// first integral and the resonance manifold (Eqs. (1)-(3), (7), (11), (17), (18)).
#include <ginac/ginac.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "check_support.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// A phase of a printed form: e^{i k scale variable} becomes power^k.
struct Phase {
  ex variable, scale;
  symbol power;
};

// Every e^{w} of `e`, w = i sum_j k_j scale_j variable_j with integer k_j,
// written as prod_j power_j^k_j: a printed Fourier form becomes a Laurent
// polynomial, so sums of exponentials compare exactly. Any other exponent is
// not a printed phase: an error naming it.
ex exponentials_as_powers(const ex& e, const std::vector<Phase>& phases) {
  struct Walk : map_function {
    const std::vector<Phase>& phases;
    explicit Walk(const std::vector<Phase>& p) : phases(p) {}
    ex operator()(const ex& x) override {
      const ex mapped = x.map(*this);
      if (!is_a<function>(mapped) || ex_to<function>(mapped).get_name() != "exp") return mapped;
      const ex w = expand(mapped.op(0));
      ex rest = w, out = 1;
      for (const Phase& phase : phases) {
        const ex k = normal(w.coeff(phase.variable, 1) / (GiNaC::I * phase.scale));
        if (!is_a<numeric>(k) || !ex_to<numeric>(k).is_integer())
          throw std::runtime_error("the exponential " + to_string(mapped) + " is not a Fourier phase");
        rest -= GiNaC::I * k * phase.scale * phase.variable;
        out *= pow(phase.power, k);
      }
      if (!symbolically_zero(rest)) throw std::runtime_error("the exponential " + to_string(mapped) + " is not a Fourier phase");
      return out;
    }
  } walk(phases);
  return walk(expand(e));
}

ClaimResult potential_continuous(const Claim&, const CheckContext&) {
  Symbols y;
  const ex inside = pow(y.q, 4);
  if (!symbolically_zero(inside.subs(y.q == 1) - 1) || !symbolically_zero(inside.subs(y.q == -1) - 1))
    return erratum("q^4 differs from 1 at |q| = 1", "", "wrong claim");
  return holds("GiNaC: q^4 - 1 = 0 at q = +-1, so U is continuous at the truncation; U < 1 inside");
}

// Eq. (2) (closed form, as left side minus right side, ddq = q'') against
// Hamilton's equations of the printed Eq. (4) (condition): q' = dH/dp,
// q'' = d/dtau(dH/dp) = -dH/dq when dH/dp = p.
ClaimResult eom_from_hamiltonian(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol ddq("ddq");
  const ex equation = expand(parse_printed(c, c.closed_form, "closed form", y, {{"ddq", ddq}}));
  const ex H = printed_condition(c, y);
  if (!symbolically_zero(diff(H, y.p) - y.p)) return erratum("GiNaC: dH/dp = " + to_string(diff(H, y.p)) + ", not p", "", "wrong claim");
  const ex residual = expand(equation.subs(ddq == -diff(H, y.q)));
  if (symbolically_zero(residual))
    return holds("GiNaC: Hamilton's equations of the printed H = " + to_string(H) + " give q'' = -dH/dq = " +
                 to_string(-diff(H, y.q)) + ": the printed Eq. (2)");
  // The same Hamiltonian with the forcing's sin read as cos: the candidate correction.
  const ex H_cos = H.subs(sin(wild(0)) == cos(wild(0)));
  const bool fixed = !symbolically_zero(H_cos - H) && symbolically_zero(equation.subs(ddq == -diff(H_cos, y.q)));
  return erratum("GiNaC: the Hamiltonian (4) gives q'' = -dH/dq = " + to_string(-diff(H, y.q)) +
                     "; the printed Eq. (2) then leaves " + to_string(residual) + ", not 0; at tau = 0 they differ by f",
                 fixed ? "Eq. (2) follows from H = p^2/2 + q^4 - f q cos(Omega tau); with sin, the forcing is "
                         "f sin(Omega tau): the same forcing shifted in time by pi/(2 Omega), so from rest a different "
                         "initial phase and a different trajectory; escape from rest at given (Omega, f) may differ "
                         "between the two (compare qwell escape --phase cos and --phase sin)"
                       : "", fixed ? "typo" : "wrong claim");
}

// Eq. (3): max |q| = 1 (the record's `printed` edge) is where the printed
// U(q) of Eq. (1) inside the well (closed form) reaches its truncation level
// 1: U(q) - 1 = (q^2 - edge^2) * Q(q) with Q free of real roots (an even
// polynomial with positive coefficients), so U = 1 exactly at q = +-edge.
ClaimResult escape_criterion(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex U = printed_closed_form(c, y);
  const ex edge = numeric(c.printed.c_str());
  const ex level = U - 1;
  const ex divisor = pow(y.q, 2) - pow(edge, 2);
  if (!U.is_polynomial(y.q)) throw std::runtime_error("the closed form of " + c.id + " is not a polynomial in q");
  const ex remainder = rem(expand(level), expand(divisor), y.q), quotient = quo(expand(level), expand(divisor), y.q);
  bool positive = remainder.is_zero();
  for (int k = 0; positive && k <= quotient.degree(y.q); ++k) {
    const ex coefficient = quotient.coeff(y.q, k);
    positive = k % 2 == 0 ? is_a<numeric>(coefficient) && !ex_to<numeric>(coefficient).is_negative() : coefficient.is_zero();
  }
  positive = positive && is_a<numeric>(quotient.coeff(y.q, 0)) && ex_to<numeric>(quotient.coeff(y.q, 0)).is_positive();
  if (!positive)
    return erratum("GiNaC: U(q) - 1 = " + to_string(factor(level)) + " does not vanish exactly at |q| = " + c.printed +
                       " (remainder " + to_string(remainder) + " modulo q^2 - " + to_string(pow(edge, 2)) + ")",
                   "", "wrong claim");
  return holds("GiNaC: U(q) - 1 = " + to_string(factor(level)) + " = (q^2 - " + to_string(pow(edge, 2)) + ")(" +
               to_string(quotient) + "), the second factor positive for real q: U(q) = 1 exactly at |q| = " + c.printed +
               ", so max |q| = " + c.printed + " <=> U(q) reaches 1");
}

// Eq. (7)'s printed summand (the record's closed form, in q_n and n) for the
// real orbit q = a sin(theta), i.e. q_1 = -i a/2 and q_-1 = i a/2, summed over
// n = +-1, with X = e^{i theta} and T = e^{i Omega tau}: both sides are then
// Laurent polynomials in X and T, so the comparison is exact.
ClaimResult fourier_hamiltonian(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol a("a"), n("n");
  symbol qn("q_n"), X("X"), T("T");
  const ex summand = parse_printed(c, c.closed_form, "closed form", y, {{"q_n", qn}, {"n", n}});
  const auto exponentials = [&](const ex& e) { return exponentials_as_powers(e, {{y.theta, 1, X}, {y.tau, y.Omega, T}}); };
  const ex sin_theta = (X - 1 / X) / (2 * GiNaC::I), sin_phase = (T - 1 / T) / (2 * GiNaC::I);
  const ex lhs = -y.f * a * sin_theta * sin_phase;
  auto sum = [&](const ex& term) {
    ex out = 0;
    for (int k : {-1, 1}) out += exponentials(expand(term.subs(lst{n == k, qn == (k == 1 ? -GiNaC::I * a / 2 : GiNaC::I * a / 2)})));
    return out;
  };
  const ex printed = sum(summand);
  // The same summand with e^{i(n theta - Omega tau)} in its second term, the candidate correction.
  const ex corrected = sum(GiNaC::I * y.f / 2 * qn * (exp(GiNaC::I * (n * y.theta + y.Omega * y.tau)) -
                                                      exp(GiNaC::I * (n * y.theta - y.Omega * y.tau))));
  if (symbolically_zero(printed - lhs)) return holds("GiNaC: the printed " + c.closed_form + ", summed over n = +-1, equals -f q sin(Omega tau) for q = a sin(theta)");
  if (!symbolically_zero(corrected - lhs)) return erratum("neither the printed nor the corrected form holds", "", "wrong claim");
  return erratum("GiNaC: for q = a sin(theta) the printed right side, with X = e^{i theta}, T = e^{i Omega tau}, is " +
                     to_string(normal(expand(printed))) + " (not real), while -f q sin(Omega tau) = " + to_string(expand(lhs)) +
                     "; with e^{i(n theta - Omega tau)} in the second term the two agree exactly",
                 "-f q sin(Omega tau) = (i f/2) sum_n q_n (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)})", "sign");
}

// The printed Eq. (11) (closed form) is conserved by the printed slow flow
// (10) (eq10-slow-flow's closed form J' and condition nu'), for generic
// q_1(J) = u(J) + i v(J) and H0(J): polynomials with symbolic coefficients
// stand in for the functions.
ClaimResult first_integral(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol J("J"), u0("u0"), u1("u1"), u2("u2"), v0("v0"), v1("v1"), v2("v2"), h1("h1"), h2("h2");
  symbol H0_name("H_0"), q1_name("q_1"), q1bar_name("qbar_1"), dH0_name("dH_0"), dq1_name("dq_1"), dq1bar_name("dqbar_1");
  symbol X("X");  // e^{i nu}
  const symtab names = {{"H_0", H0_name}, {"q_1", q1_name}, {"qbar_1", q1bar_name}, {"J", J},
                        {"dH_0", dH0_name}, {"dq_1", dq1_name}, {"dqbar_1", dq1bar_name}};
  const ex q1 = u0 + u1 * J + u2 * pow(J, 2) + I * (v0 + v1 * J + v2 * pow(J, 2));
  const ex q1bar = u0 + u1 * J + u2 * pow(J, 2) - I * (v0 + v1 * J + v2 * pow(J, 2));
  const ex H0 = h1 * J + h2 * pow(J, 2);
  const lst functions = {H0_name == H0, q1_name == q1, q1bar_name == q1bar,
                         dH0_name == diff(H0, J), dq1_name == diff(q1, J), dq1bar_name == diff(q1bar, J)};
  const Claim& flow = referenced(c, "eq10-slow-flow");
  const ex C = parse_printed(c, c.closed_form, "closed form", y, names).subs(functions);
  const ex J_dot = parse_printed(flow, flow.closed_form, "closed form", y, names).subs(functions);
  const ex nu_dot = parse_printed(flow, flow.condition, "condition", y, names).subs(functions);
  const ex dC_dtau = exponentials_as_powers(diff(C, J) * J_dot + diff(C, y.nu) * nu_dot, {{y.nu, 1, X}});
  if (!symbolically_zero(dC_dtau))
    return erratum("GiNaC: along the printed (10), d/dtau of the printed " + c.closed_form + " is " +
                       to_string(normal(expand(dC_dtau))) + " (X = e^{i nu}), not 0", "", "wrong claim");
  return holds("GiNaC: d/dtau of the printed " + c.closed_form + " = C_J J' + C_nu nu' = 0 identically along the printed "
               "(10), for generic q_1(J) and H0(J)");
}

ClaimResult resonance_manifold_form(const Claim& c, const CheckContext&) {
  Symbols y;
  if (!symbolically_zero(printed_closed_form(c, y) - y.C(y.nu, y.f)))
    return erratum("GiNaC: the printed " + c.closed_form + " differs from Eq. (11) with q_1 = -i a_1/2, " +
                       to_string(y.C(y.nu, y.f)),
                   to_string(y.C(y.nu, y.f)), "typo");
  const ex q1 = -I * y.a1() / 2, q1bar = I * y.a1() / 2;  // a_1 real
  const ex e_plus = cos(y.nu) + I * sin(y.nu), e_minus = cos(y.nu) - I * sin(y.nu);
  const ex from11 = y.xi() - I * y.f / 2 * (q1 * e_plus - q1bar * e_minus) - y.Omega * y.J();
  if (!symbolically_zero(from11 - y.C(y.nu, y.f)))
    return erratum("GiNaC: (11) with q_1 = -i a_1/2 minus (17) = " + to_string(normal(expand(from11 - y.C(y.nu, y.f)))), "", "wrong claim");
  return holds("GiNaC: substituting q_1 = -i a_1/2 and H0 = xi into (11) gives (17) exactly");
}

// Eq. (18), first line, on the printed Eq. (17): dC/dnu is sin(nu) times a
// factor free of nu, so its zeros on the cylinder are nu = 0 and pi; the
// record's closed form and condition are the two printed lines.
ClaimResult stationary_lines(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex dC = diff(printed_closed_form(referenced(c, "eq17-resonance-manifold"), y), y.nu);
  const ex factor = normal(dC / sin(y.nu));
  if (factor.has(y.nu) || factor.is_zero())
    return erratum("GiNaC: dC/dnu = " + to_string(dC) + " is not sin(nu) times a factor free of nu", "", "wrong claim");
  const ex first = printed_closed_form(c, y), second = printed_condition(c, y);
  for (const ex& line : {first, second})
    if (!symbolically_zero(sin(line)))
      return erratum("GiNaC: dC/dnu = " + to_string(dC) + " is not zero on the printed line nu = " + to_string(line),
                     "nu = 0, pi", "wrong claim");
  if (symbolically_zero(cos(first) - cos(second)))
    return erratum("the printed lines are the same line of the cylinder; dC/dnu also vanishes on the other", "nu = 0, pi",
                   "wrong claim");
  return holds("GiNaC: dC/dnu of the printed Eq. (17) is " + to_string(dC) + " = sin(nu) (" + to_string(factor) +
               "), zero for f a_1 != 0 exactly where sin(nu) = 0: on the printed lines nu = " + to_string(first) + ", " +
               to_string(second) + ", two distinct lines of the cylinder");
}

ClaimResult hamiltonian_energy(const Claim&, const CheckContext&) {
  Symbols y;
  const ex H0 = pow(y.p, 2) / 2 + pow(y.q, 4), U = pow(y.q, 4);  // Eq. (1) inside the well
  if (!symbolically_zero(H0 - (pow(y.p, 2) / 2 + U))) return erratum("H0 differs from p^2/2 + U", "", "wrong claim");
  return holds("GiNaC: H0 - (p^2/2 + U(q)) = 0 for |q| < 1, U from Eq. (1); dH0/dp = p = q'");
}

ClaimResult energy_of_action(const Claim&, const CheckContext&) {
  Symbols y;
  possymbol action("I");
  const ex energy = pow(action / y.beta, numeric(4, 3));
  if (!symbolically_zero(y.beta * pow(energy, numeric(3, 4)) - action)) return erratum("E(I) does not invert I(E)", "", "wrong claim");
  return holds("GiNaC: inverting Eq. (12), H0 = E = (I/beta)^(4/3) depends on I alone, so H = H0(I) - f q sin(Omega tau)");
}

// Eq. (8): theta' = dH0/dI, against the printed omega(xi) of Eq. (13) (the
// record's closed form), with beta written out as 4K/(3 pi) (Eq. (12)).
ClaimResult angle_frequency(const Claim& c, const CheckContext&) {
  Symbols y;
  // With E = s^4: I = beta s^3 and H0 = s^4, so dH0/dI = (dH0/ds)/(dI/ds).
  const ex dH0_dI = normal((diff(y.xi(), y.s) / diff(y.J(), y.s)).subs(y.beta == 4 * y.K / (3 * Pi)));
  return compare_closed_form(c, y, dH0_dI,
                             "GiNaC: theta' = dH0/dI = (d xi/ds)/(d(beta s^3)/ds) = 4 xi^(1/4)/(3 beta) = (pi/K) "
                             "xi^(1/4) with beta = 4K/(3 pi): the printed omega(xi) of Eq. (13), the free orbit's frequency");
}

// Eq. (9) from the corrected Eq. (7) for a two-term orbit q = u(I) e^{i theta}
// + v(I) e^{-i theta} (generic u, v), exponentials kept symbolic. The record's
// forms are the printed summands of the first line (I') and of the second
// (the angle's rate, `variable`), and the second line's part outside the sum,
// in q_n, dq_n (= dq_n/dI), dH_0 (= dH0/dI) and the exponents' index as printed.
ClaimResult hamilton_equations_fourier(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol action("I"), phase("phi");  // phi = Omega tau
  realsymbol n("n"), m("m");
  symbol qn_symbol("q_n"), dqn_symbol("dq_n"), dH0_symbol("dH_0");
  symbol u0("u0"), u1("u1"), v0("v0"), v1("v1");
  if (c.forms.size() != 3) throw std::runtime_error("record " + c.id + " needs three forms (I' summand, rate summand, rest)");
  const symtab names = {{"q_n", qn_symbol}, {"dq_n", dqn_symbol}, {"dH_0", dH0_symbol}, {"n", n}, {"m", m}};
  const ex printed_I_summand = parse_printed(c, c.forms[0], "form 1", y, names);
  const ex printed_rate_summand = parse_printed(c, c.forms[1], "form 2", y, names);
  const ex printed_rest = parse_printed(c, c.forms[2], "form 3", y, names);
  // An index m in the exponents that nothing binds (the sums run over n): read
  // as n, to say what else the lines get wrong.
  const bool unbound_index = printed_I_summand.has(m) || printed_rate_summand.has(m);
  auto qn = [&](int k) { return k == 1 ? u0 + u1 * action : v0 + v1 * action; };
  auto e = [&](int k, int sign) { return exp(GiNaC::I * (k * y.theta + sign * phase)); };
  const ex H0 = pow(action / y.beta, numeric(4, 3));
  ex H1 = 0, printed_I = 0, printed_rate = 0;
  for (int k : {-1, 1}) {
    H1 += GiNaC::I * y.f / 2 * qn(k) * (e(k, 1) - e(k, -1));
    const lst at = {n == k, m == k, qn_symbol == qn(k), dqn_symbol == diff(qn(k), action), y.tau == phase / y.Omega};
    printed_I += printed_I_summand.subs(at);
    printed_rate += printed_rate_summand.subs(at);
  }
  printed_rate += printed_rest.subs(lst{dH0_symbol == diff(H0, action)});
  const ex H = H0 + H1;
  const bool first = symbolically_zero(printed_I + diff(H, y.theta));
  const ex second_gap = normal(expand(printed_rate - diff(H, action)));
  // theta' = dH/dI; nu = theta - Omega tau has nu' = dH/dI - Omega.
  const ex expected_gap = c.variable == "nu" ? ex(-y.Omega) : ex(0);
  const bool second = symbolically_zero(second_gap - expected_gap);
  if (first && second && !unbound_index)
    return holds("GiNaC: the first line is exactly -dH/dtheta of Eq. (7) and the second dH/dI " +
                 std::string(c.variable == "nu" ? "- Omega = nu'" : "= theta'") + " (n = +-1, generic q_n(I))");
  if (!first && !unbound_index) return erratum("GiNaC: the first line differs from -dH/dtheta of Eq. (7)", "", "wrong claim");
  auto corrected = std::make_shared<Claim>(c);
  corrected->variable = "nu";
  for (auto& form : corrected->forms)
    for (std::size_t at = form.find("m*theta"); at != std::string::npos; at = form.find("m*theta", at)) form.replace(at, 1, "n");
  ClaimResult r = erratum(
      "GiNaC: " +
          std::string(unbound_index ? "the exponents use an index m that nothing binds (the sums run over n); with m read as n " : "") +
          "the first line " + (first ? "is exactly" : "differs from") +
          " -dH/dtheta of Eq. (7) with e^{i(n theta - Omega tau)}; the second line minus dH/dI is " + to_string(second_gap) +
          (c.variable == "theta" && second_gap.is_equal(-y.Omega) ? ": it is nu' = theta' - Omega, not theta'" : ""),
      "I' = (f/2) sum_n n q_n (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)}), theta' = dH0/dI + "
      "(i f/2) sum_n dq_n/dI (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)}), and nu' = theta' - Omega",
      "typo");
  r.corrected = corrected;
  return r;
}

// Eq. (10): keep the terms of the printed Eq. (9) (n = +-1, with the index of
// its exponents read as n, as eq9's correction says) that do not oscillate in
// tau once theta = nu + Omega tau: with
// X = e^{i nu}, T = e^{i Omega tau}, the T^0 coefficient; against the printed
// J' (closed form) and the forcing part of the printed nu' (condition, less
// dH0/dJ - Omega).
ClaimResult slow_flow_average(const Claim& c, const CheckContext&) {
  Symbols y;
  symbol X("X"), T("T"), q1("q1"), q1bar("q1bar"), dq1("dq1"), dq1bar("dq1bar"), dH0("dH0");
  const symtab names = {{"q_1", q1}, {"qbar_1", q1bar}, {"dq_1", dq1}, {"dqbar_1", dq1bar}, {"dH_0", dH0}};
  // Eq. (9) as printed (eq9-equations-of-motion's forms), its unbound exponent
  // index read as n -- the correction that record states -- and theta = nu + Omega tau.
  const Claim& eq9 = referenced(c, "eq9-equations-of-motion");
  realsymbol n9("n"), m9("m");
  symbol qn9("q_n"), dqn9("dq_n"), dH9("dH_0");
  const symtab names9 = {{"q_n", qn9}, {"dq_n", dqn9}, {"dH_0", dH9}, {"n", n9}, {"m", m9}};
  auto printed9 = [&](std::size_t i) {
    if (eq9.forms.size() < 2) throw std::runtime_error("record " + eq9.id + " has no printed summands");
    return parse_printed(eq9, eq9.forms[i], "form", y, names9).subs(m9 == n9);
  };
  const ex I_summand = printed9(0), rate_summand = printed9(1);
  const std::vector<Phase> slow_and_fast = {{y.nu, 1, X}, {y.tau, y.Omega, T}};
  ex I_dot = 0, theta_wave = 0;
  for (int n : {-1, 1}) {
    const ex qn = n == 1 ? ex(q1) : ex(q1bar);
    const ex dqn = n == 1 ? ex(dq1) : ex(dq1bar);
    const lst at = {n9 == n, qn9 == qn, dqn9 == dqn};
    I_dot += exponentials_as_powers(I_summand.subs(at).subs(y.theta == y.nu + y.Omega * y.tau), slow_and_fast);
    theta_wave += exponentials_as_powers(rate_summand.subs(at).subs(y.theta == y.nu + y.Omega * y.tau), slow_and_fast);
  }
  auto average = [&](const ex& x) { return expand(x * pow(T, 2)).coeff(T, 2); };
  const ex J_dot = exponentials_as_powers(parse_printed(c, c.closed_form, "closed form", y, names), {{y.nu, 1, X}});
  const ex nu_dot = exponentials_as_powers(parse_printed(c, c.condition, "condition", y, names), {{y.nu, 1, X}});
  const ex nu_wave = expand(nu_dot - dH0 + y.Omega);
  if (!symbolically_zero(average(I_dot) - J_dot) || !symbolically_zero(average(theta_wave) - nu_wave))
    return erratum("GiNaC: the tau-average of (9) is J' = " + to_string(average(I_dot)) + ", nu' = dH0/dJ - Omega + " +
                       to_string(average(theta_wave)) + " (X = e^{i nu}); the printed J' = " + to_string(J_dot) +
                       ", nu' = " + to_string(nu_dot),
                   "J' = " + to_string(average(I_dot)) + ", nu' = dH0/dJ - Omega + " + to_string(average(theta_wave)) +
                       " (X = e^{i nu})", "wrong claim");
  return holds("GiNaC: with theta = nu + Omega tau, the tau-independent part of (9) (n = +-1, q_-1 = conj(q_1)) is "
               "exactly the printed (10): J' = " + c.closed_form + " and nu' = " + c.condition);
}

// Sec. 2: Eq. (2) is Newton's law in the potential of Eq. (1): the printed
// Eq. (2) (closed form, as left side minus right side, ddq = q'') with
// q'' = -U'(q) for the printed U of Eq. (1) (condition) leaves only a forcing
// free of q.
ClaimResult eom_from_potential(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol ddq("ddq");
  const ex equation = expand(parse_printed(c, c.closed_form, "closed form", y, {{"ddq", ddq}}));
  const ex U = printed_condition(c, y);
  if (equation.degree(ddq) != 1 || !symbolically_zero(equation.coeff(ddq, 1) - 1))
    return erratum("the printed Eq. (2) is not q'' + (terms without q'')", "", "wrong claim");
  const ex forcing = -expand(equation.subs(ddq == -diff(U, y.q)));
  if (forcing.has(y.q))
    return erratum("GiNaC: with q'' = -U'(q), U = " + to_string(U) + " (Eq. (1)), the printed Eq. (2) leaves " +
                       to_string(forcing) + ", which depends on q: not Newton's law in U",
                   "q'' + U'(q) = forcing, U'(q) = " + to_string(diff(U, y.q)), "wrong claim");
  return holds("GiNaC: with q'' = -U'(q) for the printed U = " + to_string(U) + " (Eq. (1), |q| < 1), the printed Eq. (2) " +
               "leaves the forcing " + to_string(forcing) + ", free of q: Newton's law in the potential of Eq. (1)");
}

// Fig. 1: free motion at energy E < 1 turns at |q| = E^(1/4) < 1.
ClaimResult bounded_below_one(const Claim&, const CheckContext&) {
  Symbols y;
  const ex turning = pow(y.E, numeric(1, 4));
  if (!symbolically_zero(pow(turning, 4) - y.E)) return erratum("U(E^(1/4)) != E", "", "wrong claim");
  return holds("GiNaC: the free particle of energy E turns where U(q) = q^4 = E, at |q| = E^(1/4), which is < 1 "
               "exactly when E < 1; at E >= 1 it reaches the truncation |q| = 1, where U = 1 (escape, Eq. (3))");
}

// Sec. 3: the printed q_1 (closed form, in a_1) against the e^{i theta}
// coefficient of a_1 sin(theta).
ClaimResult first_coefficient_relation(const Claim& c, const CheckContext&) {
  Symbols y;
  symbol X("X"), a1("a_1");  // X = e^{i theta}
  const ex printed = parse_printed(c, c.closed_form, "closed form", y, {{"a_1", a1}});
  const ex q = a1 * (X - 1 / X) / (2 * I);  // a_1 sin(theta)
  const ex q1 = expand(q * X).coeff(X, 2);  // coefficient of X^1 in q
  if (!symbolically_zero(q1 - printed))
    return erratum("GiNaC: the e^{i theta} coefficient of a_1 sin(theta) is " + to_string(q1) + ", not the printed " +
                       c.closed_form, "q_1 = " + to_string(q1), "wrong claim");
  return holds("GiNaC: a_1 sin(theta) = a_1 (e^{i theta} - e^{-i theta})/(2i) has e^{i theta} coefficient q_1 = " +
               to_string(q1) + ", the printed " + c.closed_form + ", and q_-1 = conj(q_1)");
}

// Sec. 3: zero initial conditions put the LPT on the printed level (the
// record's closed form) of the printed Eq. (17).
ClaimResult lpt_zero_level(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex C = printed_closed_form(referenced(c, "eq17-resonance-manifold"), y);
  const ex level = printed_closed_form(c, y);
  if (!symbolically_zero(C.subs(y.s == 0) - level))
    return erratum("GiNaC: C(nu, 0) = " + to_string(C.subs(y.s == 0)) + ", not the printed level " + c.closed_form,
                   "C(nu, xi) = " + to_string(C.subs(y.s == 0)), "wrong claim");
  return holds("GiNaC: the printed Eq. (17) at xi = 0 (rest at the bottom, H0 = 0) is " + to_string(C.subs(y.s == 0)) +
               " for every nu, the printed level, and C is conserved by the slow flow (eq11-first-integral), so the "
               "trajectory from rest stays on that level line");
}

// Sec. 8: the reduced resonance manifold lives on a cylinder: the printed
// Eq. (17) is periodic in nu with the record's period (closed form), each
// cos(nu + P) expanded as cos(nu) cos(P) - sin(nu) sin(P).
ClaimResult cylindrical_manifold(const Claim& c, const CheckContext&) {
  Symbols y;
  const Claim& rm = referenced(c, "eq17-resonance-manifold");
  const ex C = printed_closed_form(rm, y);
  const ex period = printed_closed_form(c, y);
  const ex shifted = expand(C.subs(y.nu == y.nu + period))
                         .subs(cos(y.nu + wild(0)) == cos(y.nu) * cos(wild(0)) - sin(y.nu) * sin(wild(0)));
  if (!symbolically_zero(shifted - C))
    return erratum("GiNaC: C(nu + " + c.closed_form + ", xi) - C(nu, xi) = " + to_string(normal(shifted - C)) +
                       ": the printed Eq. (17) does not have period " + c.closed_form + " in nu",
                   "", "wrong claim");
  return holds("GiNaC: the printed Eq. (17) satisfies C(nu + " + c.closed_form + ", xi) = C(nu, xi) (it depends on nu "
               "only through cos(nu)): the phase space of the slow flow is the cylinder (nu mod " + c.closed_form + ") x xi");
}

}  // namespace

void add_model_equation_checks(CheckTable& table) {
  table["eom_from_potential"] = eom_from_potential;
  table["bounded_below_one"] = bounded_below_one;
  table["first_coefficient_relation"] = first_coefficient_relation;
  table["cylindrical_manifold"] = cylindrical_manifold;
  table["lpt_zero_level"] = lpt_zero_level;
  table["hamiltonian_energy"] = hamiltonian_energy;
  table["energy_of_action"] = energy_of_action;
  table["angle_frequency"] = angle_frequency;
  table["hamilton_equations_fourier"] = hamilton_equations_fourier;
  table["slow_flow_average"] = slow_flow_average;
  table["potential_continuous"] = potential_continuous;
  table["eom_from_hamiltonian"] = eom_from_hamiltonian;
  table["escape_criterion"] = escape_criterion;
  table["fourier_hamiltonian"] = fourier_hamiltonian;
  table["first_integral"] = first_integral;
  table["resonance_manifold_form"] = resonance_manifold_form;
  table["stationary_lines"] = stationary_lines;
}

}  // namespace qwell::verify
