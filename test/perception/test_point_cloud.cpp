// The RGB-D back-projection of camera-driver images (cloudFromImages): both depth encodings,
// BGR colour, and malformed images refused with what is wrong.
#include "flyaware/perception/point_cloud.h"

#include <gtest/gtest.h>

#include <cstring>

namespace flyaware::perception {
namespace {

constexpr int kW = 4, kH = 3;
const PinholeIntrinsics kK{100.0, 100.0, 1.5, 1.0};

struct Images {
  std::vector<std::uint8_t> rgb, depth16, depth32;
  ImageView color() const { return {kW, kH, 3 * kW, "rgb8", false, rgb.data(), rgb.size()}; }
  ImageView depthMm() const {
    return {kW, kH, 2 * kW, "16UC1", false, depth16.data(), depth16.size()};
  }
  ImageView depthM() const {
    return {kW, kH, 4 * kW, "32FC1", false, depth32.data(), depth32.size()};
  }
};

// A plane 1.2 m away (one pixel without a return), red, green and blue pixels in turn.
Images plane() {
  Images im;
  for (int i = 0; i < kW * kH; ++i) {
    im.rgb.insert(im.rgb.end(),
                  {std::uint8_t(i % 3 == 0 ? 200 : 0), std::uint8_t(i % 3 == 1 ? 200 : 0),
                   std::uint8_t(i % 3 == 2 ? 200 : 0)});
    const std::uint16_t mm = i == 5 ? 0 : 1200;
    const float m = i == 5 ? 0.0f : 1.2f;
    const auto* b16 = reinterpret_cast<const std::uint8_t*>(&mm);
    const auto* b32 = reinterpret_cast<const std::uint8_t*>(&m);
    im.depth16.insert(im.depth16.end(), b16, b16 + 2);
    im.depth32.insert(im.depth32.end(), b32, b32 + 4);
  }
  return im;
}

TEST(CloudFromImagesTest, BothDepthEncodingsGiveTheSameCloud) {
  const Images im = plane();
  const Result<ColorCloud> a = cloudFromImages(im.color(), im.depthMm(), 0.001, kK);
  const Result<ColorCloud> b = cloudFromImages(im.color(), im.depthM(), 0.001, kK);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_EQ(a->size(), static_cast<std::size_t>(kW * kH));
  EXPECT_EQ(a->validCount(), static_cast<std::size_t>(kW * kH - 1));
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (i == 5) {
      EXPECT_FALSE(a->xyz[i].allFinite());
      continue;
    }
    EXPECT_NEAR(a->xyz[i].z(), 1.2f, 1e-6f);
    EXPECT_NEAR((a->xyz[i] - b->xyz[i]).norm(), 0.0f, 1e-6f);
  }
  // Pixel (u, v) = (3, 2): x = (u - cx) z / fx.
  EXPECT_NEAR(a->xyz[2 * kW + 3].x(), (3 - 1.5) * 1.2 / 100.0, 1e-6);
  EXPECT_EQ(a->rgb[0][0], 200);
}

TEST(CloudFromImagesTest, BgrIsSwappedToRgb) {
  const Images im = plane();
  ImageView bgr = im.color();
  bgr.encoding = "bgr8";
  const Result<ColorCloud> c = cloudFromImages(bgr, im.depthMm(), 0.001, kK);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->rgb[0][2], 200);  // the first pixel's 200 was its blue byte
  EXPECT_EQ(c->rgb[0][0], 0);
}

TEST(CloudFromImagesTest, MalformedImagesSayWhatIsWrong) {
  const Images im = plane();
  const auto error = [&](ImageView c, ImageView d) {
    const Result<ColorCloud> r = cloudFromImages(c, d, 0.001, kK);
    return r.ok() ? std::string() : r.error().message;
  };
  ImageView c = im.color(), d = im.depthMm();
  c.encoding = "mono8";
  EXPECT_NE(error(c, d).find("colour encoding mono8"), std::string::npos);
  c = im.color();
  c.size -= 3;
  EXPECT_NE(error(c, d).find("malformed colour"), std::string::npos);
  c = im.color();
  d.width = kW - 1;
  EXPECT_NE(error(c, d).find("sizes differ"), std::string::npos);
  d = im.depthMm();
  d.big_endian = true;
  EXPECT_NE(error(c, d).find("malformed 16UC1"), std::string::npos);
  d = im.depthMm();
  d.encoding = "32FC1";  // the size of a 16-bit image
  EXPECT_NE(error(c, d).find("malformed 32FC1"), std::string::npos);
  d.encoding = "8UC1";
  EXPECT_NE(error(c, d).find("depth encoding 8UC1"), std::string::npos);
  ImageView empty;
  empty.encoding = "rgb8";
  EXPECT_NE(error(empty, empty).find("empty"), std::string::npos);
}

}  // namespace
}  // namespace flyaware::perception
