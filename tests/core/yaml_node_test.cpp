#include "doorsim/core/yaml_node.h"

#include <gtest/gtest.h>

#include "doorsim/core/input_error.h"

namespace doorsim {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlNode, ReadsTypedValuesWithDefaults) {
  const YamlNode n = YamlNode::parse("a: 1.5\nb: {c: [1, 2, 3]}\nname: x\nflag: true\n", "t.yaml");
  EXPECT_DOUBLE_EQ(n.number("a", 0, 2), 1.5);
  EXPECT_DOUBLE_EQ(n.number_or("missing", 7.0, 0, 10), 7.0);
  EXPECT_EQ(n["b"].numbers_or("c", {0, 0, 0}, 0, 5), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(n.string("name"), "x");
  EXPECT_TRUE(n.boolean_or("flag", false));
}

TEST(YamlNode, ErrorsNameFileKeyAndValue) {
  const YamlNode n = YamlNode::parse("door: {width: 3.5, colour: red}\nlist: [1, x]\n", "spec.yaml");
  const std::string range = error_of([&] { n["door"].number("width", 0.7, 1.0); });
  EXPECT_NE(range.find("spec.yaml"), std::string::npos) << range;
  EXPECT_NE(range.find("door.width"), std::string::npos) << range;
  EXPECT_NE(range.find("3.5"), std::string::npos) << range;
  const std::string unknown = error_of([&] { n["door"].allow_only({"width", "color"}); });
  EXPECT_NE(unknown.find("door.colour"), std::string::npos) << unknown;
  const std::string missing = error_of([&] { n["door"].number("height", 1, 3); });
  EXPECT_NE(missing.find("door.height"), std::string::npos) << missing;
  const std::string not_number = error_of([&] { n["list"].at(1).as_number(0, 10); });
  EXPECT_NE(not_number.find("list[1]"), std::string::npos) << not_number;
  const std::string choice = error_of([&] { n["door"].choice_or("colour", "", {"blue", "green"}); });
  EXPECT_NE(choice.find("'red'"), std::string::npos) << choice;
}

TEST(YamlNode, SyntaxErrorsAndMissingFilesAreInputErrors) {
  EXPECT_THROW(YamlNode::parse("a: [1, 2\n", "bad.yaml"), InputError);
  EXPECT_THROW(YamlNode::load_file("/nonexistent/file.yaml"), InputError);
  const std::string msg = error_of([] { YamlNode::parse("a: : :\n  - b", "bad2.yaml"); });
  EXPECT_NE(msg.find("bad2.yaml"), std::string::npos);
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(YamlNode, RejectsNonFiniteAndNonInteger) {
  const YamlNode n = YamlNode::parse("a: .nan\nb: 2.5\n", "t.yaml");
  EXPECT_THROW(n.number("a", -1e9, 1e9), InputError);
  EXPECT_THROW(n.integer_or("b", 0, 0, 10), InputError);
}

}  // namespace
}  // namespace doorsim
