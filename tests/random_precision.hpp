// Random working precisions for the tests, Arb-style: a fixed seed so a
// failure reproduces, and every input printed with the failure.
#pragma once

#include <random>
#include <vector>

namespace qwell::testing {

inline std::vector<long> random_digits(long low, long high, int count, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_int_distribution<long> pick(low, high);
  std::vector<long> out{low, high};
  for (int i = 2; i < count; ++i) out.push_back(pick(generator));
  return out;
}

}  // namespace qwell::testing
