#include "stereotrack/io/well_formed_xml.h"

#include <expat.h>

#include <limits>
#include <memory>

#include "stereotrack/util/error.h"

namespace stereotrack {

void CheckWellFormedXml(const std::string& text, const std::string& path) {
  const std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(
      XML_ParserCreate(nullptr), &XML_ParserFree);
  CHECK(parser != nullptr, "expat could not make a parser");
  THROW_CHECK(text.size() < static_cast<size_t>(std::numeric_limits<int>::max()),
              "{}: too large for an XML file",
              path);
  if (XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), /*isFinal=*/1) ==
      XML_STATUS_OK) {
    return;
  }
  ThrowError("{}: line {}: {} (not well-formed XML; it may be truncated)",
             path,
             XML_GetCurrentLineNumber(parser.get()),
             XML_ErrorString(XML_GetErrorCode(parser.get())));
}

}  // namespace stereotrack
