// The only translation unit of sim_hil that includes OpenCV.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "snbv/sim_hil/images.hpp"

namespace snbv::sim {

Status writePng(const std::string& path, const RgbImage& image) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.rgb.size() !=
          3u * static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px)) {
    return {StatusCode::kInvalidArgument, "image size does not match its buffer"};
  }
  try {
    cv::Mat bgr(image.height_px, image.width_px, CV_8UC3);
    for (int r = 0; r < image.height_px; ++r) {
      auto* row = bgr.ptr<std::uint8_t>(r);
      const std::uint8_t* src =
          image.rgb.data() + 3u * static_cast<std::size_t>(r) * static_cast<std::size_t>(image.width_px);
      for (int c = 0; c < image.width_px; ++c) {
        const auto k = static_cast<std::size_t>(3 * c);
        row[k] = src[k + 2];
        row[k + 1] = src[k + 1];
        row[k + 2] = src[k];
      }
    }
    if (!cv::imwrite(path, bgr)) return {StatusCode::kIoError, "cannot write the PNG file"};
  } catch (const cv::Exception&) {
    return {StatusCode::kIoError, "OpenCV failed to encode the PNG file"};
  }
  return Status::ok();
}

}  // namespace snbv::sim
