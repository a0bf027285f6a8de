#pragma once

// A guard in front of cv::FileStorage's XML parser, which in OpenCV 4.6 (Debian 12) reads
// through a null pointer on some malformed files (an attribute's '=' at the end of the text,
// `<?xml version=`; found by fuzz/). expat, a parser fuzzed for years, checks the text first.

#include <string>

namespace stereotrack {

// Throws Error naming `path`, the line and expat's reason unless `text` is well-formed XML.
void CheckWellFormedXml(const std::string& text, const std::string& path);

}  // namespace stereotrack
