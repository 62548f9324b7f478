// The band Cholesky factor of the spline's normal matrix (core/src/banded_cholesky.h)
// against Eigen's dense factorisation of the same matrix.
#include "banded_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace radbias::ml {
namespace {

// A random symmetric positive definite matrix with the spline's structure:
// sum over "plots" of w w^T (x) M, w the four basis weights at a random
// time of K basis functions, M a random 3x3 positive definite weight.
Eigen::MatrixXd spline_like(int basis_count, int plots, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 3 * basis_count;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < plots; ++k) {
    const int first = static_cast<int>(unit(*rng) * (basis_count - 3));
    const double u = unit(*rng);
    const double w[4] = {(1 - u) * (1 - u) * (1 - u) / 6, (3 * u * u * u - 6 * u * u + 4) / 6,
                         (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, u * u * u / 6};
    Eigen::Matrix3d root;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) root(r, c) = unit(*rng) - 0.5;
    }
    // Weights as different as the ml method's: 1e-4 to 1e-6 per m^2.
    const Eigen::Matrix3d m =
        root * Eigen::Vector3d(1e-4, 3e-6, 1e-6).asDiagonal() * root.transpose() +
        1e-9 * Eigen::Matrix3d::Identity();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j)
        a.block<3, 3>(3 * (first + i), 3 * (first + j)) += w[i] * w[j] * m;
    }
  }
  return a;
}

SplineCholesky band_of(const Eigen::MatrixXd& a) {
  SplineCholesky band;
  band.reset(static_cast<int>(a.rows()));
  for (int i = 0; i < a.rows(); ++i) {
    for (int j = std::max(0, i - SplineCholesky::kBandwidth); j <= i; ++j) band.at(i, j) = a(i, j);
  }
  return band;
}

TEST(BandCholesky, FactorAndSolvesMatchEigensDenseCholesky) {
  std::mt19937 rng(7);
  for (const int basis_count : {4, 9, 60}) {
    const Eigen::MatrixXd a = spline_like(basis_count, 40 * basis_count, &rng);
    const int n = static_cast<int>(a.rows());
    // Nothing of the matrix lies outside the band.
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < i - SplineCholesky::kBandwidth; ++j) ASSERT_EQ(a(i, j), 0.0);
    }
    SplineCholesky band = band_of(a);
    ASSERT_TRUE(band.factorise());
    const Eigen::LLT<Eigen::MatrixXd> dense(a);
    ASSERT_EQ(dense.info(), Eigen::Success);
    const Eigen::MatrixXd l = dense.matrixL();
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - SplineCholesky::kBandwidth); j <= i; ++j) {
        EXPECT_NEAR(band.at(i, j), l(i, j), 1e-9 * l.cwiseAbs().maxCoeff()) << i << "," << j;
      }
    }
    const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(n, 5);
    Eigen::MatrixXd x = rhs;
    band.solve_lower(x);
    EXPECT_LT((l * x - rhs).norm(), 1e-10 * rhs.norm());
    Eigen::MatrixXd y = rhs;
    band.solve_upper(y);
    EXPECT_LT((l.transpose() * y - rhs).norm(), 1e-10 * rhs.norm());
    // A block of columns and a vector are solved in place too.
    Eigen::MatrixXd z = rhs;
    band.solve_lower(z.leftCols(2));
    EXPECT_LT((z.leftCols(2) - x.leftCols(2)).norm(), 1e-14 * x.norm());
    EXPECT_EQ(z.rightCols(3), rhs.rightCols(3));
    // Row-major, solved a row at a time: the same.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = rhs;
    band.solve_lower(rows);
    EXPECT_LT((rows - x).norm(), 1e-12 * x.norm());
    rows = rhs;
    band.solve_upper(rows.leftCols(3));
    EXPECT_LT((rows.leftCols(3) - y.leftCols(3)).norm(), 1e-12 * y.norm());
    EXPECT_EQ(rows.rightCols(2), rhs.rightCols(2));
    Eigen::VectorXd v = rhs.col(4);
    band.solve_upper(v);
    EXPECT_LT((v - y.col(4)).norm(), 1e-14 * y.norm());
  }
}

TEST(BandCholesky, AddBlockKeepsTheLowerTriangle) {
  Eigen::Matrix3d m;
  m << 4, 1, 2, 1, 5, 3, 2, 3, 6;
  SplineCholesky band;
  band.reset(6);
  band.add_block(0, 0, 2.0, m);
  band.add_block(3, 0, 0.5, m);
  band.add_block(3, 3, 1.0, m);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c <= r; ++c) {
      EXPECT_EQ(band.at(r, c), 2.0 * m(r, c));
      EXPECT_EQ(band.at(3 + r, 3 + c), m(r, c));
    }
    for (int c = 0; c < 3; ++c) EXPECT_EQ(band.at(3 + r, c), 0.5 * m(r, c));
  }
}

TEST(BandCholesky, ACoefficientNoDataReachesIsNotPositiveDefinite) {
  std::mt19937 rng(3);
  Eigen::MatrixXd a = spline_like(12, 400, &rng);
  // Basis function 5 is left without data: its rows and columns are zero.
  a.middleRows(15, 3).setZero();
  a.middleCols(15, 3).setZero();
  EXPECT_FALSE(band_of(a).factorise());
  // Rank one short: basis 5's y coefficient a copy of its x.
  Eigen::MatrixXd b = spline_like(12, 400, &rng);
  b.row(16) = b.row(15);
  b.col(16) = b.col(15);
  EXPECT_FALSE(band_of(b).factorise());
  // An indefinite matrix.
  Eigen::MatrixXd c = spline_like(12, 400, &rng);
  c(20, 20) = -c(20, 20);
  EXPECT_FALSE(band_of(c).factorise());
}

}  // namespace
}  // namespace radbias::ml
