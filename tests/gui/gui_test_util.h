#pragma once
// Helpers shared by the GUI tests.
#include <QImage>

namespace sb::test {

// Variance of the grey levels: a blank (one-colour) picture has none.
inline double grayVariance(const QImage& img) {
  double sum = 0, sum2 = 0;
  const int n = img.width() * img.height();
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const double g = qGray(img.pixel(x, y));
      sum += g;
      sum2 += g * g;
    }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

} // namespace sb::test
