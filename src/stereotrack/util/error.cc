#include "stereotrack/util/error.h"

namespace stereotrack::internal {

void FailCheck(const char* file, int line, const char* condition, const std::string& message) {
  std::string text =
      fmt::format("internal error at {}:{}: check '{}' failed", file, line, condition);
  if (!message.empty()) text += ": " + message;
  throw InternalError(text);
}

}  // namespace stereotrack::internal
