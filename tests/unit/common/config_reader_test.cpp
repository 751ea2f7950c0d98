#include "common/config/config_reader.h"

#include <gtest/gtest.h>

namespace legged {
namespace {

ConfigFile parse(const std::string& text) {
  auto f = ConfigFile::parse(text, "test.yaml");
  EXPECT_TRUE(f.ok()) << f.status().message();
  return *f;
}

TEST(ConfigReader, ReadsRequiredAndOptionalValues) {
  ConfigFile f = parse("length_m: 3.5\nname: x\nflag: true\n");
  ConfigMap m = f.root();
  double length = 0, width = 2.0;
  std::string name;
  bool flag = false;
  m.required("length_m", &length).optional("width_m", &width).required("name", &name).optional("flag", &flag);
  ASSERT_TRUE(m.finish().ok()) << m.finish().message();
  EXPECT_DOUBLE_EQ(length, 3.5);
  EXPECT_DOUBLE_EQ(width, 2.0);  // absent optional keeps its default
  EXPECT_EQ(name, "x");
  EXPECT_TRUE(flag);
}

TEST(ConfigReader, MisspeltKeyIsNamedWithLineAndSuggestion) {
  ConfigFile f = parse("width_m: 2\nlenght_m: 3\n");
  ConfigMap m = f.root();
  double length = 0, width = 0;
  m.optional("length_m", &length).optional("width_m", &width);
  const Status s = m.finish();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "test.yaml:2: lenght_m: unknown key (did you mean 'length_m'?)");
}

TEST(ConfigReader, UnknownKeyInsideAChildIsFound) {
  ConfigFile f = parse("camera:\n  width_px: 88\n  hieght_px: 60\n");
  ConfigMap m = f.root();
  int w = 0, h = 0;
  m.child("camera").optional("width_px", &w).optional("height_px", &h);
  const Status s = m.finish();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "test.yaml:3: camera.hieght_px: unknown key (did you mean 'height_px'?)");
}

TEST(ConfigReader, WrongTypeAndRangeAreErrors) {
  {
    ConfigFile f = parse("half_s: ten\n");
    ConfigMap m = f.root();
    double v = 0;
    m.required("half_s", &v);
    EXPECT_EQ(m.finish().message(), "test.yaml:1: half_s: expected a number, got 'ten'");
  }
  {
    ConfigFile f = parse("half_s: -3\n");
    ConfigMap m = f.root();
    double v = 0;
    m.required("half_s", &v, Range{0.04, 3600});
    EXPECT_EQ(m.finish().message(), "test.yaml:1: half_s: -3 is out of range [0.04, 3600]");
  }
  {
    ConfigFile f = parse("other: 1\n");
    ConfigMap m = f.root();
    double v = 0;
    m.required("half_s", &v);
    m.optional("other", &v);
    EXPECT_EQ(m.finish().message(), "test.yaml:1: half_s: missing required key");
  }
}

TEST(ConfigReader, SyntaxErrorNamesTheLine) {
  auto f = ConfigFile::parse("a: 1\nb: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.status().message().find("bad.yaml:"), std::string::npos);
  EXPECT_NE(f.status().message().find("YAML syntax error"), std::string::npos);
}

TEST(ConfigReader, MissingFileIsAnError) {
  auto f = ConfigFile::load("/nonexistent/dir/field.yaml");
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.status().message(), "/nonexistent/dir/field.yaml: cannot open file");
}

TEST(ConfigReader, EditDistance) {
  EXPECT_EQ(edit_distance("length_m", "lenght_m"), 2);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("same", "same"), 0);
}

}  // namespace
}  // namespace legged
