#include "conbe/mcap/ros2msg_syntax.hpp"
#include "mcap_test_file.hpp"

#include <gtest/gtest.h>

using conbe::mcap::ros2msg_problem;

TEST(Ros2MsgSyntax, SchemasWithDependenciesParse) {
  EXPECT_EQ(ros2msg_problem(conbe::mcap::test::stamped_schema), std::nullopt);
  EXPECT_EQ(ros2msg_problem("string<=16[<=4] names\nuint8[] data\nfloat64 x 1.5\nint32 N = 3  # constant\n"), std::nullopt);
  EXPECT_EQ(ros2msg_problem(""), std::nullopt);  // a message without fields
}

TEST(Ros2MsgSyntax, ProblemsNameTheLine) {
  EXPECT_EQ(ros2msg_problem("float64 x\nfloat64\n"), "line 2: 'float64' has a type but no name");
  EXPECT_EQ(ros2msg_problem("float64[x] a\n"), "line 1: 'float64[x]' has a malformed array size");
  EXPECT_EQ(ros2msg_problem("pkg/Missing m\n"), "line 1: uses pkg/Missing, which the schema does not define");
  EXPECT_EQ(ros2msg_problem("int32 a\n=====\nnot a msg line\n"), "line 3: expected 'MSG: pkg/Name' after a line of '=', got 'not a msg line'");
  EXPECT_EQ(ros2msg_problem("int32 a\n======\n"), "line 2: the text ends after a line of '=' without 'MSG: pkg/Name'");
  EXPECT_EQ(ros2msg_problem("float64 9x\n"), "line 1: field '9x' is no identifier");
  EXPECT_EQ(ros2msg_problem("pkg/T[] X=1\n"), "line 1: constant X has the non-primitive type 'pkg/T[]'");
}
