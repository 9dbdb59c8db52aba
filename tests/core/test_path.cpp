#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rinscal/gimbal/path.h"
#include "rinscal/math/units.h"

using namespace rinscal;

TEST(Table2, AttitudeLettersAfterEveryStepMatchThePaper) {
  // Last column of the paper's Table 2, row 0 is the start (t = 0 s).
  const std::vector<std::string> paper = {"ENU", "EUS", "EDN", "EUS", "UWS", "DES", "UWS",
                                          "SWD", "NWU", "SWD", "DWN", "NWU", "UWS", "WDS",
                                          "DES", "EUS", "ESD", "EDN", "ENU"};
  const RotationPath p = table2_path();
  ASSERT_EQ(p.steps.size(), 18u);
  EXPECT_EQ(attitude_letters_per_step(p), paper);
}

TEST(Table2, TimesAxesAndRatesMatchThePaper) {
  const RotationPath p = table2_path();
  const std::string axes = "OOOIIIOOOOOOIIIOOO";
  for (int i = 0; i < 18; ++i) {
    EXPECT_DOUBLE_EQ(p.steps[i].start_s, 180.0 + 90.0 * i);
    EXPECT_EQ(p.steps[i].axis == GimbalAxis::Inner ? 'I' : 'O', axes[i]) << i;
    EXPECT_DOUBLE_EQ(p.steps[i].rate_deg_s, 20.0);
  }
  EXPECT_DOUBLE_EQ(p.end_s, 1800.0);
  EXPECT_TRUE(validate(p, default_gimbal_limits(), 1800.0).empty());
}

TEST(RotationPath, StepDurationIsTrapezoidalOrTriangular) {
  // 180 deg at 20 deg/s with 20 deg/s^2: 1 s ramps, 9 s + 1 s in all.
  EXPECT_DOUBLE_EQ(step_duration_s({0, GimbalAxis::Outer, 180, 20, 20}), 10.0);
  // 10 deg at 20 deg/s with 20 deg/s^2 never reaches 20 deg/s: 2 sqrt(10/20).
  EXPECT_DOUBLE_EQ(step_duration_s({0, GimbalAxis::Outer, -10, 20, 20}), 2.0 * std::sqrt(0.5));
}

TEST(RotationPath, ValidationNamesStepFieldAndLimit) {
  RotationPath p;
  p.end_s = 100;
  p.steps = {{-1, GimbalAxis::Outer, 90, 20, 20},
             {4, GimbalAxis::Inner, 90, 80, 20},
             {30, GimbalAxis::Inner, 0, 20, 500},
             {95, GimbalAxis::Outer, 90, 20, 20}};
  const auto problems = validate(p, default_gimbal_limits(), 60.0);
  std::vector<std::string> msgs;
  for (const auto& pr : problems) msgs.push_back(pr.message);
  const std::vector<std::string> expected = {
      "step 1: start time -1 s is negative",
      "step 2: starts at 4 s, before step 1 ends at 4.5 s",
      "step 2: rate 80 deg/s exceeds the gimbal limit of 60 deg/s",
      "step 3: rotation angle is zero",
      "step 3: acceleration 500 deg/s^2 exceeds the gimbal limit of 200 deg/s^2",
      "path ends at 100 s, before the last rotation finishes at 100.5 s",
      "path of 100 s is longer than the session (60 s)"};
  EXPECT_EQ(msgs, expected);
  EXPECT_EQ(problems[2].field, "rate_deg_s");
  EXPECT_EQ(problems[2].step, 1);
}

TEST(RotationPath, JsonRoundTripIsExact) {
  const RotationPath p = table2_path();
  EXPECT_EQ(path_from_json(path_to_json(p)), p);
  const auto file = std::filesystem::temp_directory_path() / "rinscal_test_path.json";
  save_path(p, file.string());
  EXPECT_EQ(load_path(file.string()), p);
  std::filesystem::remove(file);
}

TEST(RotationPath, JsonErrorsNameTheField) {
  auto msg = [](const std::string& text) {
    try {
      path_from_json(text);
    } catch (const PathError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg(R"({"format":"rinscal-path/2","end_s":1,"steps":[]})"),
            "unknown format \"rinscal-path/2\" (expected \"rinscal-path/1\")");
  EXPECT_EQ(msg(R"({"format":"rinscal-path/1","steps":[]})"), "path: missing field \"end_s\"");
  EXPECT_EQ(msg(R"({"format":"rinscal-path/1","end_s":10,"steps":[{"start_s":1,"axis":"middle"}]})"),
            "steps[0]: field \"axis\" must be \"inner\" or \"outer\"");
  EXPECT_EQ(msg(R"({"format":"rinscal-path/1","end_s":10,"steps":[{"start_s":"x","axis":"inner"}]})"),
            "steps[0]: field \"start_s\" must be a number");
  EXPECT_NE(msg("{not json").find("not valid JSON"), std::string::npos);
  try {
    load_path("/nonexistent/dir/p.json");
    FAIL();
  } catch (const PathError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/p.json: cannot open");
  }
}

TEST(Documents, OversizedFilesAreRefusedNotRead) {
  // A 2 GB sparse file: refused from its size before anything is allocated.
  const auto file = std::filesystem::temp_directory_path() / "rinscal_test_huge.json";
  { std::ofstream out(file, std::ios::binary); }
  std::filesystem::resize_file(file, std::uintmax_t{2} << 30);
  try {
    load_path(file.string());
    FAIL() << "accepted a 2 GB path file";
  } catch (const PathError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": larger than 16 MB, not a RINScal document");
  }
  std::filesystem::remove(file);
}
