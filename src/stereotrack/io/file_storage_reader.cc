#include "stereotrack/io/file_storage_reader.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "stereotrack/io/well_formed_xml.h"
#include "stereotrack/io/yaml_to_file_storage.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

FileStorageReader::FileStorageReader(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  THROW_CHECK(fs::exists(path), "{}: no such file", path);
  THROW_CHECK(fs::is_regular_file(path), "{}: not a file", path);
  std::ifstream file(path, std::ios::binary);
  THROW_CHECK(file.good(), "{}: cannot be read", path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  std::string text = buffer.str();
  THROW_CHECK(
      !text.empty(), "{}: the file is empty; expected OpenCV FileStorage YAML, XML or JSON", path);
  // cv::FileStorage reads text only up to a NUL byte, and its parsers are not safe on all
  // malformed input (fuzz/): XML is checked by expat first, YAML and JSON are parsed by libyaml
  // and written again by cv::FileStorage itself (yaml_to_file_storage.h).
  const size_t nul = text.find('\0');
  THROW_CHECK(nul == std::string::npos,
              "{}: byte {} is NUL; expected a text file (YAML, XML or JSON)",
              path,
              nul);
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool is_xml = first != std::string::npos && text.compare(first, 5, "<?xml") == 0;
  if (is_xml) {
    CheckWellFormedXml(text, path);
  } else {
    text = ToFileStorageYaml(text, path);
  }
  try {
    storage_.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    // OpenCV 4.6's parsers put "(LINE): what was wrong" where the function name goes.
    const std::smatch where = [&] {
      std::smatch m;
      std::regex_search(e.func, m, std::regex(R"(^\((\d+)\): (.+)$)"));
      return m;
    }();
    if (!where.empty() && is_xml) {
      ThrowError("{}: line {}: {} (not valid XML; it may be truncated)",
                 path,
                 std::max(1, std::stoi(where[1])),
                 where[2].str());
    }
    ThrowError("{}: not valid OpenCV FileStorage {}: {}", path, is_xml ? "XML" : "YAML", e.err);
  }
  THROW_CHECK(storage_.isOpened(), "{}: not valid OpenCV FileStorage YAML, XML or JSON", path);
  // cv::FileStorage looks keys up in the top level with an assertion that it is a mapping.
  const cv::FileNode root = storage_.root();
  THROW_CHECK(root.isMap() || root.isNone(),
              "{}: the top level is a {}, not keys with values (key: value)",
              path,
              root.isSeq() ? "list" : "single value");
}

bool FileStorageReader::Has(const std::string& key) const {
  return !storage_[key].empty() && !storage_[key].isNone();
}

void FileStorageReader::Fail(const std::string& key, const std::string& problem) const {
  ThrowError("{}: key '{}' {}", path_, key, problem);
}

cv::Mat FileStorageReader::AnyMatrix(const std::string& key, const std::string& expected) const {
  const cv::FileNode node = storage_[key];
  if (node.empty() || node.isNone()) Fail(key, "is missing; expected " + expected);
  cv::Mat matrix;
  try {
    if (node.isMap() && !node["dt"].empty()) {
      // cv::FileStorage allocates rows x cols before it reads the data (fuzz/: 2^32 x 4).
      const int rows = static_cast<int>(node["rows"]);
      const int cols = static_cast<int>(node["cols"]);
      if (rows <= 0 || cols <= 0 || !node["data"].isSeq() ||
          static_cast<size_t>(rows) * static_cast<size_t>(cols) > node["data"].size()) {
        Fail(key, "has rows/cols that do not match its data; expected " + expected);
      }
      node >> matrix;                                   // !!opencv-matrix
    } else if (node.isMap() && node["data"].isSeq()) {  // ROS: {rows, cols, data}
      const int rows = static_cast<int>(node["rows"]);
      const int cols = static_cast<int>(node["cols"]);
      std::vector<double> data;
      node["data"] >> data;
      if (rows <= 0 || cols <= 0 ||
          data.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols)) {
        Fail(key, "has rows/cols that do not match its data; expected " + expected);
      }
      matrix = cv::Mat(data, true).reshape(1, rows);
    } else if (node.isSeq()) {
      std::vector<double> data;
      node >> data;
      matrix = cv::Mat(data, true).reshape(1, 1);
    } else if (node.isReal() || node.isInt()) {
      matrix = cv::Mat(1, 1, CV_64F, cv::Scalar(static_cast<double>(node)));
    }
  } catch (const cv::Exception& e) {
    Fail(key, "cannot be read as a matrix (" + e.err + "); expected " + expected);
  }
  if (matrix.empty()) Fail(key, "is not a matrix; expected " + expected);
  matrix.convertTo(matrix, CV_64F);
  if (!cv::checkRange(matrix)) Fail(key, "has values that are not finite numbers");
  return matrix;
}

cv::Mat FileStorageReader::Matrix(const std::string& key, int rows, int cols) const {
  const std::string expected = std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  cv::Mat matrix = AnyMatrix(key, "a " + expected);
  if (matrix.rows * matrix.cols == rows * cols && (matrix.rows == 1 || matrix.cols == 1) &&
      (rows == 1 || cols == 1)) {
    return matrix.reshape(1, rows);  // vectors may be stored as rows or columns
  }
  if (matrix.rows == 1 && matrix.cols == rows * cols) return matrix.reshape(1, rows);
  if (matrix.rows != rows || matrix.cols != cols) {
    Fail(key,
         "is a " + std::to_string(matrix.rows) + "x" + std::to_string(matrix.cols) +
             " matrix; expected a " + expected);
  }
  return matrix;
}

cv::Mat FileStorageReader::Vector(const std::string& key) const {
  cv::Mat matrix = AnyMatrix(key, "a vector");
  if (matrix.rows != 1 && matrix.cols != 1) {
    Fail(key,
         "is a " + std::to_string(matrix.rows) + "x" + std::to_string(matrix.cols) +
             " matrix; expected a vector");
  }
  return matrix.reshape(1, 1);
}

int FileStorageReader::Int(const std::string& key) const {
  const cv::FileNode node = storage_[key];
  if (node.empty() || node.isNone()) Fail(key, "is missing; expected an integer");
  if (!node.isInt()) Fail(key, "is not an integer");
  return static_cast<int>(node);
}

double FileStorageReader::Real(const std::string& key) const {
  const cv::FileNode node = storage_[key];
  if (node.empty() || node.isNone()) Fail(key, "is missing; expected a number");
  if (!node.isInt() && !node.isReal()) Fail(key, "is not a number");
  return static_cast<double>(node);
}

std::string FileStorageReader::String(const std::string& key) const {
  const cv::FileNode node = storage_[key];
  if (node.empty() || node.isNone()) Fail(key, "is missing; expected a string");
  if (!node.isString()) Fail(key, "is not a string");
  return static_cast<std::string>(node);
}

Camera ReadCameraKeys(const FileStorageReader& reader,
                      const std::string& matrix_key,
                      const std::string& distortion_key,
                      cv::Size size) {
  const cv::Mat k = reader.Matrix(matrix_key, 3, 3);
  const cv::Mat d = reader.Vector(distortion_key);
  try {
    return Camera::FromOpenCv(cv::Matx33d(k), d, size);
  } catch (const Error& e) {
    ThrowError("{}: keys '{}'/'{}': {}", reader.path(), matrix_key, distortion_key, e.what());
  }
}

}  // namespace stereotrack
