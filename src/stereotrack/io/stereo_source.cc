#include "stereotrack/io/stereo_source.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <map>

#include "stereotrack/io/frame_timestamps.h"
#include "stereotrack/io/image_files_source.h"
#include "stereotrack/io/image_list.h"
#include "stereotrack/io/pair_by_time.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/natural_sort.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {
namespace {

std::optional<std::map<long long, std::string>> ByNumber(const std::vector<std::string>& files) {
  std::map<long long, std::string> numbered;
  for (const std::string& file : files) {
    const std::optional<long long> number = NumberInFileName(file);
    if (!number || !numbered.emplace(*number, file).second) return std::nullopt;
  }
  return numbered;
}

}  // namespace

void Sequentially(const std::function<void()>& left, const std::function<void()>& right) {
  left();
  right();
}

bool StereoSource::Skip() {
  StereoFrame dropped;
  return Read(&dropped);
}

namespace {

// Pairs of image files, each frame numbered as its files are (the number in both names, or the
// pair's position; the left's when paired by time), timed by the timestamps.csv beside each
// side's images (both or neither) or by its number over the frame rate.
class PairedFilesSource : public StereoSource {
 public:
  PairedFilesSource(FilePairing pairing,
                    std::string description,
                    const FrameSourceOptions& options,
                    const std::optional<FrameTimestamps>& left_times = std::nullopt,
                    const std::optional<FrameTimestamps>& right_times = std::nullopt)
      : description_(std::move(description)), options_(options) {
    options_.Check();
    std::vector<Entry> entries;
    for (size_t i = 0; i < pairing.pairs.size(); ++i) {
      Entry entry;
      entry.number = pairing.numbers[i];
      entry.right_number = pairing.right_numbers.empty() ? entry.number : pairing.right_numbers[i];
      entry.left = pairing.pairs[i].first;
      entry.right = pairing.pairs[i].second;
      entries.push_back(std::move(entry));
    }
    const bool by_time = !pairing.right_numbers.empty();
    // Cameras in step number their frames alike, and a right frame alone is numbered as its
    // file; a free-running one's numbers are its own, and it has no left frame to be numbered by.
    const bool in_step = pairing.numbers == pairing.right_numbers;
    for (size_t i = 0; i < pairing.unpaired.size(); ++i) {
      const bool right_side = pairing.unpaired_sides[i] == RigSide::kRight;
      if (by_time) {
        // A frame without a time could not be paired: say why.
        std::string why;
        if (!(right_side ? right_times : left_times)->TimeOf(pairing.unpaired_numbers[i], &why)) {
          dropped_.push_back(why);
          continue;
        }
        if (right_side && !in_step) continue;
      }
      if (!options_.deliver_unpaired) continue;
      Entry entry;
      entry.number = entry.right_number = pairing.unpaired_numbers[i];
      (right_side ? entry.right : entry.left) = pairing.unpaired[i];
      entries.push_back(std::move(entry));
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.number < b.number;
    });
    // A frame is numbered as its files are, so one missing on a side, or the first frames
    // trimmed from both, moves no other frame's number or time.
    for (Entry& entry : entries) {
      if (!left_times) {
        entry.time_s = entry.number / options_.fps;
        entries_.push_back(std::move(entry));
        continue;
      }
      std::string why;
      std::optional<double> left_time, right_time;
      if (!entry.left.empty()) left_time = left_times->TimeOf(entry.number, &why);
      if (!entry.right.empty() && why.empty()) {
        right_time = right_times->TimeOf(entry.right_number, &why);
      }
      if (!why.empty()) {
        dropped_.push_back(why);
        continue;
      }
      entry.time_s = left_time ? *left_time : *right_time;
      entry.right_time_s = right_time;
      entries_.push_back(std::move(entry));
    }
    unpaired_ = std::move(pairing.unpaired);
  }

  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    if (next_ >= entries_.size()) return false;
    const Entry& entry = entries_[next_++];
    frame->index = static_cast<int>(entry.number);
    frame->time_s = entry.time_s;
    frame->right_time_s = entry.right_time_s;
    frame->left_name = entry.left.empty() ? "(no left image)" : entry.left;
    frame->right_name = entry.right.empty() ? "(no right image)" : entry.right;
    frame->left.release();
    frame->right.release();
    both(
        [&] {
          if (!entry.left.empty()) frame->left = ReadImage(entry.left, options_.grayscale);
        },
        [&] {
          if (!entry.right.empty()) frame->right = ReadImage(entry.right, options_.grayscale);
        });
    if (!entry.left.empty() && !entry.right.empty()) CheckSameSize(*frame);
    return true;
  }
  bool Skip() override {
    if (next_ >= entries_.size()) return false;
    ++next_;
    return true;
  }
  std::string Describe() const override { return description_; }
  std::optional<int> NumFrames() const override { return static_cast<int>(entries_.size()); }

 private:
  struct Entry {
    /// The frame's number (its files', the left's when paired by time), and the right file's.
    long long number = 0;
    long long right_number = 0;
    /// The files; one is empty for a frame without a partner.
    std::string left;
    std::string right;
    double time_s = 0;
    std::optional<double> right_time_s;
  };

  std::vector<Entry> entries_;
  std::string description_;
  FrameSourceOptions options_;
  size_t next_ = 0;
};

