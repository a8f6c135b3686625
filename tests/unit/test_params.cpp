// Params: typed parsing, ranges, choices and clear errors.
#include <gtest/gtest.h>

#include "base/params.h"

namespace shadelab {
namespace {

Params sample() {
  Params p;
  p.addBool("on", true, "a switch");
  p.addInt("shells", 30, 1, 128, "how many");
  p.addFloat("exposure", 1.0f, 0.0f, 10.0f, "brightness");
  p.addVec3("pos", {0, 10, 0}, -100.0f, 100.0f, "where");
  p.addColor("color", {1, 1, 1}, 50.0f, "what color");
  p.addChoice("model", "phong", {"phong", "blinn"}, "which");
  p.addPath("mesh", "a file");
  return p;
}

std::string errorOf(Params& p, const std::string& assignment) {
  auto r = p.assign(assignment);
  return r ? std::string("(no error)") : r.error().message;
}

TEST(Params, ParsesEveryType) {
  Params p = sample();
  EXPECT_TRUE(p.assign("on=false"));
  EXPECT_TRUE(p.assign("shells=64"));
  EXPECT_TRUE(p.assign("exposure=2.5"));
  EXPECT_TRUE(p.assign("pos=1,-2.5,3e1"));
  EXPECT_TRUE(p.assign("color = 0.5, 0.25, 1"));
  EXPECT_TRUE(p.assign("model=blinn"));
  EXPECT_TRUE(p.assign("mesh=/tmp/x.obj"));
  EXPECT_FALSE(p.getBool("on"));
  EXPECT_EQ(p.getInt("shells"), 64);
  EXPECT_FLOAT_EQ(p.getFloat("exposure"), 2.5f);
  EXPECT_EQ(p.getVec3("pos"), glm::vec3(1, -2.5f, 30));
  EXPECT_EQ(p.getVec3("color"), glm::vec3(0.5f, 0.25f, 1));
  EXPECT_EQ(p.getString("model"), "blinn");
  EXPECT_EQ(p.getString("mesh"), "/tmp/x.obj");
  for (const char* b : {"on=1", "on=yes", "on=on", "on=true"}) {
    ASSERT_TRUE(p.assign(b));
    EXPECT_TRUE(p.getBool("on")) << b;
  }
}

TEST(Params, KeepsDefaultsAndOrder) {
  Params p = sample();
  ASSERT_TRUE(p.assign("exposure=3"));
  const Param* e = p.find("exposure");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(std::get<float>(e->defaultValue), 1.0f);
  EXPECT_EQ(p.list().front().name, "on");
  EXPECT_EQ(p.list().back().name, "mesh");
  EXPECT_EQ(formatParamValue(*p.find("pos"), p.find("pos")->value), "0,10,0");
}

TEST(Params, RejectsOutOfRangeValuesAndLeavesTheOldValue) {
  Params p = sample();
  EXPECT_EQ(errorOf(p, "exposure=11"), "parameter 'exposure': 11 is outside the range [0, 10]");
  EXPECT_EQ(errorOf(p, "shells=0"), "parameter 'shells': 0 is outside the range [1, 128]");
  EXPECT_EQ(errorOf(p, "pos=0,101,0"), "parameter 'pos': 0,101,0 is outside the range [-100, 100]");
  EXPECT_EQ(errorOf(p, "color=-1,0,0"), "parameter 'color': -1,0,0 is outside the range [0, 50]");
  EXPECT_FLOAT_EQ(p.getFloat("exposure"), 1.0f);
  EXPECT_EQ(p.getInt("shells"), 30);
}

TEST(Params, RejectsWhatDoesNotParse) {
  Params p = sample();
  EXPECT_EQ(errorOf(p, "exposure=abc"),
            "parameter 'exposure': cannot parse 'abc', expected a finite number");
  EXPECT_EQ(errorOf(p, "exposure=nan"),
            "parameter 'exposure': cannot parse 'nan', expected a finite number");
  EXPECT_EQ(errorOf(p, "exposure=inf"),
            "parameter 'exposure': cannot parse 'inf', expected a finite number");
  EXPECT_EQ(errorOf(p, "exposure=1e999"),
            "parameter 'exposure': cannot parse '1e999', expected a finite number");
  EXPECT_EQ(errorOf(p, "shells=2.5"),
            "parameter 'shells': cannot parse '2.5', expected an integer");
  EXPECT_EQ(errorOf(p, "shells=99999999999"),
            "parameter 'shells': cannot parse '99999999999', expected an integer");
  EXPECT_EQ(errorOf(p, "on=maybe"), "parameter 'on': cannot parse 'maybe', expected true or false");
  EXPECT_EQ(errorOf(p, "pos=1,2"),
            "parameter 'pos': cannot parse '1,2', expected three numbers x,y,z");
  EXPECT_EQ(errorOf(p, "pos=1,2,3,4"),
            "parameter 'pos': cannot parse '1,2,3,4', expected three numbers x,y,z");
  EXPECT_EQ(errorOf(p, "model=gouraud"),
            "parameter 'model': 'gouraud' is not one of: phong, blinn");
}

TEST(Params, RejectsUnknownNamesAndMalformedAssignments) {
  Params p = sample();
  EXPECT_EQ(errorOf(p, "nope=1"), "unknown parameter 'nope' (see `shadelab list`)");
  EXPECT_EQ(errorOf(p, "exposure"), "--set 'exposure': expected name=value");
  EXPECT_EQ(errorOf(p, "=3"), "--set '=3': expected name=value");
}

TEST(Params, SetValueChecksTypeAndRange) {
  Params p = sample();
  EXPECT_TRUE(p.setValue("exposure", 4.0f));
  EXPECT_FALSE(p.setValue("exposure", 40.0f));
  EXPECT_FALSE(p.setValue("exposure", 4));  // an int is not a float
  EXPECT_FLOAT_EQ(p.getFloat("exposure"), 4.0f);
}

}  // namespace
}  // namespace shadelab
