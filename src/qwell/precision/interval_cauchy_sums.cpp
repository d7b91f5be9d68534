#include "qwell/precision/interval_cauchy_sums.hpp"

#include <array>

#include "qwell/precision/fixed_limb_float.hpp"

namespace qwell {

struct IntervalCauchySums::Workspace {
  virtual ~Workspace() = default;
  virtual mpfr_prec_t precision() const = 0;
  virtual bool convolve(int k, const std::vector<Interval>& a, const std::vector<Interval>& b, mpfi_ptr out) = 0;
  virtual bool symmetric_square(int k, const std::vector<Interval>& q, mpfi_ptr out) = 0;
  virtual bool horner(const std::vector<Interval>& c, int degree, mpfi_srcptr s, mpfi_ptr out) = 0;
  virtual bool power(mpfi_srcptr x, int n, mpfi_ptr out) = 0;
  virtual void restart() = 0;
};

namespace {

template <int N>
class FixedLimbWorkspace final : public IntervalCauchySums::Workspace {
  using Arithmetic = FixedLimbArithmetic<N>;
  using Number = typename Arithmetic::Number;
  struct Ends {
    Number lo, hi;
  };
  // The fixed-limb copies of one vector's first `count` intervals.
  struct Mirror {
    const std::vector<Interval>* of = nullptr;
    std::vector<Ends> ends;
    int count = 0;
  };

 public:
  explicit FixedLimbWorkspace(mpfr_prec_t precision) : arithmetic_(precision), precision_(precision) {}

  mpfr_prec_t precision() const override { return precision_; }

  [[gnu::flatten]] bool convolve(int k, const std::vector<Interval>& a, const std::vector<Interval>& b, mpfi_ptr out) override {
    arithmetic_.out_of_range = false;
    Mirror* ma = mirrored(a, k, nullptr);
    Mirror* mb = ma ? mirrored(b, k, ma) : nullptr;
    if (!mb) return false;
    const Ends* x = ma->ends.data();
    const Ends* y = mb->ends.data();
    Ends acc = zero(), term;
    for (int i = 0; i <= k; ++i) {
      multiply(term, x[i], y[k - i]);
      add(acc, term);
    }
    return store(out, acc);
  }

  [[gnu::flatten]] bool symmetric_square(int k, const std::vector<Interval>& q, mpfi_ptr out) override {
    arithmetic_.out_of_range = false;
    Mirror* mq = mirrored(q, k, nullptr);
    if (!mq) return false;
    const Ends* x = mq->ends.data();
    Ends acc = zero(), term;
    for (int i = 0; 2 * i < k; ++i) {
      multiply(term, x[i], x[k - i]);
      add(acc, term);
    }
    arithmetic_.twice(acc.lo);  // exact, as MPFI's product by 2
    arithmetic_.twice(acc.hi);
    if (k % 2 == 0) {
      multiply(term, x[k / 2], x[k / 2]);
      add(acc, term);
    }
    return store(out, acc);
  }

  [[gnu::flatten]] bool horner(const std::vector<Interval>& c, int degree, mpfi_srcptr s, mpfi_ptr out) override {
    arithmetic_.out_of_range = false;
    Ends x;
    arithmetic_.from_mpfr(x.lo, &s->left);
    arithmetic_.from_mpfr(x.hi, &s->right);
    if (arithmetic_.out_of_range) return false;
    Mirror* mc = mirrored(c, degree, nullptr);
    if (!mc) return false;
    const Ends* a = mc->ends.data();
    Ends value = a[degree], product;
    for (int j = degree; j-- > 0;) {
      multiply(product, value, x);
      value = product;
      add(value, a[j]);
    }
    return store(out, value);
  }

