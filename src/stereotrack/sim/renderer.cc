#include "stereotrack/sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {

void RenderOptions::Check() const {
  THROW_CHECK(supersampling >= 1 && supersampling <= 8,
              "render: supersampling must be 1..8, got {}",
              supersampling);
  THROW_CHECK(exposure_s >= 0, "render: exposure must be >= 0 s, got {}", exposure_s);
  THROW_CHECK(motion_samples >= 1 && motion_samples <= 32,
              "render: motion samples must be 1..32, got {}",
              motion_samples);
  THROW_CHECK(gain_dn > 0, "render: gain must be positive, got {}", gain_dn);
  THROW_CHECK(read_noise_dn >= 0 && read_noise_dn <= 10,
              "render: read noise must be 0..10 DN, got {}",
              read_noise_dn);
  THROW_CHECK(
      shot_noise >= 0 && shot_noise <= 1, "render: shot noise must be 0..1, got {}", shot_noise);
  THROW_CHECK(
      vignetting >= 0 && vignetting < 1, "render: vignetting must be 0..1, got {}", vignetting);
  THROW_CHECK(defocus_sigma_px >= 0 && defocus_sigma_px <= 20,
              "render: defocus sigma must be 0..20 px, got {}",
              defocus_sigma_px);
  THROW_CHECK(jpeg_quality >= 0 && jpeg_quality <= 100,
              "render: JPEG quality must be 0..100, got {}",
              jpeg_quality);
}

Renderer::Renderer(const Camera& camera, const RenderOptions& options)
    : camera_(camera), options_(options) {
  options_.Check();
  const int s = options_.supersampling;
  const int width = camera_.width();
  const int height = camera_.height();
  rays_.resize(static_cast<size_t>(width) * height * s * s * 3);
  centre_rays_.resize(static_cast<size_t>(width) * height * 3);
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      for (int x = 0; x < width; ++x) {
        for (int k = 0; k < s * s; ++k) {
          const Eigen::Vector3d ray = camera_.Unproject(SamplePosition(x, y, k));
          float* out = &rays_[((static_cast<size_t>(y) * width + x) * s * s + k) * 3];
          out[0] = static_cast<float>(ray.x());
          out[1] = static_cast<float>(ray.y());
          out[2] = static_cast<float>(ray.z());
        }
        const Eigen::Vector3d centre = camera_.Unproject(Eigen::Vector2d(x, y));
        float* out = &centre_rays_[(static_cast<size_t>(y) * width + x) * 3];
        out[0] = static_cast<float>(centre.x());
        out[1] = static_cast<float>(centre.y());
        out[2] = static_cast<float>(centre.z());
      }
    }
  });
  // Vignetting: 1 at the principal point, 1 - v at the farthest image corner.
  vignetting_.create(height, width, CV_32FC1);
  const double corner = std::max({std::hypot(camera_.cx(), camera_.cy()),
                                  std::hypot(width - 1 - camera_.cx(), camera_.cy()),
                                  std::hypot(camera_.cx(), height - 1 - camera_.cy()),
                                  std::hypot(width - 1 - camera_.cx(), height - 1 - camera_.cy())});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double r = std::hypot(x - camera_.cx(), y - camera_.cy()) / corner;
      vignetting_.at<float>(y, x) = static_cast<float>(1.0 - options_.vignetting * r * r);
    }
  }
  cv::merge(std::vector<cv::Mat>{vignetting_, vignetting_, vignetting_}, vignetting_);
}

Eigen::Vector2d Renderer::SamplePosition(int x, int y, int sample) const {
  const int s = options_.supersampling;
  return {x + ((sample % s) + 0.5) / s - 0.5, y + ((sample / s) + 0.5) / s - 0.5};
}

Eigen::Vector3d Renderer::SampleRay(int x, int y, int sample) const {
  const int s = options_.supersampling;
  const float* r = &rays_[((static_cast<size_t>(y) * camera_.width() + x) * s * s + sample) * 3];
  return Eigen::Vector3d(r[0], r[1], r[2]).normalized();
}

Colour Renderer::Supersample(const Scene& scene,
                             const Rigid3d& world_from_camera,
                             const Eigen::Matrix3d& rotation,
                             int x,
                             int y) const {
  const int samples = options_.supersampling * options_.supersampling;
  const float* ray = &rays_[(static_cast<size_t>(y) * camera_.width() + x) * samples * 3];
  Colour sum = Colour::Zero();
  for (int k = 0; k < samples; ++k, ray += 3) {
    const Eigen::Vector3d direction(ray[0], ray[1], ray[2]);
    sum += scene.Trace({world_from_camera.translation, rotation * direction});
  }
  return sum / static_cast<float>(samples);
}

