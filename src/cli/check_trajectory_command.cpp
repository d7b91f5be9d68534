#include "check_trajectory_command.hpp"

#include <fmt/format.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "escape_command.hpp"
#include "tolerance_options.hpp"
#include "qwell/check/check_text.hpp"
#include "qwell/check/trajectory_check.hpp"
#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/reference_run.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::cli {

void setup_check_trajectory(CLI::App& app, CheckTrajectoryOptions& o) {
  app.add_option("file", o.file, "CSV (t,q[,p][,H]) or JSON [{t, q, p, H}]; - reads standard input")->required();
  app.add_option("--Omega", o.Omega, "forcing frequency, a positive decimal")->required();
  app.add_option("--f", o.f, "forcing amplitude, a positive decimal")->required();
  app.add_option("--phase", o.phase, "forcing f cos(Omega t + phi) as Eq. (2) (cos, default) or f sin(...) (sin)");
  app.add_option("--phi", o.phi, "phase offset phi of the forcing (default 0)");
  app.add_option("--q0", o.q0, "initial displacement (default 0)");
  app.add_option("--p0", o.p0, "initial velocity (default 0)");
  add_tolerance_options(app, o.tolerance, "--ulps");
  app.add_option("--format", o.format, "text, json or junit (default text)");
  app.add_option("--certify-digits", o.certify_digits,
                 "digits of the certified run: auto (default: from the reference run's first-variation growth) or D");
  app.add_option("--escape-time", o.escape_time,
                 "your escape time T, or none (no escape up to your last sample); else the file's escape record");
  app.add_option("--horizon", o.horizon,
                 "end of the certified run (default: the last sample, or your escape time if later)");
  app.footer(
      "Each sample's q, p (and H = p^2/2 + q^4) are decided against the certified enclosure of the true orbit at\n"
      "that time, as `qwell check` decides a row, with the same tolerances (default: faithful rounding of the\n"
      "decimal; --faithful-binary64 and --ulps N for a double-precision integrator, the ulp as `qwell check --help`\n"
      "defines it). The escape time is judged by the same tolerance. A last record escape,T or\n"
      "escape,none states your escape verdict. Exit 0 all pass, 1 a sample or the escape verdict failed or is\n"
      "uncertified, 2 unusable input (file:line), including a sample past the true escape.");
}

namespace {

ExactDecimal parse_decimal(const std::string& text, const std::string& option) {
  auto d = ExactDecimal::parse(text);
  if (!d) throw UsageError(option + ": expected a decimal such as 0.5, got '" + text + "'");
  return *d;
}

std::string xml(const std::string& s) { return xml_text(s); }
std::string json(const std::string& s) { return nlohmann::json(valid_utf8(s)).dump(); }

// The input as a seekable stream read twice (validated whole first: bad
// input is exit 2 before anything is printed; the horizon and the digits of
// the certified run need the last sample time). Standard input and other
// non-seekable files are copied to an anonymous temporary file first, in
// bounded memory, and read from there.
class Source {
 public:
  explicit Source(const std::string& file) {
    if (file == "-") {
      name_ = "stdin";
      spool(std::cin);
      return;
    }
    name_ = file;
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) throw UsageError("cannot read '" + visible_text(file) + "'");
    if (S_ISDIR(st.st_mode)) throw UsageError("'" + visible_text(file) + "' is a folder; expected a CSV or JSON file");
    if (S_ISREG(st.st_mode)) return;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw UsageError("cannot read '" + visible_text(file) + "'");
    spool(in);
  }
  ~Source() {
    if (spool_) std::fclose(spool_);
  }
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  const std::string& name() const { return name_; }

  // A fresh stream from the start.
  std::istream& open() {
    stream_.reset();
    buffer_.reset();
    if (spool_) {
      std::rewind(spool_);
      buffer_ = std::make_unique<FileBuffer>(spool_);
      stream_ = std::make_unique<std::istream>(buffer_.get());
      return *stream_;
    }
    auto file = std::make_unique<std::ifstream>(name_, std::ios::binary);
    if (!*file) throw UsageError("cannot read '" + visible_text(name_) + "'");
    stream_ = std::move(file);
    return *stream_;
  }

