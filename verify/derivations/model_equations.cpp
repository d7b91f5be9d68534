// Sec. 2-3: the model, the Hamiltonian, its Fourier form, the slow flow's
// first integral and the resonance manifold (Eqs. (1)-(3), (7), (11), (17), (18)).
#include <ginac/ginac.h>

#include "check_support.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

ClaimResult potential_continuous(const Claim&, const CheckContext&) {
  Symbols y;
  const ex inside = pow(y.q, 4);
  if (!symbolically_zero(inside.subs(y.q == 1) - 1) || !symbolically_zero(inside.subs(y.q == -1) - 1))
    return erratum("q^4 differs from 1 at |q| = 1", "", "wrong claim");
  return holds("GiNaC: q^4 - 1 = 0 at q = +-1, so U is continuous at the truncation; U < 1 inside");
}

ClaimResult eom_from_hamiltonian(const Claim&, const CheckContext&) {
  Symbols y;
  const ex H0 = pow(y.p, 2) / 2 + pow(y.q, 4);
  const ex H = H0 - y.f * y.q * sin(y.Omega * y.tau);
  // Hamilton: q' = dH/dp = p, p' = -dH/dq, so q'' + 4q^3 = -dH/dq + 4q^3.
  const ex forcing = -diff(H, y.q) + 4 * pow(y.q, 3);
  const ex printed = y.f * cos(y.Omega * y.tau);
  if (diff(H, y.p) != y.p) return erratum("dH/dp != p", "", "wrong claim");
  if (symbolically_zero(forcing - printed)) return holds("GiNaC: -dH/dq + 4 q^3 = f cos(Omega tau)");
  const ex corrected = H0 - y.f * y.q * cos(y.Omega * y.tau);
  const bool fixed = symbolically_zero(-diff(corrected, y.q) + 4 * pow(y.q, 3) - printed);
  return erratum("GiNaC: the Hamiltonian (4) gives q'' + 4q^3 = -dH/dq + 4q^3 = " + to_string(forcing) +
                     ", not f cos(Omega tau); at tau = 0 they differ by f",
                 fixed ? "Eq. (2) follows from H = p^2/2 + q^4 - f q cos(Omega tau); with sin, the forcing is "
                         "f sin(Omega tau): the same forcing shifted in time by pi/(2 Omega), so from rest a different "
                         "initial phase and a different trajectory; escape from rest at given (Omega, f) may differ "
                         "between the two (compare qwell escape --phase cos and --phase sin)"
                       : "", "typo");
}

ClaimResult escape_criterion(const Claim&, const CheckContext&) {
  Symbols y;
  // U(q) = q^4 reaches 1 exactly at |q| = 1 (and U = 1 beyond): max|q| = 1 <=> U = 1.
  const ex roots = pow(y.q, 4) - 1;
  if (!symbolically_zero(factor(roots) - (y.q - 1) * (y.q + 1) * (pow(y.q, 2) + 1)))
    return erratum("q^4 - 1 does not factor as expected", "", "wrong claim");
  return holds("GiNaC: q^4 - 1 = (q-1)(q+1)(q^2+1) has the real roots q = +-1 only, so U(q) = 1 <=> |q| = 1");
}

// Eq. (7) for the real orbit q = a sin(theta), i.e. q_1 = -i a/2 and
// q_-1 = i a/2, with e^{i x} written as cos x + i sin x: both sides are then
// polynomials in the cosines and sines, so the comparison is exact.
ClaimResult fourier_hamiltonian(const Claim&, const CheckContext&) {
  Symbols y;
  realsymbol a("a"), phase("phi");  // phi = Omega tau
  const ex c = cos(y.theta), sn = sin(y.theta), cp = cos(phase), sp = sin(phase);
  auto e = [&](int n, int m) {  // e^{i (n theta + m phi)} for n, m = +-1
    return (c + n * I * sn) * (cp + m * I * sp);
  };
  const ex lhs = -y.f * a * sn * sp;
  ex printed = 0, corrected = 0;
  for (int n : {-1, 1}) {
    const ex qn = n == 1 ? -I * a / 2 : I * a / 2;
    printed += I * y.f / 2 * qn * (e(n, 1) - e(-n, 1));      // e^{-i(n theta - phi)} = e^{i(-n theta + phi)}
    corrected += I * y.f / 2 * qn * (e(n, 1) - e(n, -1));
  }
  if (symbolically_zero(printed - lhs)) return holds("GiNaC: both sides agree for q = a sin(theta)");
  if (!symbolically_zero(corrected - lhs)) return erratum("neither the printed nor the corrected form holds", "", "wrong claim");
  return erratum("GiNaC: for q = a sin(theta) the printed right side is " + to_string(normal(expand(printed))) +
                     " (not real), while -f q sin(Omega tau) = " + to_string(lhs) +
                     "; with e^{i(n theta - Omega tau)} in the second term the two agree exactly",
                 "-f q sin(Omega tau) = (i f/2) sum_n q_n (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)})", "sign");
}