cv::Mat Renderer::RenderRadiance(const Scene& scene, const Rigid3d& world_from_camera) const {
  const int width = camera_.width();
  const int height = camera_.height();
  const Eigen::Matrix3d rotation = world_from_camera.rotation.toRotationMatrix();
  cv::Mat radiance(height, width, CV_32FC3);
  if (!options_.adaptive || options_.supersampling == 1) {
    cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
      for (int y = rows.start; y < rows.end; ++y) {
        cv::Vec3f* out = radiance.ptr<cv::Vec3f>(y);
        for (int x = 0; x < width; ++x) {
          const Colour c = Supersample(scene, world_from_camera, rotation, x, y);
          out[x] = cv::Vec3f(c.x(), c.y(), c.z());
        }
      }
    });
    return radiance;
  }
  // Pass 1: one sample at each pixel centre, with the object it hit.
  cv::Mat centre(height, width, CV_32FC3);
  cv::Mat object(height, width, CV_32SC1);
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      cv::Vec3f* out = centre.ptr<cv::Vec3f>(y);
      int* id = object.ptr<int>(y);
      const float* ray = &centre_rays_[static_cast<size_t>(y) * width * 3];
      for (int x = 0; x < width; ++x, ray += 3) {
        const Eigen::Vector3d direction(ray[0], ray[1], ray[2]);
        const Colour c = scene.Trace({world_from_camera.translation, rotation * direction}, &id[x]);
        out[x] = cv::Vec3f(c.x(), c.y(), c.z());
      }
    }
  });
  // Pass 2: all samples where a 3x3 neighbour hit another object or differs in radiance:
  // the spread (max - min) over the neighbourhood, by morphology on whole images.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::Mat high;
  cv::Mat low;
  cv::dilate(centre, high, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::erode(centre, low, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::Mat spread = cv::Mat(high - low).reshape(1, height * width);
  cv::reduce(spread, spread, 1, cv::REDUCE_MAX);
  cv::Mat edge = spread.reshape(1, height) > options_.adaptive_contrast;
  cv::Mat ids;
  object.convertTo(ids, CV_32F);
  cv::dilate(ids, high, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::erode(ids, low, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
  edge |= high != low;
  centre.copyTo(radiance);
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const uchar* is_edge = edge.ptr<uchar>(y);
      cv::Vec3f* out = radiance.ptr<cv::Vec3f>(y);
      for (int x = 0; x < width; ++x) {
        if (!is_edge[x]) continue;
        const Colour c = Supersample(scene, world_from_camera, rotation, x, y);
        out[x] = cv::Vec3f(c.x(), c.y(), c.z());
      }
    }
  });
  return radiance;
}

cv::Mat Renderer::Render(const SceneAt& scene_at,
                         double time_s,
                         const Rigid3d& world_from_camera,
                         uint64_t noise_seed) const {
  cv::Mat radiance;
  const int steps = options_.exposure_s > 0 ? options_.motion_samples : 1;
  for (int i = 0; i < steps; ++i) {
    const double t = time_s + options_.exposure_s * ((i + 0.5) / steps - 0.5);
    const cv::Mat instant = RenderRadiance(scene_at(steps == 1 ? time_s : t), world_from_camera);
    if (radiance.empty()) {
      radiance = instant;
    } else {
      radiance += instant;
    }
  }
  if (steps > 1) radiance /= static_cast<double>(steps);
  return ApplySensor(radiance, noise_seed);
}

cv::Mat Renderer::ApplySensor(const cv::Mat& radiance, uint64_t noise_seed) const {
  // One fused pass per row: exposure (gain, vignetting), noise, rounding to 8 bits. Each row
  // draws from its own stream of (seed, row), so the bytes do not depend on the thread count.
  cv::Mat blurred;
  if (options_.defocus_sigma_px > 0) {
    cv::multiply(radiance, vignetting_, blurred, options_.gain_dn);
    cv::GaussianBlur(blurred, blurred, cv::Size(), options_.defocus_sigma_px);
  }
  const bool noisy = options_.read_noise_dn > 0 || options_.shot_noise > 0;
  const float read_variance = static_cast<float>(options_.read_noise_dn * options_.read_noise_dn);
  const float shot = static_cast<float>(options_.shot_noise);
  const float gain = static_cast<float>(options_.gain_dn);
  const int values = radiance.cols * 3;
  cv::Mat image(radiance.size(), CV_8UC3);
  cv::parallel_for_(cv::Range(0, radiance.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const float* in = blurred.empty() ? radiance.ptr<float>(y) : blurred.ptr<float>(y);
      const float* vignetting = vignetting_.ptr<float>(y);
      uchar* out = image.ptr<uchar>(y);
      uint64_t state = Random::Mix(noise_seed, static_cast<uint64_t>(y));
      for (int i = 0; i < values; ++i) {
        float signal = blurred.empty() ? in[i] * vignetting[i] * gain : in[i];
        if (noisy) {
          // Standard normal approximated by the sum of four uniforms (Irwin–Hall, scaled to
          // unit variance; tails end at 3.5 sigma): a tenth of the cost of Box–Muller.
          state += 0x9e3779b97f4a7c15ULL;
          uint64_t z = state;
          z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
          z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
          z ^= z >> 31;
          const float sum = static_cast<float>((z & 0xffff) + ((z >> 16) & 0xffff) +
                                               ((z >> 32) & 0xffff) + (z >> 48));
          const float gaussian = (sum / 65535.0f - 2.0f) * 1.7320508f;
          signal += std::sqrt(read_variance + shot * std::max(signal, 0.0f)) * gaussian;
        }
        out[i] = cv::saturate_cast<uchar>(signal);
      }
    }
  });
  if (options_.jpeg_quality > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return image;
}

}  // namespace stereotrack::sim
