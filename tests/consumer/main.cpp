// Prints beta (Eq. (12)) to 30 digits through the installed qwell library.
#include <iostream>

#include "qwell/model/function_catalogue.hpp"

int main() {
  const qwell::CallResult r = qwell::evaluate_call(qwell::parse_call("beta"), 30);
  std::cout << r.value.value << "\n";
  return r.value.certified ? 0 : 1;
}
