#pragma once
// A symmetric positive definite banded matrix and its in-place Cholesky factorisation.
// KOMO's Gauss-Newton Hessian is block-banded: with k-order Markov features, variables of time
// steps t and s interact only when |t - s| <= k, so the half bandwidth is (k+1) n - 1 and a
// factorisation costs O(N p^2) instead of O(N^3).
#include <Eigen/Core>
#include <vector>

namespace relact::komo {

class BandedMatrix {
 public:
  BandedMatrix() = default;
  /// N x N, entries (i, j) with |i - j| <= bandwidth.
  BandedMatrix(int size, int bandwidth) { resize(size, bandwidth); }
  void resize(int size, int bandwidth);
  void setZero() { band_.setZero(); }

  int size() const { return size_; }
  int bandwidth() const { return p_; }
  /// Lower-triangle entry, j <= i, i - j <= bandwidth.
  double& at(int i, int j) { return band_(i, j - i + p_); }
  double at(int i, int j) const { return band_(i, j - i + p_); }
  /// Adds a symmetric block (only its lower triangle is read) at (offset, offset).
  void addDiagonalBlock(int offset, const Eigen::Ref<const Eigen::MatrixXd>& block);
  void addToDiagonal(double value);
  /// Copies the values (sizes must match) without allocating.
  void assign(const BandedMatrix& other) {
    band_ = other.band_;
    first_ = other.first_;
    inverseDiagonal_ = other.inverseDiagonal_;
  }
  /// y = A x
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  Eigen::MatrixXd toDense() const;

  /// Replaces the matrix by its Cholesky factor L (A = L L^T); false when not positive definite.
  bool factorize();
  /// Solves L L^T x = b in place after factorize() (of this matrix or one assigned from it).
  void solveInPlace(Eigen::VectorXd& b) const;

 private:
  /// Row i holds columns i - p .. i: contiguous rows make the factorisation's dot products
  /// contiguous.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> band_;
  /// The factor's columns below the diagonal, contiguous (entry j (p + 1) + r is L(j + r, j)),
  /// written as the rows are factorised: the row updates read a column of L, which in band_
  /// is strided. Allocated by the first factorize(): only a factor needs it.
  Eigen::VectorXd columns_;
  /// Per row, its first nonzero column (set by factorize; the band's edge before).
  std::vector<int> first_;
  std::vector<double> inverseDiagonal_;  ///< 1 / L(i, i), set by factorize
  int size_ = 0;
  int p_ = 0;
};

}  // namespace relact::komo
