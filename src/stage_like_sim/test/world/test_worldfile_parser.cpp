// Stage worldfile syntax: tokens, includes, defines (macro order as Stage), errors with file:line.
#include <gtest/gtest.h>

#include "stage_like_sim/world/worldfile_parser.h"
#include "test_helpers.h"

using namespace stage_like_sim;

TEST(WorldfileParser, PropertiesTuplesStringsAndComments) {
  const Worldfile wf = parseWorldText(
      "# comment\nresolution 0.02 # trailing\ninterval_sim 100\nname \"a b\"\n"
      "model( pose [ 1 -2.5 0 90 ] size [3 4 0.5] bitmap \"x.png\" )\n",
      "/tmp/t.world");
  EXPECT_DOUBLE_EQ(wf.world.number("resolution", 0), 0.02);
  EXPECT_EQ(wf.world.string("name", ""), "a b");
  ASSERT_EQ(wf.world.children.size(), 1u);
  const Entity& m = wf.world.children[0];
  EXPECT_EQ(m.type, "model");
  EXPECT_EQ(m.tuple("pose"), (std::vector<double>{1, -2.5, 0, 90}));
  EXPECT_EQ(m.string("bitmap", ""), "x.png");
  EXPECT_EQ(m.where.line, 5);
  EXPECT_EQ(m.locationOf("size").line, 5);
}

TEST(WorldfileParser, NestedDefinesApplyParentFirstThenInstance) {
  const Worldfile wf = parseWorldText(
      "define base position ( color \"red\" size [1 1] inner_a 1 )\n"
      "define mid base ( inner_a 2 inner_b 3 ranger( sensor( samples 5 ) ) )\n"
      "define top mid ( inner_b 4 )\n"
      "top( name \"r\" inner_b 9 )\n",
      "/tmp/t.world");
  ASSERT_EQ(wf.world.children.size(), 1u);
  const Entity& e = wf.world.children[0];
  EXPECT_EQ(e.type, "position");
  EXPECT_EQ(e.macro, "top");
  EXPECT_TRUE(e.isA("mid"));
  EXPECT_TRUE(e.isA("base"));
  EXPECT_EQ(e.string("color", ""), "red");
  EXPECT_EQ(e.integer("inner_a", 0), 2);  // the derived macro overrides its parent
  EXPECT_EQ(e.integer("inner_b", 0), 9);  // the instance overrides every macro
  ASSERT_EQ(e.children.size(), 1u);       // entities in a macro body become children
  EXPECT_EQ(e.children[0].type, "ranger");
  ASSERT_EQ(e.children[0].children.size(), 1u);
  EXPECT_EQ(e.children[0].children[0].integer("samples", 0), 5);
}

TEST(WorldfileParser, FirstDefinitionOfAMacroWinsAsInStage) {
  const Worldfile wf = parseWorldText("define a model ( k 1 )\ndefine a model ( k 2 )\na( )\n", "/tmp/t.world");
  EXPECT_EQ(wf.world.children.at(0).integer("k", 0), 1);
}

TEST(WorldfileParser, IncludesAreResolvedRelativeToTheIncludingFile) {
  const std::string dir = test_helpers::tempDir();
  std::system(("mkdir -p " + dir + "/inc/deeper").c_str());
  test_helpers::writeFile(dir, "inc/a.inc", "include \"deeper/b.inc\"\ndefine thing bthing ( k 7 )\n");
  test_helpers::writeFile(dir, "inc/deeper/b.inc", "define bthing model ( size [2 2] )\n");
  const std::string w = test_helpers::writeFile(dir, "w.world", "include \"inc/a.inc\"\n\nthing( pose [0 0 0 0] )\n");
  const Worldfile wf = parseWorldfile(w);
  ASSERT_EQ(wf.world.children.size(), 1u);
  EXPECT_EQ(wf.world.children[0].integer("k", 0), 7);
  EXPECT_EQ(wf.world.children[0].tuple("size"), (std::vector<double>{2, 2}));
  EXPECT_EQ(wf.world.children[0].where.line, 3);
  EXPECT_EQ(wf.world.children[0].where.file, w);
}

static std::string errorOf(const std::string& text) {
  try {
    parseWorldText(text, "/tmp/bad.world");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldfileParser, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(errorOf("a 1\nname \"oops\n"), "/tmp/bad.world:2: unterminated string constant");
  EXPECT_EQ(errorOf("\n\nmodel( size [1 1]\n"), "/tmp/bad.world:3: missing ')' for the '(' opened here");
  EXPECT_EQ(errorOf("\nrobotx( )\n"), "/tmp/bad.world:2: unknown model type or macro 'robotx'");
  EXPECT_EQ(errorOf("model( size [1 1 )\n"), "/tmp/bad.world:1: missing ']' in tuple of 'size'");
  EXPECT_EQ(errorOf("x\n"), "/tmp/bad.world:1: property 'x' has no value");
  EXPECT_EQ(errorOf("\n)\n"), "/tmp/bad.world:2: misplaced ')'");
  EXPECT_EQ(errorOf("a @\n"), "/tmp/bad.world:1: unexpected character '@'");
  EXPECT_EQ(errorOf("define loop loop ( )\n"), "/tmp/bad.world:1: macro 'loop' derives from itself");
  EXPECT_NE(errorOf("include \"/nonexistent/x.inc\"\n").find("/tmp/bad.world:1: cannot open include file"),
            std::string::npos);
}

TEST(WorldfileParser, IncludeLoopIsRefused) {
  const std::string dir = test_helpers::tempDir();
  test_helpers::writeFile(dir, "a.inc", "include \"b.inc\"\n");
  test_helpers::writeFile(dir, "b.inc", "\ninclude \"a.inc\"\n");
  const std::string w = test_helpers::writeFile(dir, "w.world", "include \"a.inc\"\n");
  try {
    parseWorldfile(w);
    FAIL() << "include loop accepted";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.where().file, dir + "/b.inc");
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(WorldfileParser, BadNumbersNameTheProperty) {
  const Worldfile wf = parseWorldText("\nmodel( size [1 \"x\"] )\n", "/tmp/t.world");
  try {
    wf.world.children[0].tuple("size");
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp/t.world:2: property 'size' expects a number, found \"x\"");
  }
}
