#pragma once
// Shape from shading (thesis 4.3.2.1; ALGORITHMS.md chapter 4 items 5-6), one
// convention for all code: the height z(x, y) lives on the pixel grid, x along
// columns, y along rows (down), z towards the viewer, 1 px spacing and z in
// pixels; p = -dz/dx, q = -dz/dy; the normal n ~ (p, q, 1); the light
// s ~ (p0, q0, 1). Images are intensities in [0, 1] (cv::Mat CV_64F), masks
// CV_8U (non-zero: inside the object).
#include <opencv2/core.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/sfs/height_from_shading.h"

namespace sb {

// Hybrid reflectance (Yang & Han 2007, eq 4.6): R = (1 - w) R_d + w R_s, with
// the Lambertian R_d = (p p0 + q q0 + 1) / (|(p, q, 1)| |(p0, q0, 1)|) and the
// specular R_s = R_h^K, R_h the same cosine with the half vector (p_h, q_h, 1)
// between the light and the viewer (0, 0, 1); both clamped at 0.
struct Reflectance {
  double p0 = 0, q0 = 0; // the light
  double w = 0;          // specular share, [0, 1]
  double K = 20;         // specular exponent
  double ph = 0, qh = 0; // the half vector (set by the constructors)

  Reflectance() = default;
  Reflectance(double p0, double q0, double w = 0, double K = 20);
  // From a light direction (x along columns, y down the rows, z towards the viewer; z > 0).
  static Reflectance fromLight(const Eigen::Vector3d& direction, double w = 0, double K = 20);
  Eigen::Vector3d lightDirection() const; // unit

  double operator()(double p, double q) const;
  // The value and its analytic partial derivatives.
  double eval(double p, double q, double& dRdp, double& dRdq) const;
};

// The image of a height map under the reflectance (central differences for p, q;
// pixels on the border or next to the mask's edge use one-sided differences).
cv::Mat renderShading(const cv::Mat& height, const Reflectance& R);

// Synthetic ground truth (EVALUATION.md, Shape from shading), z in pixels, with its mask:
// a hemisphere of radius `radiusPx` centred in a size x size grid.
void sphereHeight(int size, double radiusPx, cv::Mat& height, cv::Mat& mask);
// The vase z = sqrt(f(y)^2 - x^2), f(y) = 0.15 - 0.1 y (6y+1)^2 (y-1)^2 (3y-2), x in [-0.5, 0.5], y in [0, 1], scaled to the grid.
void vaseHeight(int size, cv::Mat& height, cv::Mat& mask);

// Reliefs for detail transfer (thesis 4.3.2.2, Figs. 47-50), synthetic
// stand-ins for the photographs the thesis takes its reliefs from; rendered by
// renderShading they are the "photos" that shape from shading reads back.
// "abdominals": six rounded muscle pads in two columns of three, grooves
// down the middle and across between the rows; "emblem": a round ridge (a
// ring) with a boss in its centre. Both lie inside the square's inscribed
// circle on a flat ground that fills the square (the mask is the whole
// square), so a relief laid onto a disk fades to nothing at its rim. z in
// pixels (at most about a tenth of the size). Throws sb::Error for an unknown
// name or size < 16.
void patternHeight(const std::string& name, int size, cv::Mat& height, cv::Mat& mask);
// The names patternHeight knows.
std::vector<std::string> patternHeightNames();
// A height map of a real mesh seen from +z (orthographic, the mesh's x along
// the columns and y up the rows), its xy bounds fitted into the grid with a
// margin of `margin` of the size; z in pixels above the lowest hit, mask = the
// pixels whose ray hits the mesh. Throws sb::Error for an empty mesh or one
// seen edge-on.
void meshHeight(const TriMesh& mesh, int size, cv::Mat& height, cv::Mat& mask, double margin = 0.05);

struct SfsParams {
  double mu = 0.02;    // Yang-Han step (thesis 4.4; 0.5 distorts, Fig. 56)
  int iterations = 10; // gradient steps
};

struct SfsResult {
  cv::Mat height;               // CV_64F, 0 outside the mask
  std::vector<double> energy;   // sum of squared residuals inside the mask, before each iteration and after the last
  double ms = 0;
};

// Yang & Han 2007 as read in ALGORITHMS.md: gradient descent on
// E(z) = sum (I - R(p, q))^2 over the mask with central differences; the
// derivative at z_ij reaches the 13 points of eq 4.7. From a flat start.
// Measured: the energy falls at every step, but central differences leave an
// odd-even (checkerboard) null space, so long runs fit the image with a
// nearly flat surface rather than the sphere: with the thesis's mu = 0.02 and
// 10 iterations it is a detail generator, as EVALUATION.md says.
SfsResult yangHan(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const SfsParams& params = {},
                  const ProgressFn& progress = {});

// Tsai & Shah 1994, the linear baseline (ALGORITHMS.md chapter 4 item 6), in
// the same convention with backward differences p_ij = -(z_ij - z_i,j-1),
// q_ij = -(z_ij - z_i-1,j): per pixel, f(z_ij) = E_ij - R(p, q) is linearised
// around the current z (f' = R_p + R_q) and one regularised (Kalman) step is
// taken, z <- z - K f with K = S f' / (W + f'^2 S), S <- (1 - K f') S (Jacobi:
// every pixel reads the previous iterate). S starts at S0 per pixel, so the
// first step is Newton's where f' is well away from sqrt(W) and a damped one
// where it is not (a plain Newton step divides by zero at a flat start under
// frontal light); later steps shrink as S does. Neighbours outside the mask read
// as height 0 (the occluding boundary).
// Measured on the 64 px sphere, light (0.3, 0.2, 1): 2 iterations lower the
// image energy by a quarter and leave a mean normal error of 18 degrees after
// alignment (a flat answer: 43); the aligned scale is negative (each pixel's
// first step takes the root of its own linearisation, a local ramp rather than
// the dome), and longer runs drift (50 iterations: 37 degrees). Under frontal
// light f' = 0 at a flat start, so K = 0 and the answer stays flat: the
// method needs an oblique light. A raster-order (Gauss-Seidel) variant was
// tried and diverges (|z| ~ 1e3 after one sweep), so the update is Jacobi as
// in Tsai and Shah's own code.
struct TsaiShahParams {
  int iterations = 2; // usually 1-2 on synthetic images (ALGORITHMS.md)
  double W = 1e-8;    // the measurement noise of the Kalman form
  double S0 = 1.0;    // the initial state variance
};

SfsResult tsaiShah(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const TsaiShahParams& params = {},
                   const ProgressFn& progress = {});

// Everything one shape-from-shading run takes: the method, its parameters,
// the light and the reflectance. Its schema is the one source of these
// parameters for the filter, the command line and the workbench.
struct ShapeFromShadingOptions {
  std::string method = "yang-han"; // "tsai-shah", or "height-lm" (height_from_shading.h: a method that reconstructs)
  SfsParams yangHan;
  TsaiShahParams tsaiShah;
  HeightFromShadingParams heightLm;
  double omega = 0;     // specular share w of the hybrid reflectance (eq 4.6)
  double exponent = 20; // specular exponent K (eq 4.6)
  Eigen::Vector3d light{0, 0, 1}; // x along columns, y down the rows, z towards the viewer (> 0)

