#include "stereotrack/io/frame_source.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>

#include "stereotrack/io/capture_source.h"
#include "stereotrack/io/image_files_source.h"
#include "stereotrack/io/image_list.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/natural_sort.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

std::string LowerExtension(const std::string& path) {
  return ToLower(fs::path(path).extension().string());
}

bool IsGlob(const std::string& spec) { return spec.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> FolderImages(const std::string& folder) {
  std::vector<std::string> paths;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && HasImageExtension(entry.path().string())) {
      paths.push_back(entry.path().string());
    }
  }
  NaturalSort(&paths);
  THROW_CHECK(!paths.empty(), "{}: the folder holds no images (png, jpg, bmp, tif, ...)", folder);
  return paths;
}

std::vector<std::string> GlobImages(const std::string& pattern) {
  glob_t result{};
  const int status = glob(pattern.c_str(), 0, nullptr, &result);
  std::vector<std::string> paths;
  for (size_t i = 0; status == 0 && i < result.gl_pathc; ++i) {
    if (fs::is_regular_file(result.gl_pathv[i])) paths.emplace_back(result.gl_pathv[i]);
  }
  globfree(&result);
  THROW_CHECK(!paths.empty(), "{}: no files match the pattern", pattern);
  NaturalSort(&paths);
  return paths;
}

bool IsVideoFile(const std::string& path) {
  static const char* kExtensions[] = {
      ".mp4", ".avi", ".mkv", ".mov", ".webm", ".m4v", ".mpg", ".mpeg", ".mjpeg", ".ogv"};
  const std::string extension = LowerExtension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) {
    return extension == e;
  });
}

}  // namespace

void FrameSourceOptions::Check() const {
  THROW_CHECK(fps > 0, "frame source: fps must be positive, got {}", fps);
}

bool HasImageExtension(const std::string& path) {
  static const char* kExtensions[] = {".png",
                                      ".jpg",
                                      ".jpeg",
                                      ".bmp",
                                      ".tif",
                                      ".tiff",
                                      ".pgm",
                                      ".ppm",
                                      ".pbm",
                                      ".webp",
                                      ".jp2",
                                      ".exr"};
  const std::string extension = LowerExtension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) {
    return extension == e;
  });
}

std::optional<std::vector<std::string>> ListImageFiles(const std::string& spec) {
  if (StartsWith(spec, "v4l2:") || StartsWith(spec, "gst:") || StartsWith(spec, "sbs:")) {
    return std::nullopt;
  }
  if (IsGlob(spec) && !fs::exists(spec)) return GlobImages(spec);
  THROW_CHECK(fs::exists(spec), "{}: no such file or folder", spec);
  if (fs::is_directory(spec)) return FolderImages(spec);
  if (HasImageListExtension(spec)) return ReadImageList(spec);
  if (IsVideoFile(spec)) return std::nullopt;
  if (HasImageExtension(spec)) return std::vector<std::string>{spec};
  ThrowError("{}: not a folder, image, video or image list (unknown extension '{}')",
             spec,
             fs::path(spec).extension().string());
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& spec,
                                             const FrameSourceOptions& options) {
  THROW_CHECK(!spec.empty(), "frame source: empty source string");
  THROW_CHECK(!StartsWith(spec, "sbs:"),
              "{}: a side-by-side source is a stereo source; give it as the left source alone",
              spec);
  if (StartsWith(spec, "v4l2:"))
    return std::make_unique<CaptureSource>(ParseV4l2Spec(spec), options);
  if (StartsWith(spec, "gst:")) {
    CaptureSpec capture;
    capture.kind = CaptureSpec::Kind::kGstreamer;
    capture.target = spec.substr(4);
    if (capture.target.find("appsink") == std::string::npos) {
      capture.target += " ! videoconvert ! video/x-raw,format=BGR ! appsink";
    }
    return std::make_unique<CaptureSource>(capture, options);
  }
  std::optional<std::vector<std::string>> files = ListImageFiles(spec);
  if (files) {
    const std::string description = fmt::format("{} ({} images)", spec, files->size());
    return std::make_unique<ImageFilesSource>(std::move(*files), description, options);
  }
  CaptureSpec capture;
  capture.target = spec;
  return std::make_unique<CaptureSource>(capture, options);
}

}  // namespace stereotrack
