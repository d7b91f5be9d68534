// The qwell command as a user meets it: exit codes and messages.
#include <gtest/gtest.h>

#include <string>

#include "run_command.hpp"

using qwell::testing::run;
using qwell::testing::CommandResult;

TEST(Cli, ConstantsDefaultRunSucceeds) {
  CommandResult r = run("constants --only beta alpha");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("beta"), std::string::npos);
}

TEST(Cli, ConstantsJsonHasTheDocumentedFields) {
  CommandResult r = run("constants --only Omega_star --format json --digits 30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* field : {"\"name\"", "\"value\"", "\"radius\"", "\"routes\""})
    EXPECT_NE(r.output.find(field), std::string::npos) << field;
}

TEST(Cli, BadDigitsAreRejectedWithExitTwo) {
  for (const char* bad : {"0", "abc", "100000000", "-5", "1.5", ""}) {
    CommandResult r = run(std::string("constants --digits '") + bad + "'");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--digits"), std::string::npos) << bad << ": " << r.output;
  }
}

TEST(Cli, UnknownNamesAndFormatsAreRejectedWithExitTwo) {
  CommandResult r = run("constants --only betta");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("betta"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("beta"), std::string::npos) << "should suggest the closest name: " << r.output;
  CommandResult f = run("constants --format yaml");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.output.find("--format"), std::string::npos) << f.output;
  CommandResult u = run("no-such-command");
  EXPECT_EQ(u.exit_code, 2);
}

TEST(Cli, EvalGivesTheValueAndMechanism) {
  CommandResult r = run("eval 'xi_tilde(1.184, 0.25)' --digits 30 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* field : {"\"expr\"", "\"value\"", "\"radius\"", "\"mechanism\": \"MMpi\""})
    EXPECT_NE(r.output.find(field), std::string::npos) << field << "\n" << r.output;
  CommandResult list = run("eval --list");
  EXPECT_EQ(list.exit_code, 0);
  for (const char* name : {"J(xi)", "omega(xi)", "a1(xi)", "b(k)", "C(nu, xi, Omega, f)", "xi_s(Omega)", "f_s(Omega)",
                           "f_m0(Omega)", "f_m0(Omega, xi)", "f_mpi(Omega)", "f_mpi(Omega, xi)", "f_esc(Omega)",
                           "xi_tilde(Omega, f)", "Omega_star"})
    EXPECT_NE(list.output.find(name), std::string::npos) << name;
}

TEST(Cli, EvalRejectsBadInputWithExitTwo) {
  struct Bad {
    const char* expr;
    const char* says;
  };
  for (const Bad& b : {Bad{"f_ss(1.2)", "f_s"}, Bad{"f_s(1.2, 3)", "f_s(Omega)"}, Bad{"f_s(0)", "Omega > 0"},
                       Bad{"xi_tilde(1, -0.1)", "f >= 0"}, Bad{"J(1.5)", "0 <= xi <= 1"}, Bad{"f_s(1.2.3)", "decimal"},
                       Bad{"f_s(abc)", "decimal"}, Bad{"f_s(1.2", "')'"}, Bad{"b(2.5)", "whole"},
                       Bad{"f_s(inf)", "decimal"}, Bad{"", "expression"}}) {
    CommandResult r = run(std::string("eval '") + b.expr + "'");
    EXPECT_EQ(r.exit_code, 2) << b.expr << ": " << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.expr << ": " << r.output;
  }
}

TEST(Cli, VerifyExitCodes) {
  CommandResult ok = run("verify --only eq22-saddle-amplitude eq32-f-star-printed");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("2 claims: 1 holds, 1 erratum"), std::string::npos) << ok.output;
  CommandResult strict = run("verify --only eq32-f-star-printed --strict");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  CommandResult bad = run("verify --only eq222");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("eq22"), std::string::npos) << bad.output;
  CommandResult json = run("verify --only eq21-Omega-hat-printed --format json");
  for (const char* field : {"\"id\"", "\"source\"", "\"statement\"", "\"verdict\"", "\"evidence\"", "\"digits\""})
    EXPECT_NE(json.output.find(field), std::string::npos) << field;
}

TEST(Cli, OneMeaningPerExitCode) {
  // 1: not certified within the budget, with the reason; quickly.
  CommandResult huge = run("eval 'C(1e10000, 0.5, 1, 0.25)' --digits 20");
  EXPECT_EQ(huge.exit_code, 1) << huge.output;
  EXPECT_NE(huge.output.find("NOT CERTIFIED"), std::string::npos) << huge.output;
  EXPECT_NE(huge.output.find("budget"), std::string::npos) << huge.output;
  // 2: a domain error names the function, the argument and the value.
  CommandResult zero = run("eval 'Omega_jump(0)'");
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
  EXPECT_NE(zero.output.find("Omega_jump(f): f must satisfy f > 0, got 0"), std::string::npos) << zero.output;
  // 2: an unknown subcommand is named.
  CommandResult unknown = run("frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("frobnicate"), std::string::npos) << unknown.output;
  // The limits are listed where users look.
  CommandResult list = run("eval --list");
  EXPECT_NE(list.output.find("Limits:"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("100000"), std::string::npos) << list.output;
}

TEST(Cli, EdgeRootsAreCertifiedNotInternalErrors) {
  for (const char* expr : {"xi_tilde(1.5, 1e-88)", "xi_tilde(1, 1e-300)", "xi_jump_mm0(1e-78)", "xi_tilde(1e30, 1)",
                           "xi_tilde(1, 1e100000)"}) {
    CommandResult r = run(std::string("eval '") + expr + "' --digits 30");
    EXPECT_EQ(r.exit_code, 0) << expr << ": " << r.output;
  }
}

TEST(Cli, VerifyVerdictsDoNotDependOnDigits) {
  // Every route check compares at the digits it asked for, so a low --digits
  // changes no verdict.
  auto verdicts = [](const std::string& digits) {
    CommandResult r = run("verify --format json --digits " + digits);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::string out;
    for (std::size_t at = r.output.find("\"verdict\""); at != std::string::npos;
         at = r.output.find("\"verdict\"", at + 1))
      out += r.output.substr(at, r.output.find(',', at) - at) + "\n";
    return out;
  };
  const std::string at50 = verdicts("50");
  EXPECT_FALSE(at50.empty());
  for (const char* digits : {"8", "15", "21"}) EXPECT_EQ(verdicts(digits), at50) << "--digits " << digits;
}
