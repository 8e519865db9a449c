// End-to-end tests of sketchbench sfs (workbench/cli/commands/sfs.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, SfsTurnsAShadedImageIntoAHeightMapPreviewAndRelief) {
  sb::test::TempDir dir;
  cv::Mat z, m;
  sb::sphereHeight(48, 20, z, m);
  const sb::Reflectance R = sb::Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat img8;
  cv::Mat shaded = sb::renderShading(z, R);
  shaded.setTo(0, m == 0);
  shaded.convertTo(img8, CV_8U, 255.0);
  img8.setTo(1, (img8 == 0) & (m != 0)); // keep the object's pixels non-zero: the default mask
  sb::writeImage(dir.file("sphere.png"), img8);
  const CliRun r = sketchbench("sfs " + dir.file("sphere.png") + " --light 0.3,0.2,1 --iterations 20 --out " + dir.file("h.tiff") +
                                   " --preview " + dir.file("h.png") + " --mesh " + dir.file("relief.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LT(j["energy_last"].get<double>(), j["energy_first"].get<double>());
  EXPECT_EQ(j["pixels"].get<int>(), cv::countNonZero(m));
  const cv::Mat h = sb::readImage(dir.file("h.tiff"));
  EXPECT_EQ(h.type(), CV_32F);
  EXPECT_EQ(h.rows, 48);
  EXPECT_TRUE(fs::exists(dir.file("h.png")));
  EXPECT_GT(j["mesh_triangles"].get<int>(), 1000);
  const CliRun ts = sketchbench("sfs " + dir.file("sphere.png") + " --method tsai-shah --light 0.3,0.2,1 --out " + dir.file("t.tiff"), dir);
  ASSERT_EQ(ts.status, 0) << ts.err;
  const json jt = json::parse(ts.out);
  EXPECT_EQ(jt["iterations"].get<int>(), 2); // the method's own default
  EXPECT_LT(jt["energy_last"].get<double>(), jt["energy_first"].get<double>());
  EXPECT_EQ(sb::readImage(dir.file("t.tiff")).rows, 48);
  // The reconstructing method: the height map it writes is the sphere (within the unit test's 5 degrees, from 8-bit input).
  const CliRun lm = sketchbench("sfs " + dir.file("sphere.png") + " --method height-lm --smoothness 0.0003 --light 0.3,0.2,1 --out " +
                                    dir.file("lm.tiff"), dir);
  ASSERT_EQ(lm.status, 0) << lm.err;
  EXPECT_EQ(json::parse(lm.out)["method"], "height-lm");
  cv::Mat lmHeight;
  sb::readImage(dir.file("lm.tiff")).convertTo(lmHeight, CV_64F);
  const sb::SfsErrors le = sb::sfsErrors(lmHeight, z, m);
  EXPECT_LT(le.normalDegMean, 6.0);
  EXPECT_GT(le.freeScale, 0.5);
  const CliRun dec = sketchbench("sfs " + dir.file("sphere.png") + " --light 0.3,0.2,1 --out " + dir.file("d.tiff") + " --mesh " +
                                     dir.file("small.obj") + " --mesh-triangles 400", dir);
  ASSERT_EQ(dec.status, 0) << dec.err;
  const int small = json::parse(dec.out)["mesh_triangles"].get<int>();
  EXPECT_LE(small, 440); // about the target (quadric decimation stops near it)
  EXPECT_GE(small, 300);
  EXPECT_EQ(sb::validateMesh(sb::readMesh(dir.file("small.obj"))).boundaryLoops, 1); // still one open sheet
  const CliRun bad = sketchbench("sfs " + dir.write("x.png", "not an image") + " --out " + dir.file("y.tiff"), dir);
  EXPECT_NE(bad.status, 0);
  const CliRun from = sketchbench("sfs " + dir.file("sphere.png") + " --light 0,0,-1 --out " + dir.file("y.tiff"), dir);
  EXPECT_NE(from.status, 0);
  EXPECT_NE(from.err.find("viewer"), std::string::npos) << from.err;
  EXPECT_FALSE(fs::exists(dir.file("y.tiff")));
}

// The retrieval index end to end on the embedded CGAL set: two shards built
// separately (as a batch scheduler would), merged, and queried with a view of
// one of the models; then the refusals.