class TwoStreamsSource : public StereoSource {
 public:
  TwoStreamsSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right)
      : left_(std::move(left)), right_(std::move(right)) {}

  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    if (ended_) return false;
    Frame left;
    Frame right;
    bool has_left = false, has_right = false;
    both([&] { has_left = left_->Read(&left); }, [&] { has_right = right_->Read(&right); });
    const bool live = left_->OnLiveClock() && right_->OnLiveClock();
    if (live && has_left && has_right) PairByStamps(&left, &right, &has_left, &has_right);
    if (!has_left || !has_right) {
      ended_ = true;
      ReportDropped();
      if (has_left != has_right) {
        const std::string side = has_left ? "left" : "right";
        const std::string other = has_left ? "right" : "left";
        unpaired_.push_back(fmt::format("{} frames from {} on ({} ended first)",
                                        side,
                                        has_left ? left.index : right.index,
                                        other));
        spdlog::warn(
            "stereo source: the {} stream ended after {} frames while the {} goes on; "
            "stopping there",
            other,
            has_left ? left.index : right.index,
            side);
      }
      return false;
    }
    frame->index = left.index;
    // Two live cameras give each its own stamp, on one clock (io/live_clock.h); two videos are
    // stamped alike (index / fps), one time per pair.
    frame->time_s = left.time_s;
    frame->right_time_s.reset();
    if (left_->OnLiveClock() && right_->OnLiveClock()) frame->right_time_s = right.time_s;
    frame->left = std::move(left.image);
    frame->right = std::move(right.image);
    frame->left_name = std::move(left.name);
    frame->right_name = std::move(right.name);
    CheckSameSize(*frame);
    return true;
  }
  std::string Describe() const override { return left_->Describe() + " + " + right_->Describe(); }
  std::optional<int> NumFrames() const override {
    const std::optional<int> l = left_->NumFrames();
    const std::optional<int> r = right_->NumFrames();
    if (!l || !r) return std::nullopt;
    return std::min(*l, *r);
  }

 private:
  // Two free-running live cameras are paired by their stamps, not in step (which drifts a
  // frame apart when one runs at 30 fps and the other at 29.97): while the right camera runs
  // more than half the left's frame period ahead of the left one, a left frame is dropped and
  // the next read, and while behind, a right one; drops are counted. "Ahead" is the right stamp
  // minus the left one smoothed over about five pairs (a camera's arrival stamps jitter by
  // milliseconds under load, which alone must not drop frames), and moved with the raw
  // difference when a frame is dropped.
  void PairByStamps(Frame* left, Frame* right, bool* has_left, bool* has_right) {
    double ahead = right->time_s - left->time_s;
    ahead_s_ = ahead_s_ ? *ahead_s_ + kAheadSmoothing * (ahead - *ahead_s_) : ahead;
    while (period_s_ > 0 && *has_left && *has_right && std::abs(*ahead_s_) > 0.5 * period_s_) {
      if (*ahead_s_ > 0) {
        ++dropped_frames_[0];
        dropped_.push_back(fmt::format("left {}: no right frame within half a period", left->name));
        *has_left = left_->Read(left);
      } else {
        ++dropped_frames_[1];
        dropped_.push_back(
            fmt::format("right {}: no left frame within half a period", right->name));
        *has_right = right_->Read(right);
      }
      if (!*has_left || !*has_right) break;
      const double now = right->time_s - left->time_s;
      *ahead_s_ += now - ahead;
      ahead = now;
    }
    if (*has_left && last_left_s_) {
      const double interval = left->time_s - *last_left_s_;
      if (interval > 0) period_s_ = period_s_ > 0 ? 0.9 * period_s_ + 0.1 * interval : interval;
    }
    if (*has_left) last_left_s_ = left->time_s;
  }
  void ReportDropped() {
    if (dropped_frames_[0] + dropped_frames_[1] == 0) return;
    unpaired_.push_back(fmt::format(
        "{} left and {} right frames of the live cameras had no partner within half a frame "
        "period and were dropped",
        dropped_frames_[0],
        dropped_frames_[1]));
  }

  std::unique_ptr<FrameSource> left_;
  std::unique_ptr<FrameSource> right_;
  bool ended_ = false;
  // The left camera's frame period (a running mean of its intervals), its last stamp, and the
  // frames dropped on each side.
  double period_s_ = 0;
  std::optional<double> last_left_s_;
  // The right camera's lead over the left, smoothed (s).
  static constexpr double kAheadSmoothing = 0.2;
  std::optional<double> ahead_s_;
  std::array<long long, 2> dropped_frames_{0, 0};
};