  [[gnu::flatten]] bool power(mpfi_srcptr x, int n, mpfi_ptr out) override {
    arithmetic_.out_of_range = false;
    Ends base, value, product;
    arithmetic_.from_mpfr(base.lo, &x->left);
    arithmetic_.from_mpfr(base.hi, &x->right);
    arithmetic_.from_mpfr(value.lo, &out->left);  // 1
    arithmetic_.from_mpfr(value.hi, &out->right);
    if (arithmetic_.out_of_range) return false;
    for (int i = 0; i < n; ++i) {
      multiply(product, value, base);
      value = product;
    }
    return store(out, value);
  }

  void restart() override {
    for (Mirror& m : mirrors_) {
      m.of = nullptr;
      m.count = 0;
    }
  }

 private:
  static Ends zero() {
    Ends z;
    Arithmetic::set_zero(z.lo, false);
    Arithmetic::set_zero(z.hi, true);
    return z;
  }
  static int sign(const Number& x) { return x.zero ? 0 : (x.negative ? -1 : 1); }
  static bool less(const Number& x, const Number& y) {
    const int sx = sign(x), sy = sign(y);
    if (sx != sy) return sx < sy;
    const int c = Arithmetic::compare_magnitudes(x, y);
    return sx > 0 ? c < 0 : c > 0;
  }
  // MPFI keeps no -0 as a lower end and no +0 as an upper end.
  static void normalise(Ends& r) {
    if (r.lo.zero) r.lo.negative = false;
    if (r.hi.zero) r.hi.negative = true;
  }

  void down(Number& r, const Number& a, const Number& b) { arithmetic_.template multiply<Rounding::down>(r, a, b); }
  void up(Number& r, const Number& a, const Number& b) { arithmetic_.template multiply<Rounding::up>(r, a, b); }

  // r = a b as mpfi_mul: the least end product rounded down, the greatest rounded up, chosen by the
  // ends' signs (zero counts as either sign, nonnegative tested first, as MPFI tests).
  void multiply(Ends& r, const Ends& a, const Ends& b) {
    const bool a_nonnegative = sign(a.lo) >= 0, a_nonpositive = sign(a.hi) <= 0;
    const bool b_nonnegative = sign(b.lo) >= 0, b_nonpositive = sign(b.hi) <= 0;
    // The ends whose product is the least (lo_a lo_b) and the greatest (hi_a hi_b).
    const Number *lo_a, *lo_b, *hi_a, *hi_b;
    auto ends = [&](const Number& w, const Number& x, const Number& y, const Number& z) {
      lo_a = &w, lo_b = &x, hi_a = &y, hi_b = &z;
    };
    if (a_nonnegative) {
      if (b_nonnegative) ends(a.lo, b.lo, a.hi, b.hi);
      else if (b_nonpositive) ends(a.hi, b.lo, a.lo, b.hi);
      else ends(a.hi, b.lo, a.hi, b.hi);
    } else if (a_nonpositive) {
      if (b_nonnegative) ends(a.lo, b.hi, a.hi, b.lo);
      else if (b_nonpositive) ends(a.hi, b.hi, a.lo, b.lo);
      else ends(a.lo, b.hi, a.lo, b.lo);
    } else if (b_nonnegative) {
      ends(a.lo, b.hi, a.hi, b.hi);
    } else if (b_nonpositive) {
      ends(a.hi, b.lo, a.lo, b.lo);
    } else {  // both contain zero inside: two candidates for each end
      Number other;
      down(r.lo, a.lo, b.hi);
      down(other, a.hi, b.lo);
      if (less(other, r.lo)) r.lo = other;
      up(r.hi, a.lo, b.lo);
      up(other, a.hi, b.hi);
      if (less(r.hi, other)) r.hi = other;
      normalise(r);
      return;
    }
    down(r.lo, *lo_a, *lo_b);
    up(r.hi, *hi_a, *hi_b);
    normalise(r);
  }

  // acc = acc + term as mpfi_add.
  void add(Ends& acc, const Ends& term) {
    arithmetic_.template add<Rounding::down>(acc.lo, acc.lo, term.lo);
    arithmetic_.template add<Rounding::up>(acc.hi, acc.hi, term.hi);
    normalise(acc);
  }

