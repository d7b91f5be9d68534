// The slow (averaged) energy of a trajectory of Eq. (2): H0 with its
// first-order non-resonant fast part removed, the simulated quantity that is
// like for like with the slow-flow energy xi of Eqs. (10) and (28). An
// estimate (double precision, first order in f); its error is stated by
// averaged_energy_error.
#pragma once

#include "qwell/dynamics/taylor_series.hpp"

namespace qwell {

struct AveragedEnergyForcing {
  double Omega, f, phi;   // f g(Omega t + phi), g = cos (Eq. (2)) or sin (Eq. (4))
  ForcingPhase phase = ForcingPhase::cosine;
  double beta;            // Eq. (12): the free frequency is omega(H0) = 4 H0^(1/4) / (3 beta) = (pi/K) H0^(1/4)
};

// The free frequency of the quartic oscillator at energy H0 (Eq. (13)).
double free_frequency(double H0, double beta);

// E = H0 - f (omega q cos(phase) + p sin(phase)) / (2 (omega + Omega)), phase = Omega t + phi (- pi/2 for sin).
double averaged_energy(const AveragedEnergyForcing& forcing, double t, double q, double p);

// The stated error of averaged_energy against the true slow energy: the dropped third-harmonic terms of the
// free orbit (0.1 f H0^(1/4), with |a_3/a_1| = e^-pi (1 + e^-pi)/(1 + e^-3pi) < 0.046) and the second-order
// terms (f^2 H0^(-1/2) / (2 (omega + Omega))), see averaged_energy.cpp.
double averaged_energy_error(const AveragedEnergyForcing& forcing, double H0);

}  // namespace qwell