  Reflectance reflectance() const { return Reflectance::fromLight(light, omega, exponent); }
};

const ParamSchema<ShapeFromShadingOptions>& shapeFromShadingSchema();

// The chosen method on `image` inside `mask`.
SfsResult shapeFromShading(const cv::Mat& image, const cv::Mat& mask, const ShapeFromShadingOptions& options,
                           const ProgressFn& progress = {});

// The alignment's scale is constrained to a >= 0, so the measure never flips a
// method's answer: a bowl recovered for a dome is aligned as flat (a = 0) and
// scores as badly as it is. The unconstrained least-squares scale and the
// normal error it would give stand beside (freeScale < 0: the answer was
// upside down).
struct SfsErrors {
  double depthMean = 0, depthStd = 0; // |a z + b - z_gt| after the least-squares scale a >= 0 and offset b, px
  double gradMean = 0;                // |(p, q) - (p, q)_gt| (central differences of the aligned z)
  double normalDegMean = 0;           // angle between the normals
  double scale = 0, offset = 0;       // a >= 0 and b
  double freeScale = 0;               // the least-squares scale without the constraint (its sign says whether the answer is flipped)
  double normalDegFree = 0;           // the normal error after that free alignment (the measure before the constraint)
  int pixels = 0;
};

// Errors inside the mask (EVALUATION.md); the border pixels of the mask are left out of the gradient terms.
SfsErrors sfsErrors(const cv::Mat& height, const cv::Mat& truth, const cv::Mat& mask);

} // namespace sb

namespace sb {

// The relief mesh of a height map (thesis 4.3.2.2): one vertex per mask pixel
// at (x, -y, heightScale z) (pixel units, y up so the mesh looks as the image
// does), two triangles per 2 x 2 block of mask pixels, facing +z. An open
// surface (a relief to transfer, not a solid). Throws sb::Error for an empty mask.
TriMesh reliefMesh(const cv::Mat& height, const cv::Mat& mask, double heightScale = 1.0);
// The relief mesh as vtkSbReliefMesh publishes it: the height scale and a
// quadric-decimation target.
struct ReliefMeshParams {
  double heightScale = 1;
  int targetTriangles = 0; // 0: the full grid
};
const ParamSchema<ReliefMeshParams>& reliefMeshSchema();

// A height map as an 8-bit picture: the mask's range stretched to 1..255, 0 outside.
cv::Mat heightPreview(const cv::Mat& height, const cv::Mat& mask);

} // namespace sb
