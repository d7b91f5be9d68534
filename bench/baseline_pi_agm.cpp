// The baseline that `qwell constants` is timed against: bare MPFR computing pi
// and one AGM at the requested number of digits.
#include <mpfr.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: baseline_pi_agm DIGITS\n");
    return 2;
  }
  const long digits = std::atol(argv[1]);
  const auto bits = static_cast<mpfr_prec_t>(static_cast<double>(digits) * 3.3219280948873623) + 32;
  mpfr_t pi, one, root2, mean;
  mpfr_inits2(bits, pi, one, root2, mean, static_cast<mpfr_ptr>(nullptr));
  mpfr_const_pi(pi, MPFR_RNDN);
  mpfr_set_ui(one, 1, MPFR_RNDN);
  mpfr_sqrt_ui(root2, 2, MPFR_RNDN);
  mpfr_agm(mean, one, root2, MPFR_RNDN);
  std::printf("%.20f %.20f\n", mpfr_get_d(pi, MPFR_RNDN), mpfr_get_d(mean, MPFR_RNDN));
  mpfr_clears(pi, one, root2, mean, static_cast<mpfr_ptr>(nullptr));
  mpfr_free_cache();
  return 0;
}