  bool store(mpfi_ptr out, const Ends& r) {
    if (arithmetic_.out_of_range) return false;
    return arithmetic_.to_mpfr(&out->left, r.lo) && arithmetic_.to_mpfr(&out->right, r.hi);
  }

  // v[0..k] in fixed limbs (a call with k = 0 starts the vector over), in a mirror other than `keep`.
  // Nothing when one of them is out of reach.
  Mirror* mirrored(const std::vector<Interval>& v, int k, const Mirror* keep) {
    Mirror* m = nullptr;
    for (Mirror& candidate : mirrors_)
      if (candidate.of == &v) m = &candidate;
    if (!m) {
      if (&mirrors_[next_] == keep) next_ = (next_ + 1) % mirrors_.size();
      m = &mirrors_[next_];
      next_ = (next_ + 1) % mirrors_.size();
      m->of = &v;
      m->count = 0;
    }
    if (k == 0) m->count = 0;
    const auto size = static_cast<std::size_t>(k + 1);
    if (m->ends.size() < size) m->ends.resize(size + size / 2 + 8);
    for (; m->count <= k; ++m->count) {
      mpfi_srcptr x = v[static_cast<std::size_t>(m->count)].backend().data();
      Ends& e = m->ends[static_cast<std::size_t>(m->count)];
      arithmetic_.from_mpfr(e.lo, &x->left);
      arithmetic_.from_mpfr(e.hi, &x->right);
    }
    if (arithmetic_.out_of_range) {
      m->of = nullptr;
      m->count = 0;
      return nullptr;
    }
    return m;
  }

  Arithmetic arithmetic_;
  mpfr_prec_t precision_;
  std::array<Mirror, 4> mirrors_;  // q, q^2 and the first variation's two columns
  std::size_t next_ = 0;
};

// The workspace for `out`'s precision, when scratch has it too and the fixed limbs reach it.
IntervalCauchySums::Workspace* workspace(std::unique_ptr<IntervalCauchySums::Workspace>& w, const Interval& out,
                                         const Interval& scratch) {
  const mpfr_prec_t bits = mpfi_get_prec(out.backend().data());
  if (mpfi_get_prec(scratch.backend().data()) != bits) return nullptr;
  if (!w || w->precision() != bits) w = for_limb_count<IntervalCauchySums::Workspace, FixedLimbWorkspace>(bits, bits);
  return w.get();
}

}  // namespace

IntervalCauchySums::IntervalCauchySums() = default;
IntervalCauchySums::~IntervalCauchySums() = default;
IntervalCauchySums::IntervalCauchySums(const IntervalCauchySums&) {}
IntervalCauchySums& IntervalCauchySums::operator=(const IntervalCauchySums& other) {
  if (this != &other) workspace_.reset();
  return *this;
}

bool IntervalCauchySums::convolve(int k, const std::vector<Interval>& a, const std::vector<Interval>& b, Interval& out,
                                  const Interval& scratch) {
  Workspace* w = workspace(workspace_, out, scratch);
  return w && w->convolve(k, a, b, out.backend().data());
}

bool IntervalCauchySums::horner(const std::vector<Interval>& c, int degree, const Interval& s, Interval& out) {
  Workspace* w = workspace(workspace_, out, out);
  return w && w->horner(c, degree, s.backend().data(), out.backend().data());
}

bool IntervalCauchySums::power(const Interval& x, int n, Interval& out) {
  Workspace* w = workspace(workspace_, out, x);
  return w && w->power(x.backend().data(), n, out.backend().data());
}

void IntervalCauchySums::restart() {
  if (workspace_) workspace_->restart();
}

bool IntervalCauchySums::symmetric_square(int k, const std::vector<Interval>& q, Interval& out, const Interval& scratch) {
  Workspace* w = workspace(workspace_, out, scratch);
  return w && w->symmetric_square(k, q, out.backend().data());
}

}  // namespace qwell