 private:
  // A read buffer over a C FILE (the temporary file).
  struct FileBuffer : std::streambuf {
    explicit FileBuffer(std::FILE* f) : file(f) {}
    int_type underflow() override {
      const std::size_t n = std::fread(data, 1, sizeof data, file);
      if (n == 0) return traits_type::eof();
      setg(data, data, data + n);
      return traits_type::to_int_type(data[0]);
    }
    std::FILE* file;
    char data[1 << 16];
  };

  void spool(std::istream& in) {
    spool_ = std::tmpfile();  // removed when closed
    if (!spool_) throw std::runtime_error("cannot create a temporary file for standard input");
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
      if (std::fwrite(chunk, 1, static_cast<std::size_t>(in.gcount()), spool_) != static_cast<std::size_t>(in.gcount()))
        throw std::runtime_error("cannot write the temporary copy of standard input");
  }

  std::string name_;
  std::FILE* spool_ = nullptr;
  std::unique_ptr<FileBuffer> buffer_;
  std::unique_ptr<std::istream> stream_;
};

struct Survey {  // pass 1
  long samples = 0;
  std::string last_t;
  long max_supplied_digits = 0;
  std::optional<EscapeClaim> claim;
  TrajectoryColumns columns;
};

// The streamed report, in one of three formats; finish() always completes the document.
class Report {
 public:
  Report(std::ostream& out, Format format, std::string file, const Tolerance& tolerance)
      // The file name is the one echoed input: valid UTF-8 for JSON, and
      // control characters shown as \xNN for text and XML (check_text).
      : out_(out), format_(format), file_(format == Format::json ? valid_utf8(file) : visible_text(file)),
        tolerance_(tolerance) {}

  void begin(const std::string& setup_text, const nlohmann::ordered_json& setup, long tests) {
    if (format_ == Format::json) {
      out_ << "{\n  \"file\": " << json(file_) << ",\n  \"tolerance\": "
           << json(tolerance_.describe()) << ",\n  \"run\": " << setup.dump() << ",\n  \"samples\": [\n";
    } else if (format_ == Format::junit) {
      out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"qwell check-trajectory "
           << xml(file_) << "\" tests=\"" << tests << "\">\n";
    } else {
      out_ << setup_text << "\n";
    }
  }

  void sample(const SampleVerdict& v) {
    switch (v.verdict) {
      case Verdict::pass: ++passed_; break;
      case Verdict::fail: ++failed_; break;
      case Verdict::uncertified: ++uncertified_; break;
    }
    const bool pass = v.verdict == Verdict::pass;
    if (!pass && first_not_passed_.empty())
      first_not_passed_ = fmt::format("{}:{} t = {} ({})", file_, v.line, v.t, verdict_name(v.verdict));
    if (v.verdict != Verdict::uncertified) {
      if (v.correct_digits == 0) {
        if (noise_from_.empty()) noise_from_ = fmt::format("t = {} ({}:{})", v.t, file_, v.line);
      } else {
        noise_from_.clear();
      }
      const double e = v.absolute_error.empty() ? 0 : std::stod(v.absolute_error);
      if (e > largest_) {
        largest_ = e;
        largest_text_ = fmt::format("{} at t = {} ({}:{})", v.absolute_error, v.t, file_, v.line);
      }
    }
    const std::string name = verdict_name(v.verdict);
    if (format_ == Format::json) {
      nlohmann::ordered_json j;
      j["line"] = v.line;
      j["t"] = v.t;
      for (const CellVerdict& c : v.cells) {
        nlohmann::ordered_json cell;
        cell["value"] = c.value;
        cell["reference"] = c.reference;
        cell["absolute_error"] = c.absolute_error;
        cell["correct_digits"] = c.correct_digits;
        cell["supplied_digits"] = c.supplied_digits;
        cell["verdict"] = c.verdict == Verdict::uncertified ? "uncertified" : (c.verdict == Verdict::pass ? "pass" : "fail");
        if (c.verdict != Verdict::pass) cell["reason"] = c.reason;
        j[c.column] = cell;
      }
      j["correct_digits"] = v.correct_digits;
      j["verdict"] = v.verdict == Verdict::uncertified ? "uncertified" : (pass ? "pass" : "fail");
      if (!pass) j["reason"] = v.reason;
      out_ << (first_ ? "" : ",\n") << "    " << j.dump();
    } else if (format_ == Format::junit) {
      out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"" << xml(fmt::format("line {}: t = {}", v.line, v.t))
           << "\"";
      if (pass) {
        out_ << "/>\n";
      } else {
        const char* element = v.verdict == Verdict::fail ? "failure" : "error";
        out_ << "><" << element << " type=\"" << (v.verdict == Verdict::fail ? "fail" : "uncertified") << "\" message=\""
             << xml(v.reason) << "\">" << xml(cells_text(v)) << "</" << element << "></testcase>\n";
      }
    } else {
      out_ << visible_text(fmt::format("{}:{} {} t = {}: {}{}", file_, v.line, name, v.t, cells_text(v),
                                       pass ? "" : " (" + v.reason + ")"))
           << "\n";
    }
    first_ = false;
  }

