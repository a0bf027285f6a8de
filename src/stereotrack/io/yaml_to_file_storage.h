#pragma once

// cv::FileStorage's YAML parser in OpenCV 4.6 (Debian 12) is not safe on malformed files: fuzz/
// found it throwing std::length_error out of a key cut short (`a:[2,. ]\n:`, where it reads
// before the key's start) and looping for ever on a few hundred bytes of garbage. So YAML (and
// JSON, which cv::FileStorage also writes) is parsed by libyaml, fuzzed for years, and written
// again through cv::FileStorage's own writer: OpenCV's parser then reads only text that OpenCV
// wrote. The files stay plain OpenCV FileStorage files; this changes how they are read, not
// what they may hold.

#include <string>

namespace stereotrack {

// `text` (YAML, with or without OpenCV's "%YAML:1.0" header, or JSON) as cv::FileStorage YAML
// with the same keys, values and !!opencv-matrix tags. Throws Error naming `path` and the line
// for text libyaml does not parse, and for what cv::FileStorage cannot hold: a top level that
// is not keys with values, aliases, keys that are not names, nesting over 32 deep.
std::string ToFileStorageYaml(const std::string& text, const std::string& path);

}  // namespace stereotrack
