// qwell._qwell: the pybind11 layer. Only conversions live here: the
// mathematics is the library's (function_catalogue, check_rows,
// reference_run, certified_escape), the vectorized path faithful_evaluate.
// The package qwell (python/qwell/__init__.py) is the public face.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "certified_value.hpp"
#include "check_binding.hpp"
#include "escape_binding.hpp"
#include "faithful_evaluate.hpp"
#include "qwell/model/function_catalogue.hpp"

namespace py = pybind11;
using namespace qwell;
using namespace qwell::python;

namespace {

constexpr long kMaxDigits = 1000000;  // as `qwell eval --digits`

long checked_digits(long digits) {
  if (digits < 1 || digits > kMaxDigits)
    throw std::invalid_argument("digits: expected a whole number from 1 to " + std::to_string(kMaxDigits) + ", got " +
                                std::to_string(digits));
  return digits;
}

// evaluate_call with the nearest double decided: raised past `digits` only
// where those digits' enclosure straddles the midpoint of two doubles.
Certified evaluate_certified(const Call& call, long digits) {
  CallResult r = evaluate_call(call, digits);
  Certified c = certified_from(r.value, digits);
  for (long more : {40L, 80L, 160L}) {
    if (!c.certified || !std::isnan(c.nearest) || more <= digits) continue;
    const Certified finer = certified_from(evaluate_call(call, more).value, more);
    c.nearest = finer.nearest;
  }
  c.mechanism = r.mechanism;
  c.escaped = r.escaped;
  return c;
}

Certified eval_expression(const std::string& expression, long digits) {
  checked_digits(digits);
  const Call call = parse_call(expression);
  py::gil_scoped_release release;
  return evaluate_certified(call, digits);
}

Certified constant(const std::string& name, long digits) {
  checked_digits(digits);
  const Call call = parse_call(name);
  if (!call.args.empty() || call.name != name)
    throw std::invalid_argument("constant: expected a constant's name such as beta, got '" + name +
                                "' (qwell.eval evaluates calls)");
  if (!resolve(call).params.empty()) throw std::invalid_argument(name + " is a function: qwell.eval('" + name + "(...)')");
  py::gil_scoped_release release;
  return evaluate_certified(call, digits);
}

py::list names() {
  py::list out;
  for (const auto& s : function_specs()) {
    py::dict d;
    d["name"] = s.name;
    d["signature"] = s.signature();
    d["params"] = s.params;
    d["equation"] = s.equation;
    d["domain"] = s.domain;
    d["description"] = s.description;
    out.append(d);
  }
  return out;
}

const FunctionSpec& spec_for(const std::string& name, std::size_t arity) {
  Call call;
  call.name = name;
  call.args.assign(arity, *ExactDecimal::parse("0"));
  return resolve(call);
}

int checked_threads(int threads) {
  if (threads < 1 || threads > 9999)
    throw std::invalid_argument("threads: expected a whole number from 1 to 9999, got " + std::to_string(threads));
  return threads;
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;


// The faithful doubles and their status codes, computed without the GIL.
py::tuple run_evaluation(const FunctionSpec& spec, const Columns& columns, int threads) {
  py::array_t<double> out(static_cast<py::ssize_t>(columns.n));
  py::array_t<std::int8_t> status(static_cast<py::ssize_t>(columns.n));
  double* o = out.mutable_data();
  std::int8_t* s = status.mutable_data();
  {
    py::gil_scoped_release release;
    evaluate_faithfully(spec, columns, o, s, threads);
  }
  return py::make_tuple(out, status);
}

py::tuple evaluate_doubles(const std::string& name, const std::vector<DoubleArray>& arrays, int threads) {
  checked_threads(threads);
  const FunctionSpec& spec = spec_for(name, arrays.size());
  Columns columns;
  columns.n = arrays.empty() ? 1 : static_cast<std::size_t>(arrays[0].size());
  for (const auto& a : arrays) {
    if (static_cast<std::size_t>(a.size()) != columns.n) throw std::invalid_argument("arrays of different lengths");
    columns.doubles.push_back(a.data());
  }
  return run_evaluation(spec, columns, threads);
}

py::tuple evaluate_decimals(const std::string& name, const std::vector<std::vector<std::string>>& texts, int threads) {
  checked_threads(threads);
  const FunctionSpec& spec = spec_for(name, texts.size());
  std::vector<std::vector<ExactDecimal>> decimals(texts.size());
  Columns columns;
  columns.n = texts.empty() ? 1 : texts[0].size();
  for (std::size_t a = 0; a < texts.size(); ++a) {
    if (texts[a].size() != columns.n) throw std::invalid_argument("arrays of different lengths");
    decimals[a].reserve(columns.n);
    for (std::size_t i = 0; i < columns.n; ++i) {
      auto d = ExactDecimal::parse(texts[a][i]);
      if (!d)
        throw std::invalid_argument(spec.signature() + ": " + spec.params[a] + " at element " + std::to_string(i) +
                                    ": expected a decimal such as 0.25, got '" + texts[a][i] + "'");
      decimals[a].push_back(*d);
    }
    columns.decimals.push_back(&decimals[a]);
  }
  return run_evaluation(spec, columns, threads);
}

py::dict check(const std::vector<std::pair<std::string, std::string>>& rows, const TolerancePicks& picks) {
  const Tolerance t = tolerance_from(picks);
  std::vector<CheckRow> input;
  for (const auto& [expr, value] : rows) input.push_back({expr, value});
  CheckReport report;
  {
    py::gil_scoped_release release;
    report = check_rows(input, t);
  }
  py::dict d;
  d["tolerance"] = report.tolerance;
  d["ulps_format"] = report.ulps_format;
  d["rows"] = report.rows;
  d["functions"] = report.functions;
  d["hint"] = report.hint;
  d["passed"] = report.passed;
  d["failed"] = report.failed;
  d["uncertified"] = report.uncertified;
  return d;
}

EscapeOutcome escape(const std::string& Omega, const std::string& f, const std::string& T, const std::string& phase,
                     const std::string& phi, const std::string& integrator, bool certify, long certify_digits) {
  const EscapeRequest request = escape_request(Omega, f, T, phase, phi, integrator, certify, certify_digits);
  py::gil_scoped_release release;
  return run_escape(request);
}

py::object optional_certified(const std::optional<CertifiedEscapeResult>& proof, bool present, const Certified& c) {
  if (!proof || !present) return py::none();
  return py::cast(c);
}

}  // namespace

PYBIND11_MODULE(_qwell, m) {
  m.doc() = "qwell's certified model (the C++ library), bound with pybind11; use the package qwell.";

  py::class_<Certified>(m, "Certified", R"doc(A certified value: an enclosure proved to contain the true value.

Attributes: value (the correctly rounded decimal string, to `digits` significant digits, when
certified), radius (the true value lies within value +- radius), digits, certified (bool),
reason (why not certified, else ''), mechanism ('MM0', 'SM', 'MMpi' where it applies, else ''),
escaped, lower and upper (the enclosure, rounded outward to 20 digits).
float(x) is the nearest double to the true value (NaN where it could not be decided);
str(x) is the decimal.)doc")
      .def_readonly("value", &Certified::value, "the decimal, correctly rounded to `digits` digits when certified")
      .def_readonly("radius", &Certified::radius, "the true value lies in [value - radius, value + radius]")
      .def_readonly("digits", &Certified::digits, "significant digits of `value`")
      .def_readonly("certified", &Certified::certified, "whether `value` is proved correctly rounded")
      .def_readonly("reason", &Certified::reason, "why it is not certified ('' when it is)")
      .def_readonly("mechanism", &Certified::mechanism, "the mechanism that sets the value ('' where none)")
      .def_readonly("escaped", &Certified::escaped, "xi_tilde: clipped at 1, the particle escapes")
      .def_readonly("lower", &Certified::lower, "lower bound of the enclosure, rounded down to 20 digits")
      .def_readonly("upper", &Certified::upper, "upper bound of the enclosure, rounded up to 20 digits")
      .def("__float__", [](const Certified& c) { return c.nearest; }, "the nearest double to the true value")
      .def("__str__", [](const Certified& c) { return c.value.empty() ? "NOT CERTIFIED: " + c.reason : c.value; })
      .def("__repr__", &Certified::repr);

  py::class_<Converged>(m, "Converged", R"doc(A converged reference number: two runs, the second at about twice the
digits, agree on it to `digits` significant digits (not a proof). Attributes: value (the
decimal string to those digits), digits; float(x) gives it as a double.)doc")
      .def_readonly("value", &Converged::value, "the decimal two runs agree on")
      .def_readonly("digits", &Converged::digits, "the significant digits they agree on")
      .def("__float__", [](const Converged& c) { return c.number; })
      .def("__str__", [](const Converged& c) { return c.value; })
      .def("__repr__", &Converged::repr);

  py::class_<EscapeOutcome>(m, "EscapeResult", R"doc(The answer to "does the particle starting from rest leave the
well before T?" with the analysis of Secs. 4-5 beside it; the attributes are the fields of
`qwell escape --format json` (result_class is its "class"). Reference numbers are Converged,
double-precision ones (taylor-double, dopri5, rkf78, and max |q|, max energy of every run)
floats (estimates), the analysis and the proof's enclosures Certified.)doc")
      .def_property_readonly("Omega", [](const EscapeOutcome& o) { return o.problem.Omega.text(); })
      .def_property_readonly("f", [](const EscapeOutcome& o) { return o.problem.f.text(); })
      .def_property_readonly("T", [](const EscapeOutcome& o) { return o.problem.T.text(); })
      .def_property_readonly("phase", [](const EscapeOutcome& o) { return o.problem.phase == ForcingPhase::cosine ? "cos" : "sin"; })
      .def_property_readonly("escaped", [](const EscapeOutcome& o) { return o.result.escaped; }, "the verdict of the run")
      .def_property_readonly("t_escape", [](const EscapeOutcome& o) -> py::object {
            if (!o.result.escaped) return py::none();
            if (o.result.t_escape_digits > 0)
              return py::cast(Converged{o.result.t_escape_text, o.result.t_escape_digits, o.result.t_escape});
            return py::float_(o.result.t_escape);
          }, "escape time: Converged (reference), a float (estimates), None without escape")
      .def_property_readonly("t_escape_digits", [](const EscapeOutcome& o) -> py::object {
            if (o.result.escaped && o.result.t_escape_digits > 0) return py::int_(o.result.t_escape_digits);
            return py::none();
          })
      .def_property_readonly("max_abs_q", [](const EscapeOutcome& o) { return o.result.max_abs_q; }, "an estimate")
      .def_property_readonly("max_energy", [](const EscapeOutcome& o) { return o.result.max_energy; }, "an estimate")
      .def_property_readonly("first_beat_max_energy", [](const EscapeOutcome& o) -> py::object {
            if (o.result.first_beat_max_energy < 0) return py::none();
            return py::float_(o.result.first_beat_max_energy);
          })
      .def_property_readonly("result_class", [](const EscapeOutcome& o) { return result_class_name(o.result.result_class); },
                             "converged, unresolved or estimate (the JSON's \"class\")")
      .def_property_readonly("digits_used", [](const EscapeOutcome& o) { return o.result.digits_used; })
      .def_property_readonly("log10_variational_growth", [](const EscapeOutcome& o) -> py::object {
            if (!(o.result.log10_variational_growth > 0)) return py::none();
            return py::float_(o.result.log10_variational_growth);
          })
      .def_readonly("xi_tilde", &EscapeOutcome::xi_tilde, "Eq. (28) at (Omega, f), Certified to 10 digits")
      .def_readonly("f_esc", &EscapeOutcome::f_esc, "the escape envelope at Omega, Certified to 10 digits")
      .def_readonly("mechanism", &EscapeOutcome::mechanism)
      .def_property_readonly("integrator", [](const EscapeOutcome& o) { return integrator_name(o.result.integrator); })
      .def_readonly("first_beat_end", &EscapeOutcome::first_beat_end, "end of the LPT's first beat (an estimate)")
      .def_property_readonly("agreement", [](const EscapeOutcome& o) -> py::object {
            if (o.result.result_class == ResultClass::estimate) return py::none();
            return py::float_(o.result.agreement);
          }, "reference: largest relative difference of the last two runs")
      .def_property_readonly("certified", [](const EscapeOutcome& o) -> py::object {
            if (!o.proof) return py::none();
            return py::bool_(o.proof->verdict != CertifiedVerdict::undecided);
          }, "certify=True: whether the verdict is proved (None without certify)")
      .def_property_readonly("certified_verdict", [](const EscapeOutcome& o) -> py::object {
            if (!o.proof) return py::none();
            return py::str(certified_verdict_name(o.proof->verdict));
          }, "escape, no-escape or undecided")
      .def_property_readonly("t_escape_enclosure", [](const EscapeOutcome& o) {
            return optional_certified(o.proof, o.proof && o.proof->verdict == CertifiedVerdict::escape, o.t_escape_enclosure);
          })
      .def_property_readonly("no_escape_until", [](const EscapeOutcome& o) -> py::object {
            if (!o.proof || o.proof->verdict != CertifiedVerdict::no_escape) return py::none();
            return py::str(o.problem.T.text());
          })
      .def_property_readonly("max_abs_q_enclosure", [](const EscapeOutcome& o) {
            return optional_certified(o.proof, o.proof && o.proof->verdict == CertifiedVerdict::no_escape, o.max_abs_q_enclosure);
          })
      .def_property_readonly("max_energy_enclosure", [](const EscapeOutcome& o) {
            return optional_certified(o.proof, o.proof && o.proof->verdict == CertifiedVerdict::no_escape, o.max_energy_enclosure);
          })
      .def_property_readonly("enclosed_until", [](const EscapeOutcome& o) { return optional_certified(o.proof, true, o.enclosed_until); })
      .def_property_readonly("certified_digits_used", [](const EscapeOutcome& o) -> py::object {
            if (!o.proof) return py::none();
            return py::int_(o.certified_digits);
          })
      .def_property_readonly("undecided_reason", [](const EscapeOutcome& o) -> py::object {
            if (!o.proof || o.proof->reason.empty()) return py::none();
            return py::str(o.proof->reason);
          });

  m.def("names", &names, "Every function and constant, as `qwell eval --list` lists them: dicts with name, "
                         "signature, params, equation, domain, description.");
  m.def("constant", &constant, py::arg("name"), py::arg("digits") = 30,
        "The constant `name` (beta, alpha, Omega_star, ...) certified to `digits` significant digits: a Certified.");
  m.def("eval", &eval_expression, py::arg("expr"), py::arg("digits") = 30,
        "One certified value, as `qwell eval EXPR --digits D`: 'xi_tilde(1.184, 0.25)' with exact decimal "
        "arguments. A Certified; NOT CERTIFIED is its status (certified False, reason), never an exception.");
  m.def("_evaluate_doubles", &evaluate_doubles, py::arg("name"), py::arg("arrays"), py::arg("threads"));
  m.def("_evaluate_decimals", &evaluate_decimals, py::arg("name"), py::arg("texts"), py::arg("threads"));
  m.def(
      "_check",
      [](const std::vector<std::pair<std::string, std::string>>& rows, const std::optional<std::string>& tolerance,
         const std::optional<long>& digits, const std::optional<std::string>& rel_tol,
         const std::optional<std::string>& abs_tol, const std::optional<std::string>& ulps, bool faithful_binary64,
         bool faithful_binary32, const std::optional<long>& format_bits) {
        return check(rows, {tolerance, digits, rel_tol, abs_tol, ulps, faithful_binary64, faithful_binary32, format_bits});
      },
      py::arg("rows"), py::arg("tolerance"), py::arg("digits"), py::arg("rel_tol"), py::arg("abs_tol"), py::arg("ulps"),
      py::arg("faithful_binary64"), py::arg("faithful_binary32"), py::arg("format_bits"));
  m.def("_escape", &escape, py::arg("Omega"), py::arg("f"), py::arg("T"), py::arg("phase"), py::arg("phi"),
        py::arg("integrator"), py::arg("certify"), py::arg("certify_digits"));
  m.attr("__version__") = QWELL_VERSION;
}