class SideBySideSource : public StereoSource {
 public:
  explicit SideBySideSource(std::unique_ptr<FrameSource> source) : source_(std::move(source)) {}

  bool ReadPair(StereoFrame* frame, const BothSides&) override {
    Frame whole;
    if (!source_->Read(&whole)) return false;
    THROW_CHECK(whole.image.cols % 2 == 0,
                "{}: side-by-side frame {} is {} pixels wide; expected an even width",
                source_->Describe(),
                whole.index,
                whole.image.cols);
    const int half = whole.image.cols / 2;
    frame->index = whole.index;
    frame->time_s = whole.time_s;
    frame->right_time_s.reset();
    // Copies, so that each half is continuous in memory for the kernels downstream.
    frame->left = whole.image.colRange(0, half).clone();
    frame->right = whole.image.colRange(half, whole.image.cols).clone();
    frame->left_name = whole.name + " (left half)";
    frame->right_name = whole.name + " (right half)";
    return true;
  }
  std::string Describe() const override { return "side-by-side " + source_->Describe(); }
  std::optional<int> NumFrames() const override { return source_->NumFrames(); }

 private:
  std::unique_ptr<FrameSource> source_;
};

class NextRightSource : public StereoSource {
 public:
  explicit NextRightSource(std::unique_ptr<StereoSource> source) : source_(std::move(source)) {
    CopyListsFrom(*source_);
  }

  bool ReadPair(StereoFrame* frame, const BothSides& both) override {
    if (!have_) {
      if (!source_->ReadPair(&held_, both)) return false;
      have_ = true;
    }
    StereoFrame next;
    if (source_->ReadPair(&next, both)) {
      *frame = held_.WithRightOf(next);
      held_ = std::move(next);
    } else {
      *frame = std::move(held_);
      frame->right.release();
      frame->right_name = "(no right image: the right camera's next frame)";
      have_ = false;
      CopyListsFrom(*source_);
    }
    return true;
  }
  std::string Describe() const override {
    return source_->Describe() + ", each left with the next right";
  }
  std::optional<int> NumFrames() const override { return source_->NumFrames(); }

 private:
  std::unique_ptr<StereoSource> source_;
  StereoFrame held_;
  bool have_ = false;
};

}  // namespace

std::unique_ptr<StereoSource> PairWithNextRight(std::unique_ptr<StereoSource> source) {
  return std::make_unique<NextRightSource>(std::move(source));
}

void CheckSameSize(const StereoFrame& frame) {
  THROW_CHECK(frame.left.size() == frame.right.size(),
              "stereo frame {}: left {} is {}x{} but right {} is {}x{}; both sides must be of "
              "one size",
              frame.index,
              frame.left_name,
              frame.left.cols,
              frame.left.rows,
              frame.right_name,
              frame.right.cols,
              frame.right.rows);
}

