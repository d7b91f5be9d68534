// Fuzzes the input side of `qwell check`: the CSV / JSON / table readers, the
// call syntax and exact decimal parsing. Any input must end in items or an
// InputError / ExpressionError: no crash, no hang, bounded memory.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "qwell/check/check_input.hpp"
#include "qwell/model/call_syntax.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {
const std::vector<qwell::TableSpec>& layouts() {
  using qwell::ValueColumn;
  static const std::vector<qwell::TableSpec> specs = {
      {"saddle", "", "", {"Omega"}, {}, {{"xi_s", "xi_s({Omega})", ValueColumn::Kind::value}}, {}},
      {"maximal_energy",
       "",
       "",
       {"Omega", "f"},
       {},
       {{"xi_tilde", "xi_tilde({Omega}, {f})", ValueColumn::Kind::value},
        {"mechanism", "xi_tilde({Omega}, {f})", ValueColumn::Kind::mechanism},
        {"escaped", "xi_tilde({Omega}, {f})", ValueColumn::Kind::escaped},
        {"caption", "", ValueColumn::Kind::text}},
       {}},
  };
  return specs;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    qwell::read_check_input(in, "fuzz", layouts(), [](const qwell::CheckItem& item) {
      try {
        qwell::Call call = qwell::parse_call(item.expression);
        qwell::PrecisionScope scope(128);
        for (const auto& a : call.args) (void)a.to_interval();
      } catch (const qwell::ExpressionError&) {
      }
      if (auto d = qwell::ExactDecimal::parse(item.text)) (void)d->rational_string();
    });
  } catch (const qwell::InputError&) {
  }
  return 0;
}
