#pragma once
// Helpers shared by the GUI tests.
#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <QtTest>
#include <Eigen/Core>

#include <opencv2/imgcodecs.hpp>

#include "algorithms/sfs/shape_from_shading.h"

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

// One mouse event of `type` at `pos` (widget coordinates) with the left button.
inline void send(QWidget* w, QEvent::Type type, const QPointF& pos, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

// A mouse drag in widget coordinates, as a user draws a stroke (QTest keeps the
// pressed button in the move events).
inline void drag(QWidget* w, const QPointF& from, const QPointF& to, int steps = 12) {
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, from.toPoint());
  for (int i = 1; i <= steps; ++i) QTest::mouseMove(w, (from + (to - from) * (double(i) / steps)).toPoint(), 5);
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, to.toPoint());
}

// A Lambertian sphere of `radius` px in a `size` px photo lit from `light`: the
// object's pixels stay above 0, the photo's default mask.
inline bool writeShadedSphere(const QString& path, int size, double radius, const Eigen::Vector3d& light) {
  cv::Mat z, m, img8;
  sb::sphereHeight(size, radius, z, m);
  cv::Mat shaded = sb::renderShading(z, sb::Reflectance::fromLight(light));
  shaded.setTo(0, m == 0);
  shaded.convertTo(img8, CV_8U, 255.0);
  img8.setTo(1, (img8 == 0) & (m != 0));
  return cv::imwrite(path.toStdString(), img8);
}

} // namespace sb::test