// Eq. (11) is conserved by (10), for generic q_1(J) = u(J) + i v(J) and
// H0(J): polynomials with symbolic coefficients stand in for the functions.
ClaimResult first_integral(const Claim&, const CheckContext&) {
  Symbols y;
  realsymbol J("J"), u0("u0"), u1("u1"), u2("u2"), v0("v0"), v1("v1"), v2("v2"), h1("h1"), h2("h2");
  const ex q1 = u0 + u1 * J + u2 * pow(J, 2) + I * (v0 + v1 * J + v2 * pow(J, 2));
  const ex q1bar = u0 + u1 * J + u2 * pow(J, 2) - I * (v0 + v1 * J + v2 * pow(J, 2));
  const ex H0 = h1 * J + h2 * pow(J, 2);
  const ex e_plus = cos(y.nu) + I * sin(y.nu), e_minus = cos(y.nu) - I * sin(y.nu);
  const ex C = H0 - I * y.f / 2 * (q1 * e_plus - q1bar * e_minus) - y.Omega * J;
  const ex J_dot = -y.f / 2 * (q1 * e_plus + q1bar * e_minus);
  const ex nu_dot = diff(H0, J) - I * y.f / 2 * (diff(q1, J) * e_plus - diff(q1bar, J) * e_minus) - y.Omega;
  const ex dC_dtau = diff(C, J) * J_dot + diff(C, y.nu) * nu_dot;
  if (!symbolically_zero(dC_dtau)) return erratum("GiNaC: dC/dtau along (10) = " + to_string(normal(expand(dC_dtau))), "", "wrong claim");
  return holds("GiNaC: dC/dtau = C_J J' + C_nu nu' = 0 identically along (10), for generic q_1(J) and H0(J); "
               "(10) is Hamiltonian with J' = -dC/dnu, nu' = dC/dJ");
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

ClaimResult stationary_lines(const Claim&, const CheckContext&) {
  Symbols y;
  const ex dC = diff(y.C(y.nu, y.f), y.nu);
  if (!symbolically_zero(dC - y.f / 2 * y.a1() * sin(y.nu))) return erratum("dC/dnu = " + to_string(dC), "", "wrong claim");
  return holds("GiNaC: dC/dnu = (f/2) a_1(xi) sin(nu), zero for f a_1 != 0 exactly at nu = 0, pi");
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
// + v(I) e^{-i theta} (generic u, v), exponentials kept symbolic.
ClaimResult hamilton_equations_fourier(const Claim&, const CheckContext&) {
  Symbols y;
  realsymbol action("I"), phase("phi");  // phi = Omega tau
  symbol u0("u0"), u1("u1"), v0("v0"), v1("v1");
  auto qn = [&](int n) { return n == 1 ? u0 + u1 * action : v0 + v1 * action; };
  auto e = [&](int n, int m) { return exp(GiNaC::I * (n * y.theta + m * phase)); };
  const ex H0 = pow(action / y.beta, numeric(4, 3));
  ex H1 = 0, printed_I = 0, printed_theta = 0;
  for (int n : {-1, 1}) {
    H1 += GiNaC::I * y.f / 2 * qn(n) * (e(n, 1) - e(n, -1));
    printed_I += y.f / 2 * n * qn(n) * (e(n, 1) - e(n, -1));  // m read as n
    printed_theta += GiNaC::I * y.f / 2 * diff(qn(n), action) * (e(n, 1) - e(n, -1));
  }
  printed_theta += diff(H0, action) - y.Omega;
  const ex H = H0 + H1;
  const bool first = symbolically_zero(printed_I + diff(H, y.theta));
  const ex second_gap = normal(expand(printed_theta - diff(H, action)));
  if (!first) return erratum("GiNaC: the first line differs from -dH/dtheta even with m = n", "", "wrong claim");
  if (symbolically_zero(second_gap)) return erratum("the exponents use an unbound index m; with m = n both lines hold", "", "wrong claim");
  return erratum("GiNaC: with m read as n (the exponents use an index m that nothing binds) the first line is exactly "
                     "-dH/dtheta of Eq. (7) with e^{i(n theta - Omega tau)}; the second line minus dH/dI is " +
                     to_string(second_gap) + ": it is nu' = theta' - Omega, not theta'",
                 "I' = (f/2) sum_n n q_n (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)}), theta' = dH0/dI + "
                 "(i f/2) sum_n dq_n/dI (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)}), and nu' = theta' - Omega", "typo");
}

// Eq. (10): keep the terms of Eq. (9) (n = +-1) that do not oscillate in tau
// once theta = nu + Omega tau: with X = e^{i nu}, T = e^{i Omega tau}, the
// T^0 coefficient.
ClaimResult slow_flow_average(const Claim&, const CheckContext&) {
  Symbols y;
  symbol X("X"), T("T"), q1("q1"), q1bar("q1bar"), dq1("dq1"), dq1bar("dq1bar");
  auto e = [&](int n, int m) { return pow(X * T, n) * pow(T, m); };  // e^{i(n theta + m Omega tau)}
  ex I_dot = 0, theta_wave = 0;
  for (int n : {-1, 1}) {
    const ex qn = n == 1 ? ex(q1) : ex(q1bar);
    const ex dqn = n == 1 ? ex(dq1) : ex(dq1bar);
    I_dot += y.f / 2 * n * qn * (e(n, 1) - e(n, -1));
    theta_wave += GiNaC::I * y.f / 2 * dqn * (e(n, 1) - e(n, -1));
  }
  auto average = [&](const ex& x) { return expand(x * pow(T, 2)).coeff(T, 2); };
  const ex J_dot = -y.f / 2 * (q1 * X + q1bar / X);
  const ex nu_wave = -GiNaC::I * y.f / 2 * (dq1 * X - dq1bar / X);
  if (!symbolically_zero(average(I_dot) - J_dot) || !symbolically_zero(average(theta_wave) - nu_wave))
    return erratum("GiNaC: the tau-average of (9) is J' = " + to_string(average(I_dot)), "", "wrong claim");
  return holds("GiNaC: with theta = nu + Omega tau, the tau-independent part of (9) (n = +-1, q_-1 = conj(q_1)) is "
               "exactly (10): J' = -(f/2)(q_1 e^{i nu} + conj(q_1) e^{-i nu}) and the forcing part of nu'");
}

// Sec. 2: Eq. (2) is Newton's law in the potential of Eq. (1).
ClaimResult eom_from_potential(const Claim&, const CheckContext&) {
  Symbols y;
  const ex U = pow(y.q, 4);  // Eq. (1) inside the well
  const ex lhs_minus_rhs = -diff(U, y.q) + y.f * cos(y.Omega * y.tau) - (-4 * pow(y.q, 3) + y.f * cos(y.Omega * y.tau));
  if (!symbolically_zero(lhs_minus_rhs)) return erratum("-U'(q) differs from -4 q^3", "", "wrong claim");
  return holds("GiNaC: q'' = -dU/dq + f cos(Omega tau) with U = q^4 (Eq. (1), |q| < 1) is q'' + 4 q^3 = f cos(Omega tau)");
}

// Fig. 1: free motion at energy E < 1 turns at |q| = E^(1/4) < 1.
ClaimResult bounded_below_one(const Claim&, const CheckContext&) {
  Symbols y;
  const ex turning = pow(y.E, numeric(1, 4));
  if (!symbolically_zero(pow(turning, 4) - y.E)) return erratum("U(E^(1/4)) != E", "", "wrong claim");
  return holds("GiNaC: the free particle of energy E turns where U(q) = q^4 = E, at |q| = E^(1/4), which is < 1 "
               "exactly when E < 1; at E >= 1 it reaches the truncation |q| = 1, where U = 1 (escape, Eq. (3))");
}

// Sec. 3: q_1 = -i a_1/2, the e^{i theta} coefficient of a_1 sin(theta).
ClaimResult first_coefficient_relation(const Claim&, const CheckContext&) {
  Symbols y;
  symbol X("X"), a1("a1");  // X = e^{i theta}
  const ex q = a1 * (X - 1 / X) / (2 * I);  // a_1 sin(theta)
  const ex q1 = expand(q * X).coeff(X, 2);  // coefficient of X^1 in q
  if (!symbolically_zero(q1 + I * a1 / 2)) return erratum("GiNaC: q_1 = " + to_string(q1), "", "wrong claim");
  return holds("GiNaC: a_1 sin(theta) = a_1 (e^{i theta} - e^{-i theta})/(2i) has e^{i theta} coefficient q_1 = " +
               to_string(q1) + " = -i a_1/2, and q_-1 = conj(q_1)");
}

// Sec. 3: zero initial conditions put the LPT on the level C = 0.
ClaimResult lpt_zero_level(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex C = printed_closed_form(referenced(c, "eq17-resonance-manifold"), y);
  if (!symbolically_zero(C.subs(y.s == 0))) return erratum("C(nu, 0) = " + to_string(C.subs(y.s == 0)), "", "wrong claim");
  return holds("GiNaC: the printed Eq. (17) at xi = 0 (rest at the bottom, H0 = 0) is 0 for every nu, and C is conserved "
               "by the slow flow (eq11-first-integral), so the trajectory from rest stays on C(nu, xi) = 0");
}

// Sec. 8: the reduced resonance manifold lives on a cylinder.
ClaimResult cylindrical_manifold(const Claim& c, const CheckContext&) {
  Symbols y;
  const Claim& rm = referenced(c, "eq17-resonance-manifold");
  const ex C = printed_closed_form(rm, y);
  const ex shifted = C.subs(y.nu == y.nu + 2 * Pi).subs(cos(wild(0) + 2 * Pi) == cos(wild(0)));
  if (!symbolically_zero(shifted - C)) return erratum("C(nu + 2 pi) != C(nu)", "", "wrong claim");
  return holds("GiNaC: the printed Eq. (17) depends on nu only through cos(nu), so C(nu + 2 pi, xi) = C(nu, xi): the "
               "phase space of the slow flow is the cylinder (nu mod 2 pi) x xi");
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
