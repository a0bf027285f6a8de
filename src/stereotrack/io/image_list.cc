#include "stereotrack/io/image_list.h"

#include <filesystem>

#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {

bool HasImageListExtension(const std::string& path) {
  const std::string extension = ToLower(std::filesystem::path(path).extension().string());
  return extension == ".xml" || extension == ".yml" || extension == ".yaml";
}

std::vector<std::string> ReadImageList(const std::string& path) {
  const FileStorageReader reader(path);
  const cv::FileNode list = reader.Node("imagelist");
  THROW_CHECK(list.isSeq(),
              "{}: key 'imagelist' is missing; expected OpenCV's image list "
              "(a sequence of file names)",
              path);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> paths;
  for (const cv::FileNode& item : list) {
    THROW_CHECK(item.isString(), "{}: key 'imagelist' holds a non-string entry", path);
    const std::filesystem::path entry(static_cast<std::string>(item));
    paths.push_back(entry.is_absolute() ? entry.string() : (folder / entry).string());
  }
  THROW_CHECK(!paths.empty(), "{}: key 'imagelist' is empty", path);
  return paths;
}

}  // namespace stereotrack
