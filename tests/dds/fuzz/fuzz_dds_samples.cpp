// libFuzzer target: the camera-sample decoders (onboard/dds/src/decode.cpp) on samples built
// from arbitrary bytes, as Cyclone would hand them over after deserialising (sequence
// lengths equal to their buffers, strings NUL-terminated). A sample the checks accept is
// then converted; ASan/UBSan flag any read outside the buffers.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "decode.hpp"

namespace {

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  template <typename T>
  T take() {
    T v{};
    if (n >= sizeof(T)) {
      std::memcpy(&v, p, sizeof(T));
      p += sizeof(T);
      n -= sizeof(T);
    }
    return v;
  }
};

char kEnc32[] = "32FC1";
char kEnc16[] = "16UC1";
char kEncRgb[] = "rgb8";
char kEncEmpty[] = "";
char* const kEncodings[] = {kEnc32, kEnc16, kEncRgb, kEncEmpty};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace snbv::dds::detail;
  Reader r{data, size};
  DecodeLimits limits{r.take<std::uint8_t>() % 128u + 1u, r.take<std::uint8_t>() % 128u + 1u,
                      (r.take<std::uint8_t>() & 1) != 0};
  const std::uint8_t kind = r.take<std::uint8_t>() % 3u;
  if (kind == 0) {
    sensor_msgs_msg_dds__CameraInfo_ ci{};
    ci.width = r.take<std::uint16_t>();
    ci.height = r.take<std::uint16_t>();
    for (double& k : ci.k) k = r.take<double>();
    snbv::PinholeIntrinsics out{};
    (void)checkCameraInfo(ci, limits, out);
    return 0;
  }
  if (kind == 1) {
    sensor_msgs_msg_dds__Image_ im{};
    im.width = r.take<std::uint16_t>();
    im.height = r.take<std::uint16_t>();
    im.step = r.take<std::uint32_t>();
    im.is_bigendian = r.take<std::uint8_t>() % 2u;
    im.encoding = kEncodings[r.take<std::uint8_t>() % 4u];
    const bool have_info = (r.take<std::uint8_t>() & 1) != 0;
    snbv::PinholeIntrinsics info{static_cast<int>(im.width), static_cast<int>(im.height), 1.0, 1.0, 0.0, 0.0};
    std::vector<std::uint8_t> bytes(r.p, r.p + r.n);
    im.data._buffer = bytes.empty() ? nullptr : bytes.data();
    im.data._length = im.data._maximum = static_cast<std::uint32_t>(bytes.size());
    if (checkDepth(im, limits, have_info ? &info : nullptr).ok()) {
      std::vector<float> out(static_cast<std::size_t>(im.width) * im.height);
      convertDepth(im, out.data());
    }
    return 0;
  }
  snbv_msgs_msg_dds__InstanceMasks_ m{};
  m.width = r.take<std::uint16_t>();
  m.height = r.take<std::uint16_t>();
  m.fx = r.take<double>();
  m.fy = r.take<double>();
  m.cx = r.take<double>();
  m.cy = r.take<double>();
  m.rgb_in_depth.orientation.w = r.take<double>();
  std::vector<snbv_msgs_msg_dds__Detection_> det(r.take<std::uint8_t>() % 80u);
  for (auto& d : det) {
    d.class_id = r.take<std::uint8_t>();
    d.score = r.take<float>();
  }
  std::vector<std::uint8_t> px(r.p, r.p + r.n);
  m.detections._buffer = det.empty() ? nullptr : det.data();
  m.detections._length = m.detections._maximum = static_cast<std::uint32_t>(det.size());
  m.mask_index._buffer = px.empty() ? nullptr : px.data();
  m.mask_index._length = m.mask_index._maximum = static_cast<std::uint32_t>(px.size());
  (void)checkMasks(m, limits);
  return 0;
}
