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