  void finish(const std::optional<EscapeVerdict>& escape, const std::optional<std::string>& error) {
    const long samples = passed_ + failed_ + uncertified_;
    const std::string escape_name = !escape || !escape->stated ? "not stated" : verdict_name(escape->verdict);
    if (format_ == Format::json) {
      out_ << (first_ ? "" : "\n") << "  ],\n";
      if (error) out_ << "  \"error\": " << json(*error) << ",\n";
      if (escape) {
        nlohmann::ordered_json e;
        e["stated"] = escape->stated;
        e["theirs"] = escape->stated ? nlohmann::ordered_json(escape->theirs) : nlohmann::ordered_json();
        e["proved"] = escape->proved;
        e["t_escape"] = escape->t_escape.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(escape->t_escape);
        e["verdict"] = !escape->stated ? "not stated"
                       : escape->verdict == Verdict::uncertified ? "uncertified"
                       : (escape->verdict == Verdict::pass ? "pass" : "fail");
        if (escape->stated) e["message"] = escape->message;
        out_ << "  \"escape\": " << e.dump() << ",\n";
      }
      nlohmann::ordered_json s;
      s["samples"] = samples;
      s["passed"] = passed_;
      s["failed"] = failed_;
      s["uncertified"] = uncertified_;
      s["first_not_passed"] = first_not_passed_.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(first_not_passed_);
      s["no_correct_digit_from"] = noise_from_.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(noise_from_);
      s["largest_error"] = largest_text_.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(largest_text_);
      s["complete"] = !error;
      out_ << "  \"summary\": " << s.dump() << "\n}\n";
    } else if (format_ == Format::junit) {
      if (escape && escape->stated) {
        out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"escape verdict: " << xml(escape->theirs) << "\"";
        if (escape->verdict == Verdict::pass) {
          out_ << "/>\n";
        } else {
          const char* element = escape->verdict == Verdict::fail ? "failure" : "error";
          out_ << "><" << element << " type=\"" << (escape->verdict == Verdict::fail ? "fail" : "uncertified")
               << "\" message=\"" << xml(escape->message) << "\">" << xml(escape->proved) << "</" << element
               << "></testcase>\n";
        }
      }
      if (error)
        out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"stopped\"><error type=\"input\" message=\""
             << xml(*error) << "\"/></testcase>\n";
      out_ << "</testsuite>\n</testsuites>\n";
    } else {
      if (error) out_ << "stopped: " << visible_text(*error) << "\n";
      if (escape) {
        out_ << "escape: proved " << escape->proved << "\n";
        if (escape->stated) out_ << "escape: " << verdict_name(escape->verdict) << " " << escape->message << "\n";
      }
      out_ << "first sample not passing: " << (first_not_passed_.empty() ? "none" : first_not_passed_) << "\n";
      out_ << "no correct digit from: " << (noise_from_.empty() ? "never (the last sample has correct digits)" : noise_from_)
           << "\n";
      out_ << "largest error: " << (largest_text_.empty() ? "0" : largest_text_) << "\n";
      out_ << fmt::format("{}: {} samples checked against {}{}; {} passed, {} failed, {} uncertified; escape verdict {}\n",
                          file_, samples, tolerance_.describe(), error ? " before the error" : "", passed_, failed_,
                          uncertified_, escape_name);
    }
    out_.flush();
  }

