// Parameter schemas (algorithms/core/param_schema.h) on a hand-made Params
// struct whose answers are known, and the shape-from-shading schema against
// its Params structs.
#include <gtest/gtest.h>

#include "algorithms/core/param_schema.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "tests/test_util.h"

using namespace sb;
using sb::test::expectError;

namespace {

struct Toy {
  double step = 0.25;
  int count = 3;
  bool on = true;
  std::string mode = "b";
  struct Inner {
    double depth = 7;
  } inner;
};

const ParamSchema<Toy>& toySchema() {
  static const ParamSchema<Toy> s = [] {
    ParamSchema<Toy> t("toy", "none");
    t.real("Step", "Step", +[](Toy& p) -> double& { return p.step; }, 0, 1, "px", "the step", "eq 1")
        .integer("Count", "Count", +[](Toy& p) -> int& { return p.count; }, 1, 10, "", "how many")
        .flag("On", "On", +[](Toy& p) -> bool& { return p.on; }, "switch")
        .choice("Mode", "Mode", +[](Toy& p) -> std::string& { return p.mode; }, {"a", "b"}, "which")
        .real("Depth", "Depth", +[](Toy& p) -> double& { return p.inner.depth; }, -100, 100, "", "nested");
    return t;
  }();
  return s;
}

} // namespace

