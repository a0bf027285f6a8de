#include "stereotrack/markerpen/markerpen_file.h"

#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

MarkerPenModel ReadMarkerPenFile(const std::string& path) {
  const FileStorageReader reader(path);
  MarkerPenModel model;
  model.dictionary = reader.String("dictionary");
  model.marker_length_mm = reader.Real("marker_length_mm");
  const cv::Mat ids = reader.Vector("marker_ids");
  for (int k = 0; k < ids.cols; ++k) {
    const double id = ids.at<double>(0, k);
    THROW_CHECK(id == std::floor(id), "{}: marker_ids holds {}, not an integer", path, id);
    model.ids.push_back(static_cast<int>(id));
  }
  THROW_CHECK(!model.ids.empty(), "{}: marker_ids is empty", path);
  const cv::Mat corners =
      reader.Matrix("marker_corners_mm", static_cast<int>(model.ids.size()), 12);
  for (int m = 0; m < corners.rows; ++m) {
    std::array<Eigen::Vector3d, 4> marker;
    for (int c = 0; c < 4; ++c) {
      marker[c] = Eigen::Vector3d(corners.at<double>(m, 3 * c),
                                  corners.at<double>(m, 3 * c + 1),
                                  corners.at<double>(m, 3 * c + 2));
    }
    model.corners.push_back(marker);
  }
  const cv::Mat tip = reader.Matrix("tip_mm", 1, 3);
  model.tip_mm = Eigen::Vector3d(tip.at<double>(0, 0), tip.at<double>(0, 1), tip.at<double>(0, 2));
  model.Check(path);
  return model;
}

void WriteMarkerPenFile(const std::string& path,
                        const MarkerPenModel& model,
                        const std::function<void(cv::FileStorage&)>& extra) {
  model.Check(path);
  AtomicFileStorage file(path);
  cv::FileStorage& fs = file.storage();
  cv::Mat ids(1, static_cast<int>(model.ids.size()), CV_32S);
  cv::Mat corners(static_cast<int>(model.ids.size()), 12, CV_64F);
  for (size_t m = 0; m < model.ids.size(); ++m) {
    ids.at<int>(0, static_cast<int>(m)) = model.ids[m];
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 3; ++k) {
        corners.at<double>(static_cast<int>(m), 3 * c + k) = model.corners[m][c][k];
      }
    }
  }
  const cv::Mat tip =
      (cv::Mat_<double>(1, 3) << model.tip_mm.x(), model.tip_mm.y(), model.tip_mm.z());
  fs << "dictionary" << model.dictionary << "marker_length_mm" << model.marker_length_mm
     << "marker_ids" << ids << "marker_corners_mm" << corners << "tip_mm" << tip;
  if (extra) extra(fs);
  file.Commit();
}

}  // namespace stereotrack
