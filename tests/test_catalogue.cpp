// The catalogue reader, linked without GiNaC (qwell_catalogue): records are
// typed per kind and a record that breaks its schema is named in the error.
#include <gtest/gtest.h>

#include <string>

#include "catalogue.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::verify {

namespace {
std::string document(const std::string& records) { return R"j({"paper": "p", "claims": [)j" + records + "]}"; }
const std::string kConstant =
    R"j({"id": "c1", "source": "Eq. (12)", "section": "Sec. 3", "kind": "constant", "constant": "beta", "statement": "s"})j";

// The message of the CatalogueError parse_claims throws, or "" if none.
std::string error_of(const std::string& records) {
  try {
    parse_claims(document(records));
  } catch (const CatalogueError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Catalogue, TheCompiledCatalogueLoads) {
  ASSERT_FALSE(claims().empty());
  EXPECT_NE(find_claim("eq22-saddle-amplitude"), nullptr);
  EXPECT_EQ(find_claim("no-such-record"), nullptr);
}

TEST(Catalogue, AWellFormedRecordParses) { EXPECT_EQ(error_of(kConstant), ""); }

TEST(Catalogue, SchemaViolationsNameTheRecord) {
  // A missing required field, a field of another kind, a value outside the
  // kind's vocabulary, a count that is not a count, a printed value that is
  // not a decimal, a dangling reference.
  const std::string missing = R"j({"id": "r1", "source": "x", "section": "x", "kind": "printed", "quantity": "f_star", "statement": "s"})j";
  EXPECT_NE(error_of(missing).find("record 'r1'"), std::string::npos) << error_of(missing);
  EXPECT_NE(error_of(missing).find("'printed'"), std::string::npos);
  const std::string foreign = R"j({"id": "r2", "source": "x", "section": "x", "kind": "constant", "constant": "beta", "printed": "1.0", "statement": "s"})j";
  EXPECT_NE(error_of(foreign).find("record 'r2': field 'printed' does not belong"), std::string::npos) << error_of(foreign);
  const std::string vocabulary = R"j({"id": "r3", "source": "x", "section": "x", "kind": "monotonicity", "of": "c1", "variable": "xi", "direction": "upwards", "range": ["0", "1"], "statement": "s"})j";
  EXPECT_NE(error_of(kConstant + "," + vocabulary).find("record 'r3': field 'direction'"), std::string::npos);
  const std::string count = R"j({"id": "r4", "source": "x", "section": "x", "kind": "stationary_points", "line": "pi", "amplitude": "f_s", "saddles": "one", "Omega_range": ["0.5", "1.9"], "statement": "s"})j";
  EXPECT_NE(error_of(count).find("record 'r4': field 'saddles'"), std::string::npos) << error_of(count);
  const std::string decimal = R"j({"id": "r5", "source": "x", "section": "x", "kind": "printed", "quantity": "f_star", "printed": "0.22l7", "statement": "s"})j";
  EXPECT_NE(error_of(decimal).find("record 'r5': field 'printed'"), std::string::npos) << error_of(decimal);
  const std::string dangling = R"j({"id": "r6", "source": "x", "section": "x", "kind": "citation", "operation": "solve", "cites": ["nowhere"], "yields": "c1", "statement": "s"})j";
  EXPECT_NE(error_of(kConstant + "," + dangling).find("record 'r6': field 'cites' names no record"), std::string::npos);
  const std::string backwards = R"j({"id": "r7", "source": "x", "section": "x", "kind": "constant", "constant": "beta", "same_as": "r8", "statement": "s"},
                                   {"id": "r8", "source": "x", "section": "x", "kind": "constant", "constant": "beta", "statement": "s"})j";
  EXPECT_NE(error_of(backwards).find("record 'r7': 'same_as' must name an earlier record"), std::string::npos);
  const std::string range = R"j({"id": "r9", "source": "x", "section": "x", "kind": "stationary_points", "line": "0", "amplitude": "f_s", "saddles": 0, "Omega_range": ["1.9", "0.5"], "statement": "s"})j";
  EXPECT_NE(error_of(range).find("record 'r9': field 'Omega_range'"), std::string::npos);
  EXPECT_NE(error_of(kConstant + "," + kConstant).find("record 'c1': repeated id"), std::string::npos);
}

TEST(Catalogue, FigureParameterSetsAreTheCaptionsExactDecimals) {
  // Every set comes from a parameter_set or simulation record, with its
  // decimals exactly as that record holds them.
  const auto sets = figure_parameter_sets();
  ASSERT_FALSE(sets.empty());
  for (const auto& p : sets) {
    const Claim* c = find_claim(p.id);
    ASSERT_NE(c, nullptr) << p.id;
    EXPECT_TRUE(c->kind == "parameter_set" || c->kind == "simulation") << p.id;
    EXPECT_EQ(p.Omega, c->Omega);
    EXPECT_EQ(p.f, c->f);
    EXPECT_TRUE(ExactDecimal::parse(p.Omega).has_value()) << p.Omega;
  }
  // Derivation records that evaluate at a caption's point are not sets.
  for (const auto& p : sets) EXPECT_NE(p.id, "fig7-below-saddle");
}

}  // namespace qwell::verify
