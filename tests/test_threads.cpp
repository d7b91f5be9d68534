// Precision is per thread (Boost 1.81's thread-local default precision, set
// by PrecisionScope) and the constants cache is guarded (issue 8 §6): eight
// threads at eight precisions give the single-threaded values, byte for byte.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "qwell/model/constants.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {
// The bits Boost gives a number made from a literal on this thread now.
long bits_of_a_new_interval() { return static_cast<long>(mpfi_get_prec(Interval().backend().data())); }

const std::vector<std::string> kExpressions = {
    "beta", "alpha", "Omega_star", "f_s(1.184)", "xi_tilde(1.184, 0.25)", "xi_tilde(1.115, 0.219)", "b(7)",
    "C(0.3, 0.5, 1.1, 0.2)", "f_esc(1.5)", "xi_jump_mm0(0.3)"};
constexpr int kThreads = 8;

long digits_for_thread(int i) { return 20 + 13 * i; }

CertifiedValue value_of(const std::string& expression, long digits) {
  return evaluate_call(parse_call(expression), digits).value;
}
}  // namespace

TEST(Threads, PrecisionScopeIsPerThread) {
  PrecisionScope outer(200);
  long seen_in_thread = 0, after_scope_in_thread = 0;
  std::thread t([&] {
    const long before = bits_of_a_new_interval();
    {
      PrecisionScope inner(1000);
      seen_in_thread = bits_of_a_new_interval();
    }
    after_scope_in_thread = bits_of_a_new_interval() == before ? 1 : 0;
  });
  t.join();
  EXPECT_GE(seen_in_thread, 1000);
  EXPECT_EQ(after_scope_in_thread, 1);
  EXPECT_GE(bits_of_a_new_interval(), 200);
  EXPECT_LT(bits_of_a_new_interval(), 1000);  // the thread's scope did not reach this thread
}

TEST(Threads, EightThreadsAtDifferentPrecisionsMatchOneThread) {
  // Single-threaded references at the digits each thread will use.
  std::vector<std::vector<std::string>> reference(kThreads);
  for (int i = 0; i < kThreads; ++i)
    for (const auto& e : kExpressions) reference[i].push_back(value_of(e, digits_for_thread(i)).value);

  // Each thread: its own digits (shared cache entries, computed before) and
  // fresh digits no one computed yet (the threads fill the cache together).
  std::vector<std::vector<std::string>> threaded(kThreads), fresh(kThreads);
  std::vector<std::vector<Interval>> fresh_enclosures(kThreads);
  std::vector<std::thread> pool;
  for (int i = 0; i < kThreads; ++i) {
    pool.emplace_back([&, i] {
      for (int repeat = 0; repeat < 2; ++repeat) {
        for (const auto& e : kExpressions) {
          if (repeat == 0) threaded[i].push_back(value_of(e, digits_for_thread(i)).value);
          const CertifiedValue v = value_of(e, digits_for_thread(i) + 5);
          if (repeat == 0) {
            fresh[i].push_back(v.value);
            fresh_enclosures[i].push_back(v.enclosure);
          } else if (fresh[i][&e - &kExpressions[0]] != v.value) {
            fresh[i][&e - &kExpressions[0]] = "changed between repeats";
          }
        }
      }
    });
  }
  for (auto& t : pool) t.join();

  for (int i = 0; i < kThreads; ++i) {
    EXPECT_EQ(threaded[i], reference[i]) << "thread " << i;
    for (std::size_t k = 0; k < kExpressions.size(); ++k) {
      // The fresh values, recomputed here alone, are the same, and their
      // enclosures overlap the references'.
      const CertifiedValue alone = value_of(kExpressions[k], digits_for_thread(i) + 5);
      EXPECT_EQ(fresh[i][k], alone.value) << kExpressions[k] << " thread " << i;
      const CertifiedValue ref = value_of(kExpressions[k], digits_for_thread(i));
      EXPECT_TRUE(overlaps(fresh_enclosures[i][k], ref.enclosure)) << kExpressions[k] << " thread " << i;
    }
  }
}

TEST(Threads, ConstantsByTypedHandle) {
  // constant_value takes a Constant, so a misspelt name does not compile;
  // the stable text names map back to the same handles.
  for (const auto& spec : constant_specs()) {
    ASSERT_NE(find_constant(spec.name), nullptr);
    EXPECT_EQ(find_constant(spec.name)->handle, spec.handle);
    EXPECT_EQ(&constant_spec(spec.handle), &spec);
  }
}

}  // namespace qwell
