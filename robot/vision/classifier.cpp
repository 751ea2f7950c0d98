#include "robot/vision/classifier.h"

namespace legged::robot::vision {

void classify_image(const ColourTable& table, const YuvImageView& image, ColourClass* labels) {
  const size_t n = image.pixel_count();
  const uint8_t* p = image.data;
  for (size_t i = 0; i < n; ++i, p += 3) labels[i] = table.classify(p[0], p[1], p[2]);
}

void classify_image(const ColourTable& table, const YuvImageView& image, std::vector<ColourClass>* labels) {
  labels->resize(image.pixel_count());
  classify_image(table, image, labels->data());
}

}  // namespace legged::robot::vision
