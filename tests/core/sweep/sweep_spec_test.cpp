// Sweep files: the reader's located errors, and the expansion into studies (ids, how each
// axis value lands in the study, k = 1 / 0 < k < 1 / 0).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/study/study_spec.h"
#include "core/sweep/sweep_expand.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const std::string kGmed = test::sourceDir() + "/examples/gmed_weakness/study.xml";

std::string writeSweep(const std::string& tag, const std::string& axes, const std::string& study = kGmed) {
  std::string dir = test::tempDir(tag);
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"t\">\n  <study>" << study << "</study>\n  <axes>\n"
                                    << axes << "\n  </axes>\n</GaitSweep>\n";
  return dir + "/sweep.xml";
}

void expectError(const std::string& axes, const std::string& fragment, int line) {
  const std::string file = writeSweep("sweep_bad", axes);
  try {
    expandSweep(readSweep(file));
    ADD_FAILURE() << "no error for: " << axes;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, line) << e.what();
    EXPECT_EQ(e.loc().file, file);
  }
}

TEST(SweepSpec, BadAxesAreLocatedErrors) {
  expectError("<strength>1 1.2</strength>", "[0, 1]", 4);
  expectError("<strength from=\"1\" to=\"0\" step=\"0.3\"/>", "does not reach", 4);
  expectError("<strength from=\"1\" to=\"0\"/>", "from, to and step", 4);
  expectError("<strength>1 x</strength>", "x", 4);
  expectError("<strength>1 0.5</strength>\n<strength>0.2</strength>", "given twice", 5);
  expectError("<weakness><group>glut_med*_r</group></weakness>", "name attribute", 4);
  expectError("<weakness><group name=\"a\">x</group><group name=\"a\">y</group></weakness>", "repeats", 4);
  expectError("<setting>0.5</setting>", "path attribute", 4);
  expectError("<setting path=\"output\">x</setting>", "<models>", 4);
  expectError("<speed>1</speed>", "unknown element", 4);
  expectError("<models><model>no_such.osim</model></models>", "no_such.osim", 4);
  expectError("", "<axes> is empty", 3);
}

TEST(SweepSpec, MissingBaseStudyAndRoot) {
  const std::string file = writeSweep("sweep_nobase", "<strength>1</strength>", "nowhere/study.xml");
  try {
    readSweep(file);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere/study.xml"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, 2);
  }
}

TEST(SweepSpec, StrengthNeedsAWeakness) {
  const std::string normal = test::sourceDir() + "/examples/normal_gait/study.xml";
  const std::string file = writeSweep("sweep_nok", "<strength>1 0.5</strength>", normal);
  try {
    expandSweep(readSweep(file));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a weakness"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, 4);
  }
}

TEST(SweepSpec, RangeIncludesBothEnds) {
  SweepSpec s = readSweep(writeSweep("sweep_range", "<strength from=\"1\" to=\"0\" step=\"0.2\"/>"));
  ASSERT_EQ(s.axes.size(), 1u);
  std::vector<std::string> labels;
  for (const auto& v : s.axes[0].values) labels.push_back(v.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"1", "0.8", "0.6", "0.4", "0.2", "0"}));
}

// Writes an expanded study and reads it back with the study reader.
StudySpec readExpanded(const SweepStudy& s, const std::string& tag) {
  const std::string dir = test::tempDir(tag);
  std::ofstream(dir + "/study.xml") << s.studyXml;
  return readStudy(dir + "/study.xml");
}

TEST(SweepExpand, ProductOrderIdsAndStrengthMapping) {
  const std::string file = writeSweep("sweep_expand",
                                      "<weakness><group name=\"gmed\">glut_med*_r glut_med*_l</group>"
                                      "<group name=\"gmax\">glut_max*_r</group></weakness>\n"
                                      "<strength>1 0.5 0</strength>\n"
                                      "<setting path=\"planner/step_length\">0.5 0.6</setting>");
  SweepSpec spec = readSweep(file);
  auto studies = expandSweep(spec);
  ASSERT_EQ(studies.size(), 12u);
  // First axis slowest, last fastest.
  EXPECT_EQ(studies[0].labels, (std::vector<std::string>{"gmed", "1", "0.5"}));
  EXPECT_EQ(studies[1].labels, (std::vector<std::string>{"gmed", "1", "0.6"}));
  EXPECT_EQ(studies[2].labels, (std::vector<std::string>{"gmed", "0.5", "0.5"}));
  EXPECT_EQ(studies[11].labels, (std::vector<std::string>{"gmax", "0", "0.6"}));
  std::set<std::string> ids;
  for (const auto& s : studies) ids.insert(s.id);
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(studies[2].id.rfind("gmed_k0.5_step_length0.5-", 0), 0u) << studies[2].id;
  // Stable: the same sweep read again gives the same ids and study files.
  auto again = expandSweep(readSweep(file));
  for (size_t i = 0; i < studies.size(); ++i) {
    EXPECT_EQ(studies[i].id, again[i].id);
    EXPECT_EQ(studies[i].studyXml, again[i].studyXml);
  }
  // k = 1: the healthy gait, no weakness or optimizer; the force columns keep the muscles.
  StudySpec k1 = readExpanded(studies[0], "sweep_k1");
  EXPECT_FALSE(k1.hasWeakness);
  EXPECT_FALSE(k1.optimize);
  EXPECT_EQ(studies[0].weakenedPatterns, (std::vector<std::string>{"glut_med*_r", "glut_med*_l"}));
  EXPECT_EQ(k1.planner.getDouble("step_length", 0), 0.5);
  // 0 < k < 1: weaken with strength k; the optimizer stays.
  StudySpec k05 = readExpanded(studies[9], "sweep_k05");
  ASSERT_TRUE(k05.hasWeakness);
  EXPECT_EQ(k05.weakness.mode, WeaknessMode::kWeaken);
  EXPECT_EQ(k05.weakness.strength, 0.5);
  EXPECT_EQ(k05.weakness.patterns, (std::vector<std::string>{"glut_max*_r"}));
  EXPECT_TRUE(k05.optimize);
  EXPECT_EQ(k05.planner.getDouble("step_length", 0), 0.6);
  // k = 0: deactivate (the paper's experiment).
  StudySpec k0 = readExpanded(studies[4], "sweep_k0");
  ASSERT_TRUE(k0.hasWeakness);
  EXPECT_EQ(k0.weakness.mode, WeaknessMode::kDeactivate);
  EXPECT_TRUE(k0.optimize);
  // The base study's model path stays valid wherever the expanded study is written.
  EXPECT_TRUE(std::filesystem::exists(k0.modelFile)) << k0.modelFile;
}

TEST(SweepExpand, HashIsFnv1a) {
  // FNV-1a 64 reference values (the empty string is the offset basis).
  EXPECT_EQ(stableHash(""), "cbf29ce484222325");
  EXPECT_EQ(stableHash("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace gaitapp
