#include "inkshape/util/config_lines.h"

#include <gtest/gtest.h>

namespace inkshape::util {
namespace {

TEST(ConfigLines, TrimRemovesBlanksOnly) {
  EXPECT_EQ(trim("  a b\t\r\n"), "a b");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim(""), "");
}

TEST(ConfigLines, EntriesWithLineNumbersCommentsSkipped) {
  auto lines =
      parse_config_lines("# kiosk\ncanvas = 800x600 # wide\n\n  export=out  \n", "k.conf", {.trailing_comments = true});
  ASSERT_TRUE(lines) << lines.error().message;
  ASSERT_EQ(lines->size(), 2u);
  EXPECT_EQ((*lines)[0].number, 2u);
  EXPECT_EQ((*lines)[0].key, "canvas");
  EXPECT_EQ((*lines)[0].value, "800x600");
  EXPECT_EQ((*lines)[1].number, 4u);
  EXPECT_EQ((*lines)[1].value, "out");
}

TEST(ConfigLines, SectionsWhenAllowed) {
  auto lines = parse_config_lines("[Huion]\nMatchVidPid=256c:006d\n", "q", {.sections = true});
  ASSERT_TRUE(lines);
  ASSERT_EQ(lines->size(), 2u);
  EXPECT_TRUE((*lines)[0].section);
  EXPECT_EQ((*lines)[0].key, "Huion");
  EXPECT_FALSE((*lines)[1].section);
}

TEST(ConfigLines, ErrorsNameTheFileAndLine) {
  auto no_eq = parse_config_lines("a = 1\nnonsense\n", "k.conf");
  ASSERT_FALSE(no_eq);
  EXPECT_EQ(no_eq.error().message, "k.conf:2: expected key = value");
  auto outside = parse_config_lines("MatchName=x\n", "q", {.sections = true});
  ASSERT_FALSE(outside);
  EXPECT_NE(outside.error().message.find("q:1: key outside a [section]"), std::string::npos);
  auto open_header = parse_config_lines("[Huion\n", "q", {.sections = true});
  ASSERT_FALSE(open_header);
  EXPECT_NE(open_header.error().message.find("must end with ']'"), std::string::npos);
  // Without sections a bracketed line is just a line without '='.
  EXPECT_FALSE(parse_config_lines("[x]\n", "k"));
}

TEST(ConfigLines, YesNoValues) {
  EXPECT_EQ(parse_config_bool("true"), true);
  EXPECT_EQ(parse_config_bool("1"), true);
  EXPECT_EQ(parse_config_bool("false"), false);
  EXPECT_EQ(parse_config_bool("0"), false);
  EXPECT_EQ(parse_config_bool("on"), true);
  EXPECT_EQ(parse_config_bool("off"), false);
  EXPECT_FALSE(parse_config_bool("yes"));
  EXPECT_FALSE(parse_config_bool("True"));
  EXPECT_FALSE(parse_config_bool(""));
}

}  // namespace
}  // namespace inkshape::util