FilePairing PairByNumber(const std::vector<std::string>& left,
                         const std::vector<std::string>& right) {
  FilePairing pairing;
  const auto left_numbers = ByNumber(left);
  const auto right_numbers = ByNumber(right);
  // One image a side (Middlebury's im0.png and im1.png) is a pair whatever its numbers.
  if (!left_numbers || !right_numbers || (left.size() == 1 && right.size() == 1)) {
    THROW_CHECK(left.size() == right.size(),
                "stereo images: the names carry no unique frame numbers, so left and right pair "
                "by position, but there are {} left and {} right images",
                left.size(),
                right.size());
    for (size_t i = 0; i < left.size(); ++i) {
      pairing.pairs.emplace_back(left[i], right[i]);
      pairing.numbers.push_back(static_cast<long long>(i));
    }
    return pairing;
  }
  auto unpaired = [&](const std::string& file, long long number, RigSide side) {
    pairing.unpaired.push_back(file);
    pairing.unpaired_numbers.push_back(number);
    pairing.unpaired_sides.push_back(side);
  };
  for (const auto& [number, file] : *left_numbers) {
    const auto partner = right_numbers->find(number);
    if (partner == right_numbers->end()) {
      unpaired(file, number, RigSide::kLeft);
    } else {
      pairing.pairs.emplace_back(file, partner->second);
      pairing.numbers.push_back(number);
    }
  }
  for (const auto& [number, file] : *right_numbers) {
    if (!left_numbers->count(number)) unpaired(file, number, RigSide::kRight);
  }
  return pairing;
}

std::unique_ptr<StereoSource> OpenStereoSource(const std::string& left,
                                               const std::string& right,
                                               const FrameSourceOptions& options) {
  if (right.empty()) {
    if (StartsWith(left, "sbs:")) {
      return std::make_unique<SideBySideSource>(OpenFrameSource(left.substr(4), options));
    }
    std::optional<std::vector<std::string>> files;
    if (HasImageListExtension(left)) files = ListImageFiles(left);
    THROW_CHECK(files && files->size() >= 2 && files->size() % 2 == 0,
                "{}: a stereo source needs a right source too, unless it is sbs:SRC or an image "
                "list with left and right images alternating (an even number of entries)",
                left);
    FilePairing pairing;
    for (size_t i = 0; i + 1 < files->size(); i += 2) {
      pairing.pairs.emplace_back((*files)[i], (*files)[i + 1]);
      pairing.numbers.push_back(static_cast<long long>(i / 2));
    }
    const std::string description = fmt::format("{} ({} pairs)", left, pairing.pairs.size());
    return std::make_unique<PairedFilesSource>(std::move(pairing), description, options);
  }
  THROW_CHECK(!StartsWith(left, "sbs:") && !StartsWith(right, "sbs:"),
              "sbs: is a side-by-side stereo source on its own; give it as the left source with "
              "no right source");
  std::optional<std::vector<std::string>> left_files = ListImageFiles(left);
  std::optional<std::vector<std::string>> right_files = ListImageFiles(right);
  if (left_files && right_files) {
    std::optional<FrameTimestamps> left_times = TimestampsBeside(*left_files);
    std::optional<FrameTimestamps> right_times = TimestampsBeside(*right_files);
    for (std::optional<FrameTimestamps>* times : {&left_times, &right_times}) {
      if (*times && options.steady_times) (*times)->time_s = SteadyTimes((*times)->time_s);
    }
    THROW_CHECK(left_times.has_value() == right_times.has_value(),
                "stereo images: {} has a timestamps.csv but {} has none; give both cameras' "
                "timestamps or neither",
                left_times ? left : right,
                left_times ? right : left);
    // Stamps say which frames were taken together, also of cameras that number their frames
    // each on its own (free-running); without them, the numbers do.
    FilePairing pairing =
        left_times ? PairByTime({*left_files, FrameNumbers(*left_files), left_times->time_s},
                                {*right_files, FrameNumbers(*right_files), right_times->time_s})
                   : PairByNumber(*left_files, *right_files);
    if (!pairing.unpaired.empty()) {
      spdlog::warn("stereo images: {} file(s) have no partner{} and {}: {}",
                   pairing.unpaired.size(),
                   left_times ? " within half a frame period" : "",
                   !options.deliver_unpaired ? "are skipped"
                   : left_times ? "come alone (right ones of free-running cameras are skipped)"
                                : "come with the other side missing",
                   fmt::join(pairing.unpaired, ", "));
    }
    THROW_CHECK(!pairing.pairs.empty(),
                "stereo images: no left image in {} has a right partner "
                "with the same number in {}",
                left,
                right);
    const std::string description =
        fmt::format("{} + {} ({} pairs)", left, right, pairing.pairs.size());
    auto source = std::make_unique<PairedFilesSource>(
        std::move(pairing), description, options, left_times, right_times);
    if (!source->dropped().empty()) {
      spdlog::warn("stereo images: {} frame(s) left out for their timestamps: {}",
                   source->dropped().size(),
                   fmt::join(source->dropped(), "; "));
    }
    return source;
  }
  return std::make_unique<TwoStreamsSource>(OpenFrameSource(left, options),
                                            OpenFrameSource(right, options));
}

}  // namespace stereotrack
