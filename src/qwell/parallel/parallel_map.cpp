#include "qwell/parallel/parallel_map.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>

namespace qwell {

void parallel_for_index(long n, int threads, const std::function<void(long)>& work,
                        const std::function<void(long)>& on_done) {
  long done = 0, first_failure = n;
  std::exception_ptr failure;
#pragma omp parallel for num_threads(std::max(threads, 1)) schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) {
    try {
      work(i);
    } catch (...) {
#pragma omp critical(qwell_parallel_map_failure)
      if (i < first_failure) {
        first_failure = i;
        failure = std::current_exception();
      }
    }
#pragma omp critical(qwell_parallel_map_done)
    {
      ++done;
      if (on_done) on_done(done);
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace qwell