  bool all_passed() const { return failed_ == 0 && uncertified_ == 0; }

 private:
  static std::string cells_text(const SampleVerdict& v) {
    std::string s;
    for (const CellVerdict& c : v.cells)
      s += fmt::format("{}{} {} reference {} abs err {} correct digits {}/{}", s.empty() ? "" : "; ", c.column, c.value,
                       c.reference, c.absolute_error, c.correct_digits, c.supplied_digits);
    return s.empty() ? "-" : s;
  }

  std::ostream& out_;
  Format format_;
  std::string file_;
  const Tolerance& tolerance_;
  long passed_ = 0, failed_ = 0, uncertified_ = 0;
  bool first_ = true;
  std::string first_not_passed_, noise_from_, largest_text_;
  double largest_ = -1;
};

}  // namespace

int run_check_trajectory(const CheckTrajectoryOptions& o) {
  const Tolerance tolerance = parse_tolerance(o.tolerance);
  const Format format = parse_format(o.format, {Format::text, Format::json, Format::junit});
  TrajectoryCheckSetup setup;
  setup.tolerance = tolerance;
  setup.problem.Omega = parse_positive_decimal(o.Omega, "--Omega");
  setup.problem.f = parse_positive_decimal(o.f, "--f");
  setup.problem.phi = parse_decimal(o.phi, "--phi");
  if (o.phase == "cos") setup.problem.phase = ForcingPhase::cosine;
  else if (o.phase == "sin") setup.problem.phase = ForcingPhase::sine;
  else throw UsageError("--phase: expected cos or sin, got '" + o.phase + "'");
  setup.q0 = parse_decimal(o.q0, "--q0");
  setup.p0 = parse_decimal(o.p0, "--p0");
  {
    PrecisionScope scope(bits_for_digits(20));
    if (!(upper(abs(setup.q0.to_interval())) < 1)) throw UsageError("--q0: the start must lie inside the well, |q0| < 1");
  }
  std::optional<long> fixed_digits;
  if (o.certify_digits != "auto") fixed_digits = parse_digits(o.certify_digits, "--certify-digits");
  std::optional<EscapeClaim> option_claim;
  if (!o.escape_time.empty()) {
    EscapeClaim c;
    if (o.escape_time != "none") {
      const ExactDecimal t = parse_decimal(o.escape_time, "--escape-time");
      if (t.negative()) throw UsageError("--escape-time: expected a time >= 0 or none, got '" + o.escape_time + "'");
      c.at = o.escape_time;
    }
    option_claim = c;
  }

  Source source(o.file);
  // Pass 1: every record parsed and validated before anything is checked.
  Survey survey;
  try {
    read_trajectory_input(
        source.open(), source.name(), [&](const TrajectoryColumns& c) { survey.columns = c; },
        [&](const TrajectoryRow& r) {
          ++survey.samples;
          survey.last_t = r.t;
          for (const auto* cell : {&r.q, r.p ? &*r.p : nullptr, r.H ? &*r.H : nullptr})
            if (cell) survey.max_supplied_digits = std::max(survey.max_supplied_digits, ExactDecimal::parse(*cell)->significant_digits());
        },
        [&](const EscapeClaim& c) { survey.claim = c; });
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  if (option_claim && survey.claim)
    throw UsageError(fmt::format("--escape-time given, but {}:{} states the escape verdict too; give one", source.name(),
                                 survey.claim->line));
  const std::optional<EscapeClaim> claim = option_claim ? option_claim : survey.claim;

  // The horizon: the last sample, the stated escape time if later, or --horizon.
  ExactDecimal horizon = *ExactDecimal::parse(survey.last_t);
  if (claim && claim->at && ExactDecimal::parse(*claim->at)->compare_exact(horizon) > 0) horizon = *ExactDecimal::parse(*claim->at);
  if (!o.horizon.empty()) {
    const ExactDecimal h = parse_horizon(o.horizon, "--horizon");
    if (h.compare_exact(horizon) < 0)
      throw UsageError("--horizon: expected at least the last sample time (or the stated escape time) " + horizon.text() +
                       ", got '" + o.horizon + "'");
    horizon = h;
  } else if (horizon.compare_exact(*ExactDecimal::parse(std::to_string(kMaxHorizon))) > 0) {
    throw UsageError(source.name() + ": samples up to t = " + horizon.text() + "; at most " + std::to_string(kMaxHorizon) +
                     " can be certified");
  }
  if (horizon.is_zero()) horizon = *ExactDecimal::parse("1e-30");
  setup.problem.T = horizon;

  // The certified run's digits: escape --certify's rule on the first variation's
  // growth over the horizon, and enough beyond it for the digits the cells need.
  std::string digits_note;
  if (fixed_digits) {
    setup.digits = *fixed_digits;
    digits_note = "as given";
  } else {
    double growth = 0;
    const bool from_rest = setup.q0.is_zero() && setup.p0.is_zero();
    if (from_rest) {
      growth = reference_escape(setup.problem).log10_variational_growth;
    } else {
      double Omega = 0, f = 0, phi = 0, q0 = 0, p0 = 0, T = 0;
      {
        PrecisionScope scope(bits_for_digits(20));
        Omega = to_double(setup.problem.Omega.to_interval());
        f = to_double(setup.problem.f.to_interval());
        phi = to_double(setup.problem.phi.to_interval());
        q0 = to_double(setup.q0.to_interval());
        p0 = to_double(setup.p0.to_interval());
        T = to_double(horizon.to_interval());
      }
      IntegrationOptions io;
      io.variational = true;
      growth = integrate_taylor<double>(Forcing<double>{Omega, f, phi, setup.problem.phase}, q0, p0, T, io)
                   .log10_variational_growth;
    }
    const long needed = threshold_digits(tolerance, survey.max_supplied_digits);
    setup.digits = std::max(certified_digits_for_growth(growth), needed + 10 + static_cast<long>(std::ceil(growth)));
    digits_note = fmt::format("auto: first-variation growth 1e{:.1f} over the horizon ({} run)", growth,
                              from_rest ? "reference" : "double-precision Taylor");
  }

  const std::string start = fmt::format("q0 = {}, p0 = {}", setup.q0.text(), setup.p0.text());
  const std::string setup_text = fmt::format(
      "check-trajectory: Eq. (2) with Omega = {}, f = {}, {}(Omega t + {}), from {}; certified run over [0, {}] at {} digits "
      "({})",
      setup.problem.Omega.text(), setup.problem.f.text(), setup.problem.phase == ForcingPhase::cosine ? "cos" : "sin",
      setup.problem.phi.text(), start, horizon.text(), setup.digits, digits_note);
  nlohmann::ordered_json run;
  run["Omega"] = setup.problem.Omega.text();
  run["f"] = setup.problem.f.text();
  run["phase"] = setup.problem.phase == ForcingPhase::cosine ? "cos" : "sin";
  run["phi"] = setup.problem.phi.text();
  run["q0"] = setup.q0.text();
  run["p0"] = setup.p0.text();
  run["horizon"] = horizon.text();
  run["certified_digits"] = setup.digits;
  run["digits_choice"] = digits_note;

  Report report(std::cout, format, source.name(), tolerance);
  report.begin(setup_text, run, survey.samples + (claim ? 1 : 0));
  std::optional<EscapeVerdict> escape;
  try {
    TrajectoryChecker checker(setup);
    read_trajectory_input(
        source.open(), source.name(), [](const TrajectoryColumns&) {},
        [&](const TrajectoryRow& r) { report.sample(checker.check(r, source.name())); }, [](const EscapeClaim&) {});
    escape = checker.finish(claim, survey.last_t);
  } catch (const InputError& e) {
    report.finish(std::nullopt, std::string(e.what()));
    throw UsageError(e.what());
  } catch (const std::exception& e) {
    report.finish(std::nullopt, std::string("stopped by an internal error: ") + e.what());
    throw;  // main: exit 3
  }
  report.finish(escape, std::nullopt);
  const bool escape_ok = !escape->stated || escape->verdict == Verdict::pass;
  return report.all_passed() && escape_ok ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
