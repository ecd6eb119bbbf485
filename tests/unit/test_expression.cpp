#include <gtest/gtest.h>

#include <cmath>

#include "sphflume/expression.hpp"

namespace {

using sph::Expression;

TEST(Expression, EvaluatesArithmeticFunctionsAndPrecedence) {
  EXPECT_DOUBLE_EQ(Expression::parse("1 + 2*3")(0), 7.0);
  EXPECT_DOUBLE_EQ(Expression::parse("-2^2")(0), -4.0);
  EXPECT_DOUBLE_EQ(Expression::parse("2^3^2")(0), 512.0);
  EXPECT_DOUBLE_EQ(Expression::parse("(1+2)*t")(2.0), 6.0);
  EXPECT_NEAR(Expression::parse("0.1*sin(2*pi*t/2)*min(t/3, 1)")(1.5), 0.1 * std::sin(M_PI * 1.5) * 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(Expression::parse("max(t, 1e-3)")(0), 1e-3);
}

TEST(Expression, RejectsFormulasThatWouldOverflowTheStack) {
  const std::string deep = std::string(100000, '(') + "t" + std::string(100000, ')');
  EXPECT_THROW(Expression::parse(deep), std::invalid_argument);
  EXPECT_THROW(Expression::parse("t" + std::string(2000, '+') + "t"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(Expression::parse(std::string(50, '(') + "t" + std::string(50, ')'))(2.0), 2.0);
}

TEST(Expression, RejectsBadFormulasNamingThePosition) {
  for (const char* bad : {"", "1 +", "sin(t", "foo(t)", "x*2", "2 $ 3", "min(1)"}) {
    EXPECT_THROW(Expression::parse(bad), std::invalid_argument) << bad;
  }
  try {
    Expression::parse("t + y");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown name 'y'"), std::string::npos) << e.what();
  }
}

}  // namespace
