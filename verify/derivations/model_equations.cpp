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
    return erratum("q^4 differs from 1 at |q| = 1", "");
  return holds("GiNaC: q^4 - 1 = 0 at q = +-1, so U is continuous at the truncation; U < 1 inside");
}

ClaimResult eom_from_hamiltonian(const Claim&, const CheckContext&) {
  Symbols y;
  const ex H0 = pow(y.p, 2) / 2 + pow(y.q, 4);
  const ex H = H0 - y.f * y.q * sin(y.Omega * y.tau);
  // Hamilton: q' = dH/dp = p, p' = -dH/dq, so q'' + 4q^3 = -dH/dq + 4q^3.
  const ex forcing = -diff(H, y.q) + 4 * pow(y.q, 3);
  const ex printed = y.f * cos(y.Omega * y.tau);
  if (diff(H, y.p) != y.p) return erratum("dH/dp != p", "");
  if (symbolically_zero(forcing - printed)) return holds("GiNaC: -dH/dq + 4 q^3 = f cos(Omega tau)");
  const ex corrected = H0 - y.f * y.q * cos(y.Omega * y.tau);
  const bool fixed = symbolically_zero(-diff(corrected, y.q) + 4 * pow(y.q, 3) - printed);
  return erratum("GiNaC: the Hamiltonian (4) gives q'' + 4q^3 = -dH/dq + 4q^3 = " + to_string(forcing) +
                     ", not f cos(Omega tau); at tau = 0 they differ by f",
                 fixed ? "Eq. (2) follows from H = p^2/2 + q^4 - f q cos(Omega tau); with sin, the forcing is "
                         "f sin(Omega tau) (a time shift of pi/(2 Omega), immaterial for the escape thresholds)"
                       : "");
}

ClaimResult escape_criterion(const Claim&, const CheckContext&) {
  Symbols y;
  // U(q) = q^4 reaches 1 exactly at |q| = 1 (and U = 1 beyond): max|q| = 1 <=> U = 1.
  const ex roots = pow(y.q, 4) - 1;
  if (!symbolically_zero(factor(roots) - (y.q - 1) * (y.q + 1) * (pow(y.q, 2) + 1)))
    return erratum("q^4 - 1 does not factor as expected", "");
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
  if (!symbolically_zero(corrected - lhs)) return erratum("neither the printed nor the corrected form holds", "");
  return erratum("GiNaC: for q = a sin(theta) the printed right side is " + to_string(normal(expand(printed))) +
                     " (not real), while -f q sin(Omega tau) = " + to_string(lhs) +
                     "; with e^{i(n theta - Omega tau)} in the second term the two agree exactly",
                 "-f q sin(Omega tau) = (i f/2) sum_n q_n (e^{i(n theta + Omega tau)} - e^{i(n theta - Omega tau)})");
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
  if (!symbolically_zero(dC_dtau)) return erratum("GiNaC: dC/dtau along (10) = " + to_string(normal(expand(dC_dtau))), "");
  return holds("GiNaC: dC/dtau = C_J J' + C_nu nu' = 0 identically along (10), for generic q_1(J) and H0(J); "
               "(10) is Hamiltonian with J' = -dC/dnu, nu' = dC/dJ");
}

ClaimResult resonance_manifold_form(const Claim&, const CheckContext&) {
  Symbols y;
  const ex q1 = -I * y.a1() / 2, q1bar = I * y.a1() / 2;  // a_1 real
  const ex e_plus = cos(y.nu) + I * sin(y.nu), e_minus = cos(y.nu) - I * sin(y.nu);
  const ex from11 = y.xi() - I * y.f / 2 * (q1 * e_plus - q1bar * e_minus) - y.Omega * y.J();
  if (!symbolically_zero(from11 - y.C(y.nu, y.f)))
    return erratum("GiNaC: (11) with q_1 = -i a_1/2 minus (17) = " + to_string(normal(expand(from11 - y.C(y.nu, y.f)))), "");
  return holds("GiNaC: substituting q_1 = -i a_1/2 and H0 = xi into (11) gives (17) exactly");
}

ClaimResult stationary_lines(const Claim&, const CheckContext&) {
  Symbols y;
  const ex dC = diff(y.C(y.nu, y.f), y.nu);
  if (!symbolically_zero(dC - y.f / 2 * y.a1() * sin(y.nu))) return erratum("dC/dnu = " + to_string(dC), "");
  return holds("GiNaC: dC/dnu = (f/2) a_1(xi) sin(nu), zero for f a_1 != 0 exactly at nu = 0, pi");
}

}  // namespace

void add_model_equation_checks(CheckTable& table) {
  table["potential_continuous"] = potential_continuous;
  table["eom_from_hamiltonian"] = eom_from_hamiltonian;
  table["escape_criterion"] = escape_criterion;
  table["fourier_hamiltonian"] = fourier_hamiltonian;
  table["first_integral"] = first_integral;
  table["resonance_manifold_form"] = resonance_manifold_form;
  table["stationary_lines"] = stationary_lines;
}

}  // namespace qwell::verify
