// The .tir parser: the shipped TNO file loads with the right values, and broken copies are
// refused with the file, line and key of the problem (CONVENTIONS: errors are loud and precise).

#include "tyres/tir_file.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "tyres/test/tyre_test_util.h"

namespace awdsim {
namespace {

using test::LineOf;
using test::ReplaceLine;
using test::ShippedTirText;

// the InputError of parsing `text`, or a test failure if it parses
InputError ErrorOf(const std::string& text) {
  try {
    ParseTir(text, "broken.tir");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError(InputLocation{}, "none");
}

TEST(TirFile, ShippedFileLoadsWithSpotCheckedCoefficients) {
  const TyreProperties p = LoadTirFile(test::ShippedTirPath());
  // the values as printed in the file (exact: from_chars rounds correctly, as does the literal)
  EXPECT_EQ(p.fittyp, 62);
  EXPECT_EQ(p.version, MagicFormulaVersion::kMF62);
  EXPECT_EQ(p.pkx1, 21.69);
  EXPECT_EQ(p.pdx1, 1.0422);
  EXPECT_EQ(p.pcx1, 1.579);
  EXPECT_EQ(p.pex1, 0.11185);
  EXPECT_EQ(p.fnomin_N, 4000.0);
  EXPECT_EQ(p.unloaded_radius_m, 0.3135);
  EXPECT_EQ(p.vertical_stiffness_N_m, 209651.5);
  EXPECT_EQ(p.phx1, 2.1585E-4);
  EXPECT_EQ(p.pky1, -15.314);
  EXPECT_EQ(p.rvy4, 99.9);
  EXPECT_EQ(p.qsy8, -0.4089);
  EXPECT_EQ(p.longitudinal_stiffness_N_m, 381913.4);
  EXPECT_EQ(p.lateral_stiffness_N_m, 157632.5);
  EXPECT_EQ(p.longvl_m_s, 16.7);
  EXPECT_EQ(p.vxlow_m_s, 1.0);
  EXPECT_EQ(p.nompres_Pa, 220000.0);
  EXPECT_EQ(p.fzmax_N, 10000.0);
  EXPECT_EQ(p.lmux, 1.0);
  // the file carries many keys we do not use (inertia, contact patch, turn slip, ...)
  EXPECT_GT(p.ignored_key_count, 100);
  EXPECT_EQ(p.file_label, test::ShippedTirPath());
}

TEST(TirFile, UnknownKeysAreIgnoredButCounted) {
  const std::string text = ShippedTirText();
  const TyreProperties base = ParseTir(text, "a.tir");
  const std::string more =
      ReplaceLine(text, "PCX1", "PCX1 = 1.579 $shape\r\nPXYZ99 = 1.0 $unknown key");
  EXPECT_EQ(ParseTir(more, "b.tir").ignored_key_count, base.ignored_key_count + 1);
}

TEST(TirFile, LineEndingsCommentsAndCaseDoNotMatter) {
  std::string lf = ShippedTirText();
  std::erase(lf, '\r');
  const TyreProperties a = ParseTir(lf, "lf.tir");
  const std::string lower = ReplaceLine(ShippedTirText(), "PDX1", "  pdx1 = +1.0422e0$c");
  const TyreProperties b = ParseTir(lower, "lower.tir");
  EXPECT_EQ(a.pdx1, 1.0422);
  EXPECT_EQ(b.pdx1, 1.0422);
}

TEST(TirFile, MissingFileNamesThePath) {
  try {
    LoadTirFile("/nonexistent/dir/tyre.tir");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/dir/tyre.tir");
    EXPECT_EQ(e.where().line, 0);
    EXPECT_NE(e.problem().find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(TirFile, MalformedNumberNamesLineAndKey) {
  const std::string text = ShippedTirText();
  const InputError e = ErrorOf(ReplaceLine(text, "PCX1", "PCX1                     = 1.5x79"));
  EXPECT_EQ(e.where().file, "broken.tir");
  EXPECT_EQ(e.where().line, LineOf(text, "PCX1"));
  EXPECT_EQ(e.where().column, 28);
  EXPECT_EQ(e.where().key, "LONGITUDINAL_COEFFICIENTS.PCX1");
  EXPECT_NE(e.problem().find("malformed number '1.5x79'"), std::string::npos) << e.what();
}

TEST(TirFile, MissingRequiredCoefficientNamesItsSection) {
  const std::string text = ShippedTirText();
  const InputError e = ErrorOf(ReplaceLine(text, "PDX1", ""));
  EXPECT_EQ(e.where().line, LineOf(text, "[LONGITUDINAL_COEFFICIENTS]"));
  EXPECT_EQ(e.where().key, "LONGITUDINAL_COEFFICIENTS.PDX1");
  EXPECT_NE(e.problem().find("missing"), std::string::npos) << e.what();
}

TEST(TirFile, NonPositiveNominalLoadRefused) {
  const std::string text = ShippedTirText();
  const InputError e = ErrorOf(ReplaceLine(text, "FNOMIN", "FNOMIN = -1 $Nominal wheel load"));
  EXPECT_EQ(e.where().line, LineOf(text, "FNOMIN"));
  EXPECT_EQ(e.where().key, "VERTICAL.FNOMIN");
  EXPECT_NE(e.problem().find("must be > 0"), std::string::npos) << e.what();
  for (const char* key : {"UNLOADED_RADIUS", "VERTICAL_STIFFNESS"}) {
    const InputError z = ErrorOf(ReplaceLine(text, key, std::string(key) + " = 0"));
    EXPECT_EQ(z.where().line, LineOf(text, key)) << key;
    EXPECT_NE(z.where().key.find(key), std::string::npos) << z.what();
  }
}

TEST(TirFile, UnsupportedVersionRefused) {
  const std::string text = ShippedTirText();
  const InputError e = ErrorOf(ReplaceLine(text, "FITTYP", "FITTYP = 3"));
  EXPECT_EQ(e.where().line, LineOf(text, "FITTYP"));
  EXPECT_EQ(e.where().key, "MODEL.FITTYP");
  EXPECT_NE(e.problem().find("unsupported"), std::string::npos) << e.what();
}

TEST(TirFile, Mf52AcceptedWithItsFixedPky4) {
  const TyreProperties p = ParseTir(ReplaceLine(ShippedTirText(), "FITTYP", "FITTYP = 6"), "a");
  EXPECT_EQ(p.version, MagicFormulaVersion::kMF52);
  EXPECT_EQ(p.pky4, 2.0);
  EXPECT_EQ(p.ppx1, 0.0);  // MF 5.2 has no pressure terms
}

TEST(TirFile, OtherBrokenInputsRefused) {
  const std::string text = ShippedTirText();
  struct Case {
    const char* prefix;
    const char* line;
    const char* key;
    const char* problem;
  };
  const Case cases[] = {
      {"LENGTH", "LENGTH = 'mm'", "UNITS.LENGTH", "not supported"},
      {"FORCE", "FORCE = 'newton", "UNITS.FORCE", "unterminated"},
      {"PEX1", "PEX1 = 0.1\r\nPEX1 = 0.2", "LONGITUDINAL_COEFFICIENTS.PEX1", "given twice"},
      {"PKX1", "PKX1 = 'twenty'", "LONGITUDINAL_COEFFICIENTS.PKX1", "malformed number"},
      {"PKX2", "PKX2 = nan", "LONGITUDINAL_COEFFICIENTS.PKX2", "malformed number"},
      {"PKX3", "PKX3 =", "LONGITUDINAL_COEFFICIENTS.PKX3", "missing value"},
      {"PHX1", "PHX1 2.1585E-4", "LONGITUDINAL_COEFFICIENTS", "expected KEY = value"},
      {"LONGITUDINAL_STIFFNESS", "", "STRUCTURAL.LONGITUDINAL_STIFFNESS", "relaxation"},
      {"PKY2", "PKY2 = 0", "LATERAL_COEFFICIENTS.PKY2", "must not be 0"},
  };
  for (const Case& c : cases) {
    const InputError e = ErrorOf(ReplaceLine(text, c.prefix, c.line));
    EXPECT_EQ(e.where().key, c.key) << c.prefix << ": " << e.what();
    EXPECT_NE(e.problem().find(c.problem), std::string::npos) << c.prefix << ": " << e.what();
    EXPECT_GT(e.where().line, 0) << c.prefix;
  }
}

}  // namespace
}  // namespace awdsim
