// The libraries each vision module is built on link and work on this machine: one small
// real computation per dependency, so a broken install fails here with a clear name.
#include <sqlite3.h>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace {

TEST(ToolchainTest, EigenSolves) {
  Eigen::Matrix2d a;
  a << 4, 1, 1, 3;
  const Eigen::Vector2d x = a.ldlt().solve(Eigen::Vector2d(1, 2));
  EXPECT_NEAR((a * x - Eigen::Vector2d(1, 2)).norm(), 0, 1e-12);
}

TEST(ToolchainTest, OpenCvFindsABlob) {
  cv::Mat image = cv::Mat::zeros(40, 40, CV_8UC1);
  cv::circle(image, {20, 15}, 6, 255, cv::FILLED);
  const cv::Moments m = cv::moments(image, true);
  EXPECT_NEAR(m.m10 / m.m00, 20, 0.5);
  EXPECT_NEAR(m.m01 / m.m00, 15, 0.5);
}

struct Residual {
  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    residual[0] = T(10.0) - x[0];
    return true;
  }
};

TEST(ToolchainTest, CeresMinimises) {
  double x = 0.5;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Residual, 1, 1>(new Residual), nullptr,
                           &x);
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_NEAR(x, 10, 1e-6);
}

TEST(ToolchainTest, SqliteStoresAndReads) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(":memory:", &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t(x); INSERT INTO t VALUES (42);", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT x FROM t", -1, &statement, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(statement, 0), 42);
  sqlite3_finalize(statement);
  sqlite3_close(db);
}

}  // namespace
