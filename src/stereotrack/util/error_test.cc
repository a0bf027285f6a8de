#include "stereotrack/util/error.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(Error, ThrowCheckFormatsTheMessage) {
  try {
    THROW_CHECK(1 + 1 == 3, "file {}: key '{}' expected {}", "rig.yaml", "M1", "3x3");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "file rig.yaml: key 'M1' expected 3x3");
  }
  EXPECT_NO_THROW(THROW_CHECK(true, "never"));
}

TEST(Error, CheckThrowsInternalErrorWithPlace) {
  try {
    CHECK(2 < 1, "two is {}", 2);
    FAIL() << "no throw";
  } catch (const InternalError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("error_test.cc"), std::string::npos) << text;
    EXPECT_NE(text.find("2 < 1"), std::string::npos) << text;
    EXPECT_NE(text.find("two is 2"), std::string::npos) << text;
  }
}

TEST(Error, UsageErrorIsAnError) { EXPECT_THROW(throw UsageError("x"), Error); }

}  // namespace
}  // namespace stereotrack
