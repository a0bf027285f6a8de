#include "stereotrack/io/fault_injection.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <thread>
#include <utility>

#include "stereotrack/io/csv.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr std::array<std::pair<FrameFault, const char*>, 6> kFaultNames = {{
    {FrameFault::kCorrupt, "corrupt"},
    {FrameFault::kTruncate, "truncate"},
    {FrameFault::kGarble, "garble"},
    {FrameFault::kWrongSize, "wrong_size"},
    {FrameFault::kMissing, "missing"},
    {FrameFault::kStall, "stall"},
}};

// The offset of the first marker `code` (0xFF code) at or after `from`, or bytes.size().
size_t FindMarker(const std::vector<uchar>& bytes, uchar code, size_t from) {
  for (size_t k = from; k + 1 < bytes.size(); ++k) {
    if (bytes[k] == 0xFF && bytes[k + 1] == code) return k;
  }
  return bytes.size();
}

// `image` as a camera's JPEG with `fault` done to its bytes, decoded as a camera's frame is.
cv::Mat DamagedJpeg(const cv::Mat& image,
                    FrameFault fault,
                    long long position,
                    const std::string& what) {
  std::vector<uchar> bytes;
  cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
  std::mt19937 random(static_cast<unsigned>(position));
  if (fault == FrameFault::kCorrupt) {
    // The frame header (SOF0) and what follows up to the image data, zeroed.
    const size_t header = FindMarker(bytes, 0xC0, 2);
    const size_t data = FindMarker(bytes, 0xDA, header);
    std::fill(
        bytes.begin() + static_cast<long>(header), bytes.begin() + static_cast<long>(data), 0);
  } else if (fault == FrameFault::kTruncate) {
    bytes.resize(bytes.size() / 3);
  } else {
    // 32 bytes of the image data (after the scan's header), never a marker's 0xFF.
    const size_t data = FindMarker(bytes, 0xDA, 2) + 64;
    if (data + 2 < bytes.size()) {
      std::uniform_int_distribution<size_t> where(data, bytes.size() - 3);
      std::uniform_int_distribution<int> value(0, 0xFE);
      for (int k = 0; k < 32; ++k) bytes[where(random)] = static_cast<uchar>(value(random));
    }
  }
  return DecodeCameraJpeg(bytes, what);
}

class FaultInjectingSource : public StereoSource {
 public:
  FaultInjectingSource(std::unique_ptr<StereoSource> source, std::vector<PlannedFault> plan)
      : source_(std::move(source)), plan_(std::move(plan)) {
    std::stable_sort(plan_.begin(), plan_.end(), [](const auto& a, const auto& b) {
      return a.position < b.position;
    });
  }

  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    const bool read = source_->ReadPair(frame, both);
    CopyListsFrom(*source_);
    if (!read) return false;
    const long long position = position_++;
    while (next_ < plan_.size() && plan_[next_].position < position) ++next_;  // skipped
    while (next_ < plan_.size() && plan_[next_].position == position) Apply(plan_[next_++], frame);
    return true;
  }
  bool Skip() override {
    if (!source_->Skip()) return false;
    ++position_;
    return true;
  }
  std::string Describe() const override {
    return fmt::format("{}, with {} faults put in", source_->Describe(), plan_.size());
  }
  std::optional<int> NumFrames() const override { return source_->NumFrames(); }

 private:
  static void Apply(const PlannedFault& planned, StereoFrame* frame) {
    const bool left = planned.side == RigSide::kLeft;
    cv::Mat& image = left ? frame->left : frame->right;
    const std::string what = fmt::format(
        "frame {} {} ({})", frame->index, left ? "left" : "right", FaultName(planned.fault));
    spdlog::info("fault put in: {}", what);
    switch (planned.fault) {
      case FrameFault::kCorrupt:
      case FrameFault::kTruncate:
      case FrameFault::kGarble:
        if (!image.empty()) image = DamagedJpeg(image, planned.fault, planned.position, what);
        break;
      case FrameFault::kWrongSize:
        if (!image.empty()) cv::resize(image, image, cv::Size(), 0.75, 0.75, cv::INTER_AREA);
        break;
      case FrameFault::kMissing:
        image.release();
        break;
      case FrameFault::kStall:
        std::this_thread::sleep_for(std::chrono::duration<double>(planned.seconds));
        break;
    }
  }

  std::unique_ptr<StereoSource> source_;
  std::vector<PlannedFault> plan_;
  size_t next_ = 0;
  long long position_ = 0;
};

}  // namespace

std::string FaultName(FrameFault fault) {
  for (const auto& [value, name] : kFaultNames) {
    if (value == fault) return name;
  }
  return "?";
}

std::vector<PlannedFault> ReadFaultPlan(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  table.Require({"position", "fault", "side", "seconds"});
  std::vector<PlannedFault> plan;
  for (int row = 0; row < table.NumRows(); ++row) {
    const std::string where = fmt::format("{} line {}", path, row + 2);
    PlannedFault planned;
    planned.position = table.Integer(row, "position");
    THROW_CHECK(
        planned.position >= 0, "{}: position {}: expected 0 or more", where, planned.position);
    const std::string& fault = table.Text(row, "fault");
    const auto named = std::find_if(kFaultNames.begin(), kFaultNames.end(), [&](const auto& entry) {
      return fault == entry.second;
    });
    THROW_CHECK(named != kFaultNames.end(),
                "{}: fault '{}': expected corrupt, truncate, garble, wrong_size, missing or stall",
                where,
                fault);
    planned.fault = named->first;
    const std::string& side = table.Text(row, "side");
    THROW_CHECK(
        side == "left" || side == "right", "{}: side '{}': expected left or right", where, side);
    planned.side = side == "left" ? RigSide::kLeft : RigSide::kRight;
    planned.seconds = table.Number(row, "seconds");
    THROW_CHECK(planned.seconds >= 0 && planned.seconds <= 60,
                "{}: seconds {}: expected 0 to 60",
                where,
                planned.seconds);
    plan.push_back(planned);
  }
  return plan;
}

std::unique_ptr<StereoSource> InjectFaults(std::unique_ptr<StereoSource> source,
                                           std::vector<PlannedFault> plan) {
  return std::make_unique<FaultInjectingSource>(std::move(source), std::move(plan));
}

cv::Mat DecodeCameraJpeg(const std::vector<uchar>& bytes, const std::string& what) {
  const size_t n = bytes.size();
  THROW_CHECK(
      n >= 4 && bytes[0] == 0xFF && bytes[1] == 0xD8, "{}: not a JPEG image ({} bytes)", what, n);
  THROW_CHECK(bytes[n - 2] == 0xFF && bytes[n - 1] == 0xD9,
              "{}: the JPEG image is cut short (no end-of-image marker, {} bytes)",
              what,
              n);
  cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  THROW_CHECK(!image.empty(), "{}: the JPEG image cannot be decoded ({} bytes)", what, n);
  return image;
}

}  // namespace stereotrack
