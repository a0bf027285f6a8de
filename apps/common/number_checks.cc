#include "common/number_checks.h"

#include <string>

namespace stereotrack::apps {
namespace {

CLI::Validator NumberCheck(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& value) -> std::string {
        double number = 0;
        const bool parsed = CLI::detail::lexical_cast(value, number);
        const char* wanted = zero_allowed ? ">= 0" : "> 0";
        if (parsed && (zero_allowed ? number >= 0 : number > 0)) return {};
        return std::string("expected a number ") + wanted + ", got " + value;
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace

const CLI::Validator kNonNegative = NumberCheck(true);
const CLI::Validator kPositive = NumberCheck(false);

}  // namespace stereotrack::apps