TEST(ParamSchema, DefaultsAreTheDefaultConstructedMembers) {
  const auto specs = toySchema().specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(std::get<double>(specs[0].defaultValue), 0.25);
  EXPECT_EQ(std::get<long long>(specs[1].defaultValue), 3);
  EXPECT_EQ(std::get<bool>(specs[2].defaultValue), true);
  EXPECT_EQ(std::get<std::string>(specs[3].defaultValue), "b");
  EXPECT_EQ(std::get<double>(specs[4].defaultValue), 7.0);
  EXPECT_EQ(specs[0].unit, "px");
  EXPECT_EQ(specs[0].reference, "eq 1");
  EXPECT_EQ(specs[3].choices, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(specs[1].min, 1.0);
  EXPECT_EQ(specs[1].max, 10.0);
}

TEST(ParamSchema, SetsThroughTheAccessorsAndRefusesOutOfRangeLeavingTheParamsUnchanged) {
  Toy p;
  toySchema().set(p, "Depth", -3.5);
  EXPECT_EQ(p.inner.depth, -3.5);
  toySchema().set(p, "Step", 1LL); // an integer is accepted for a real
  EXPECT_EQ(p.step, 1.0);
  toySchema().setFromString(p, "Count", "9");
  EXPECT_EQ(p.count, 9);
  toySchema().setFromString(p, "On", "off");
  EXPECT_FALSE(p.on);
  toySchema().setFromString(p, "Mode", "a");
  EXPECT_EQ(p.mode, "a");
  EXPECT_EQ(std::get<long long>(toySchema().get(p, "Count")), 9);

  expectError(ErrorCode::InvalidArgument, [&] { toySchema().set(p, "Step", 1.5); }, "property Step: 1.5 is outside [0, 1] (the step)");
  expectError(ErrorCode::InvalidArgument, [&] { toySchema().setFromString(p, "Count", "11"); }, "11 is outside [1, 10]");
  expectError(ErrorCode::InvalidArgument, [&] { toySchema().setFromString(p, "Count", "2.5"); }, "'2.5' is not a valid int");
  expectError(ErrorCode::InvalidArgument, [&] { toySchema().setFromString(p, "Mode", "c"); }, "'c' is not one of: a, b");
  expectError(ErrorCode::InvalidArgument, [&] { toySchema().set(p, "Step", std::string("x")); }, "expects a number");
  expectError(ErrorCode::InvalidArgument, [&] { toySchema().set(p, "Nope", 1.0); }, "no parameter 'Nope' (parameters: Step, Count, On, Mode, Depth)");
  EXPECT_EQ(p.step, 1.0); // unchanged by the refusals
  EXPECT_EQ(p.count, 9);
  EXPECT_EQ(p.mode, "a");
}

TEST(ParamSchema, ADuplicateNameIsABug) {
  ParamSchema<Toy> t("toy", "");
  t.real("Step", "Step", +[](Toy& p) -> double& { return p.step; }, 0, 1, "", "");
  expectError(ErrorCode::Internal, [&] { t.real("Step", "Again", +[](Toy& p) -> double& { return p.inner.depth; }, 0, 1, "", ""); },
              "declared twice");
}

TEST(ShapeFromShadingSchema, DefaultsAreTheParamsStructs) {
  const auto& s = shapeFromShadingSchema();
  const ShapeFromShadingOptions o;
  EXPECT_EQ(std::get<std::string>(s.get(o, "Method")), "yang-han");
  EXPECT_EQ(std::get<double>(s.get(o, "Mu")), SfsParams{}.mu);
  EXPECT_EQ(std::get<long long>(s.get(o, "Iterations")), SfsParams{}.iterations);
  EXPECT_EQ(std::get<long long>(s.get(o, "TsaiShahIterations")), TsaiShahParams{}.iterations);
  EXPECT_EQ(std::get<double>(s.get(o, "KalmanNoise")), TsaiShahParams{}.W);
  EXPECT_EQ(std::get<double>(s.get(o, "LightZ")), 1.0);
  for (const auto& f : s.fields()) EXPECT_FALSE(f.spec.doc.empty()) << f.spec.name;
  for (const auto& f : s.fields()) EXPECT_FALSE(f.spec.reference.empty()) << f.spec.name;
}

TEST(ShapeFromShadingSchema, TheOptionsRunTheChosenMethod) {
  cv::Mat z, m;
  sphereHeight(32, 12, z, m);
  ShapeFromShadingOptions o;
  o.light = Eigen::Vector3d(0.3, 0.2, 1);
  const cv::Mat img = renderShading(z, o.reflectance());
  o.yangHan.iterations = 3;
  const SfsResult yh = shapeFromShading(img, m, o);
  EXPECT_EQ(yh.energy.size(), 4u); // before each of the 3 steps and after the last
  const SfsResult direct = yangHan(img, m, o.reflectance(), o.yangHan);
  EXPECT_EQ(cv::norm(yh.height, direct.height, cv::NORM_INF), 0.0);
  o.method = "tsai-shah";
  const SfsResult ts = shapeFromShading(img, m, o);
  EXPECT_EQ(cv::norm(ts.height, tsaiShah(img, m, o.reflectance(), o.tsaiShah).height, cv::NORM_INF), 0.0);
  o.method = "horn";
  expectError(ErrorCode::InvalidArgument, [&] { shapeFromShading(img, m, o); }, "unknown method 'horn'");
}

// An enum member published as a choice and as a flag, through getter and setter.
TEST(ParamSchema, EnumMembersArePublishedByTheirNames) {
  enum class Shade { Flat, Smooth };
  struct Look {
    Shade shade = Shade::Smooth;
    Shade edges = Shade::Flat;
  };
  ParamSchema<Look> s("look", "none");
  s.choiceOf("Shade", "Shade", {"flat", "smooth"}, [](const Look& l) { return std::string(l.shade == Shade::Flat ? "flat" : "smooth"); },
             [](Look& l, const std::string& v) { l.shade = v == "flat" ? Shade::Flat : Shade::Smooth; }, "shading")
      .flagOf("SmoothEdges", "Smooth edges", [](const Look& l) { return l.edges == Shade::Smooth; },
              [](Look& l, bool v) { l.edges = v ? Shade::Smooth : Shade::Flat; }, "edges");
  EXPECT_EQ(toString(s.field("Shade").spec.defaultValue), "smooth");
  EXPECT_EQ(s.field("Shade").spec.max, 1);
  EXPECT_EQ(toString(s.field("SmoothEdges").spec.defaultValue), "false");
  Look l;
  s.setFromString(l, "Shade", "flat");
  s.setFromString(l, "SmoothEdges", "true");
  EXPECT_EQ(l.shade, Shade::Flat);
  EXPECT_EQ(l.edges, Shade::Smooth);
  expectError(ErrorCode::InvalidArgument, [&] { s.setFromString(l, "Shade", "glossy"); }, "Shade");
  EXPECT_EQ(l.shade, Shade::Flat);
}
