#include "stereotrack/io/yaml_to_file_storage.h"

#include <yaml.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <opencv2/core.hpp>
#include <vector>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr size_t kMaxDepth = 32;
constexpr const char* kYamlTagPrefix = "tag:yaml.org,2002:";

// One open mapping or sequence: a mapping alternates between its keys and their values.
struct Level {
  bool is_map = true;
  bool expecting_key = true;
  std::string key;
};

// Releases what libyaml allocated, whichever way the loop is left.
struct Parser {
  yaml_parser_t parser;
  Parser() { CHECK(yaml_parser_initialize(&parser) == 1, "libyaml could not make a parser"); }
  ~Parser() { yaml_parser_delete(&parser); }
};
struct Event {
  yaml_event_t event;
  ~Event() { yaml_event_delete(&event); }
};

// A plain scalar as cv::FileStorage's YAML reader types it: an int, a real or text.
void WriteScalar(cv::FileStorage& out,
                 const std::string& key,
                 const std::string& value,
                 bool plain) {
  if (plain && !value.empty()) {
    const char* begin = value.c_str();
    char* end = nullptr;
    errno = 0;
    const long integer = std::strtol(begin, &end, 10);
    if (*end == '\0' && errno == 0 && integer >= INT_MIN && integer <= INT_MAX) {
      out.write(key, static_cast<int>(integer));
      return;
    }
    // Numbers start as cv::FileStorage's reader wants them to (so "nan" stays text).
    const bool numeric = std::isdigit(static_cast<unsigned char>(value[0])) ||
                         (value.size() > 1 && std::strchr("+-.", value[0]) != nullptr &&
                          (std::isdigit(static_cast<unsigned char>(value[1])) || value[1] == '.'));
    const double real = std::strtod(begin, &end);
    if (numeric && *end == '\0') {
      out.write(key, real);
      return;
    }
  }
  out.write(key, value);
}

std::string TypeName(const yaml_char_t* tag) {
  if (tag == nullptr) return "";
  const std::string name(reinterpret_cast<const char*>(tag));
  const std::string prefix = kYamlTagPrefix;
  if (name.rfind(prefix, 0) != 0) return "";
  const std::string type = name.substr(prefix.size());
  return type == "opencv-matrix" || type == "opencv-nd-matrix" ? type : "";
}

}  // namespace

std::string ToFileStorageYaml(const std::string& text, const std::string& path) {
  // libyaml reads "%YAML 1.1", not OpenCV's "%YAML:1.0": blank it, keeping the line numbers.
  std::string yaml = text;
  const size_t first = yaml.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && yaml.compare(first, 6, "%YAML:") == 0) {
    const size_t end = yaml.find('\n', first);
    yaml.replace(first, (end == std::string::npos ? yaml.size() : end) - first, "");
  }
  Parser parser;
  yaml_parser_set_input_string(
      &parser.parser, reinterpret_cast<const unsigned char*>(yaml.data()), yaml.size());
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  std::vector<Level> levels;
  for (bool done = false; !done;) {
    Event event;
    if (yaml_parser_parse(&parser.parser, &event.event) != 1) {
      ThrowError("{}: line {}: {} (not valid YAML or JSON; it may be truncated)",
                 path,
                 parser.parser.problem_mark.line + 1,
                 parser.parser.problem != nullptr ? parser.parser.problem : "unreadable");
    }
    const size_t line = event.event.start_mark.line + 1;
    try {
      switch (event.event.type) {
        case YAML_DOCUMENT_END_EVENT:
        case YAML_STREAM_END_EVENT:
          done = true;  // the first document only, as cv::FileStorage's keys see it
          break;
        case YAML_ALIAS_EVENT:
          ThrowError("{}: line {}: an alias (*name), which OpenCV's files do not have", path, line);
        case YAML_SCALAR_EVENT: {
          const std::string value(reinterpret_cast<const char*>(event.event.data.scalar.value),
                                  event.event.data.scalar.length);
          THROW_CHECK(!levels.empty(),
                      "{}: the top level is a single value, not keys with values (key: value)",
                      path);
          Level& level = levels.back();
          if (level.is_map && level.expecting_key) {
            level.key = value;
            level.expecting_key = false;
            break;
          }
          WriteScalar(out,
                      level.is_map ? level.key : "",
                      value,
                      event.event.data.scalar.style == YAML_PLAIN_SCALAR_STYLE);
          level.expecting_key = true;
          break;
        }
        case YAML_MAPPING_START_EVENT:
        case YAML_SEQUENCE_START_EVENT: {
          const bool is_map = event.event.type == YAML_MAPPING_START_EVENT;
          if (levels.empty()) {
            THROW_CHECK(
                is_map, "{}: the top level is a list, not keys with values (key: value)", path);
            levels.push_back({});  // the root: cv::FileStorage's own top level
            break;
          }
          Level& level = levels.back();
          THROW_CHECK(!(level.is_map && level.expecting_key),
                      "{}: line {}: a key that is itself a mapping or a list",
                      path,
                      line);
          THROW_CHECK(
              levels.size() < kMaxDepth, "{}: line {}: nested over {} deep", path, line, kMaxDepth);
          const yaml_char_t* tag =
              is_map ? event.event.data.mapping_start.tag : event.event.data.sequence_start.tag;
          out.startWriteStruct(level.is_map ? level.key : "",
                               is_map ? cv::FileNode::MAP : cv::FileNode::SEQ,
                               TypeName(tag));
          level.expecting_key = true;
          levels.push_back(Level{is_map, true, ""});
          break;
        }
        case YAML_MAPPING_END_EVENT:
        case YAML_SEQUENCE_END_EVENT:
          levels.pop_back();
          if (!levels.empty()) out.endWriteStruct();
          break;
        default:
          break;
      }
    } catch (const cv::Exception& e) {
      ThrowError("{}: line {}: key '{}' cannot be held by cv::FileStorage: {}",
                 path,
                 line,
                 levels.empty() ? "" : levels.back().key,
                 e.err);
    }
  }
  return out.releaseAndGetString();
}

}  // namespace stereotrack
