// Study files written to break the reader (issue 38): entries whose run folders would be one,
// and keys and names whose control characters would split a message or reach the terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/study/parser.h"

namespace gaitforge::study {
namespace {

// An analytic model and three optimizers, one with a ':' in its name as NLopt's have; built
// here so that the parser is tested without the registry.
Catalog testCatalog() {
  Catalog catalog;
  ModelInfo analytic;
  analytic.name = "analytic";
  analytic.analytic = true;
  analytic.costs = {{"sphere", {}}};
  catalog.models.push_back(analytic);
  for (const char* name : {"ga", "cmaes", "nlopt:LN_SBPLX", "nlopt:LN_COBYLA"}) {
    OptimizerInfo optimizer;
    optimizer.name = name;
    catalog.optimizers.push_back(optimizer);
  }
  return catalog;
}

std::string study(const std::string& phases, const std::string& optimizers) {
  return "[study]\nname = \"s\"\nseeds = [1]\n\n[budget]\nquick = 100\nfull = 100\n" + phases +
         optimizers;
}

std::string phase(const std::string& name) {
  return "\n[[phase]]\nname = \"" + name +
         "\"\nmodel = \"analytic\"\ncost = \"sphere\"\ndimension = 2\nmin = -1.0\nmax = 1.0\n";
}

std::string optimizer(const std::string& name, const std::string& label = "") {
  return "\n[[optimizer]]\nname = \"" + name + "\"\n" +
         (label.empty() ? "" : "label = \"" + label + "\"\n");
}

// `text` with its phase's model written as `model` (TOML escapes and all).
std::string withModel(std::string text, const std::string& model) {
  const std::string from = "model = \"analytic\"";
  return text.replace(text.find(from), from.size(), "model = \"" + model + "\"");
}

// The error parsing `text` gives; fails the test if it parses.
InputError refusal(const std::string& text) {
  try {
    parseStudyText(text, "hostile.toml", testCatalog());
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return InputError("");
}

int lineOf(const std::string& text, const std::string& needle, std::size_t from = 0) {
  const std::size_t at = text.find(needle, from);
  return at == std::string::npos ? 0 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(EscapeControls, ControlCharactersAreEscapedAndOtherTextKept) {
  EXPECT_EQ(escapeControls("walk_2-fast"), "walk_2-fast");
  EXPECT_EQ(escapeControls("two\nlines\r\tand"), "two\\nlines\\r\\tand");
  EXPECT_EQ(escapeControls("\x1b[31mred\x07"), "\\x1b[31mred\\x07");
  EXPECT_EQ(escapeControls(std::string("nul\0del\x7f", 8)), "nul\\x00del\\x7f");
  EXPECT_EQ(escapeControls("\xc2\x9b" "2J"), "\\u009b2J");          // C1 CSI, as UTF-8
  EXPECT_EQ(escapeControls("\x9b" "2J"), "\\x9b2J");                // a byte that is not UTF-8
  EXPECT_EQ(escapeControls("\xe0\x80\x80"), "\\xe0\\x80\\x80");     // overlong
  EXPECT_EQ(escapeControls("Gang \xc3\xa4 \xe6\xad\xa9 \xf0\x9f\x90\x8e"),
            "Gang \xc3\xa4 \xe6\xad\xa9 \xf0\x9f\x90\x8e");          // ä, 步, a horse: kept
  EXPECT_EQ(escapeControls("cut \xe6\xad"), "cut \\xe6\\xad");      // a truncated sequence
}

// nlopt:LN_SBPLX and a label nlopt_LN_SBPLX both named the folder nlopt_LN_SBPLX/: the second
// entry is refused at its label, naming the first and its line.
TEST(UntrustedStudy, OptimizersWhoseFoldersWouldBeOneAreRefusedAtTheSecond) {
  const std::string text =
      study(phase("p"), optimizer("nlopt:LN_SBPLX") + optimizer("nlopt:LN_COBYLA", "nlopt_LN_SBPLX"));
  const InputError e = refusal(text);
  EXPECT_EQ(e.line(), lineOf(text, "label = "));
  EXPECT_NE(e.message().find("optimizer[1].label: optimizer 'nlopt_LN_SBPLX' would write its "
                             "runs into the folder nlopt_LN_SBPLX/ of optimizer "
                             "'nlopt:LN_SBPLX' (line " +
                             std::to_string(lineOf(text, "[[optimizer]]")) + ")"),
            std::string::npos)
      << e.what();

  // The other way round: the label first, the algorithm's own name second.
  const std::string reversed =
      study(phase("p"), optimizer("nlopt:LN_COBYLA", "nlopt_LN_SBPLX") + optimizer("nlopt:LN_SBPLX"));
  const InputError r = refusal(reversed);
  EXPECT_EQ(r.line(), lineOf(reversed, "name = \"nlopt:LN_SBPLX\""));
  EXPECT_NE(r.message().find("optimizer[1].name"), std::string::npos) << r.what();
}

TEST(UntrustedStudy, FolderNamesThatDifferOnlyInCaseAreRefused) {
  const std::string optimizers = study(phase("p"), optimizer("ga") + optimizer("cmaes", "GA"));
  const InputError o = refusal(optimizers);
  EXPECT_EQ(o.line(), lineOf(optimizers, "label = "));
  EXPECT_NE(o.message().find("differ only in case"), std::string::npos) << o.what();

  const std::string phases = study(phase("walk") + phase("Walk"), optimizer("ga"));
  const InputError p = refusal(phases);
  EXPECT_EQ(p.line(), lineOf(phases, "name = \"Walk\""));
  EXPECT_NE(p.message().find("phase 'Walk' would write its runs into the folder walk/"),
            std::string::npos)
      << p.what();

  // Folders that differ otherwise are separate: ga-1 and ga_1 are two.
  EXPECT_NO_THROW(parseStudyText(study(phase("p"), optimizer("ga", "ga-1") + optimizer("cmaes", "ga_1")),
                                 "fine.toml", testCatalog()));
}

// A quoted key may hold any character; the message names it as TOML writes it, escaped, on
// one line.
TEST(UntrustedStudy, AKeyWithANewlineIsShownEscapedOnOneLine) {
  const std::string keyed = "\"evil\\nkey\\u001b[2J\" = 1\n" + study(phase("p"), optimizer("ga"));
  const InputError e = refusal(keyed);
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\x1b'), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("unknown key \"evil\\nkey\\x1b[2J\""), std::string::npos)
      << e.what();
}

// Names are quoted in messages with their control characters escaped: an unknown optimizer, a
// label and a phase name that may not be folder names, an unknown model.
TEST(UntrustedStudy, NamesWithControlCharactersAreShownEscaped) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {study(phase("p"), optimizer("ga\\u001b]0;title\\u0007")),
       "unknown optimizer 'ga\\x1b]0;title\\x07'"},
      {study(phase("p"), optimizer("ga", "two\\nlines")), "label 'two\\nlines' may use only"},
      {study(phase("p\\r\\n"), optimizer("ga")), "name 'p\\r\\n' may use only"},
      {withModel(study(phase("p"), optimizer("ga")), "analytic\\u009b"),
       "unknown model 'analytic\\u009b'"},
  };
  for (const auto& [text, expected] : cases) {
    const InputError e = refusal(text);
    SCOPED_TRACE(expected);
    EXPECT_NE(e.message().find(expected), std::string::npos) << e.what();
    for (char c : std::string(e.what()))
      EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "a raw control character in " << e.what();
    EXPECT_EQ(std::string(e.what()).find("\xc2\x9b"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitforge::study
