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

namespace {
std::string repeat_path(const std::string& repeat) {
  return R"({"format": "rinscal-path/1", "end_s": 1000, "steps": [
    {"start_s": 10, "axis": "outer", "angle_deg": 90, "rate_deg_s": 10, "accel_deg_s2": 10}],
    "repeat": )" +
         repeat + "}";
}
std::string repeat_error(const std::string& repeat) {
  try {
    path_from_json(repeat_path(repeat));
  } catch (const PathError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PathJson, RepeatAppendsWholeCyclesAfterTheSteps) {
  const RotationPath p = path_from_json(repeat_path(R"({"start_s": 100, "period_s": 300, "until_s": 1000,
      "steps": [{"start_s": 0, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
                {"start_s": 60, "axis": "inner", "angle_deg": -180, "rate_deg_s": 20, "accel_deg_s2": 20}]})"));
  // Cycles at 100, 400 and 700 s; the one at 1000 s would end after until_s.
  ASSERT_EQ(p.steps.size(), 1u + 3u * 2u);
  EXPECT_EQ(p.steps[0].start_s, 10.0);
  const double starts[] = {100, 160, 400, 460, 700, 760};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(p.steps[1 + i].start_s, starts[i]);
    EXPECT_EQ(p.steps[1 + i].angle_deg, i % 2 == 0 ? 180.0 : -180.0);
    EXPECT_EQ(p.steps[1 + i].axis, GimbalAxis::Inner);
  }
  EXPECT_TRUE(validate(p, default_gimbal_limits()).empty());
}

TEST(PathJson, RepeatErrorsNameTheField) {
  const std::string step =
      R"({"start_s": 0, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20})";
  EXPECT_NE(repeat_error(R"({"start_s": 100, "period_s": 5, "until_s": 1000, "steps": [)" + step + "]}")
                .find("repeat.steps[0]: ends at 10 s into the cycle, after its period_s of 5 s"),
            std::string::npos);
  EXPECT_NE(repeat_error(R"({"start_s": 100, "period_s": 0, "until_s": 1000, "steps": [)" + step + "]}")
                .find("repeat: field \"period_s\" must be positive"),
            std::string::npos);
  EXPECT_NE(repeat_error(R"({"start_s": 100, "period_s": 300, "until_s": 300, "steps": [)" + step + "]}")
                .find("repeat: no whole cycle of 300 s fits"),
            std::string::npos);
  EXPECT_NE(repeat_error(R"({"start_s": 100, "period_s": 300, "until_s": 1000, "steps": []})")
                .find("repeat: missing non-empty array \"steps\""),
            std::string::npos);
  EXPECT_NE(repeat_error(R"({"start_s": 0, "period_s": 20, "until_s": 1e9, "steps": [)" + step + "]}")
                .find("more than 100000 steps"),
            std::string::npos);
  EXPECT_NE(
      repeat_error(R"({"start_s": 0, "period_s": 20, "until_s": 100, "cycles": 3, "steps": [)" + step + "]}")
          .find("repeat.cycles: unknown field"),
      std::string::npos);
  EXPECT_NE(repeat_error(R"({"start_s": 0, "period_s": 20, "until_s": 100, "steps": [{"start_s": 0}]})")
                .find("repeat.steps[0]: field \"axis\""),
            std::string::npos);
}

TEST(PathJson, TruncatedKeepsTheStepsThatFinish) {
  const RotationPath p = table2_path();
  // Table 2's steps start at 180 s and every 90 s; a 20 deg/s turn of 90 deg lasts 5.5 s.
  const RotationPath cut = truncated(p, 275.0);
  ASSERT_EQ(cut.steps.size(), 1u);
  EXPECT_EQ(cut.steps[0], p.steps[0]);
  EXPECT_EQ(cut.end_s, 275.0);
  EXPECT_TRUE(validate(cut, default_gimbal_limits(), 275.0).empty());
}
