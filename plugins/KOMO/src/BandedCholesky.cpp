#include "komo/BandedCholesky.h"

#include <algorithm>
#include <cmath>

namespace relact::komo {

void BandedMatrix::resize(int size, int bandwidth) {
  size_ = size;
  p_ = std::min(bandwidth, std::max(size - 1, 0));
  band_.setZero(size_, p_ + 1);
}

void BandedMatrix::addDiagonalBlock(int offset, const Eigen::Ref<const Eigen::MatrixXd>& block) {
  const int n = static_cast<int>(block.rows());
  for (int r = 0; r < n; ++r)
    for (int c = std::max(0, r - p_); c <= r; ++c) at(offset + r, offset + c) += block(r, c);
}

void BandedMatrix::addToDiagonal(double value) {
  band_.col(p_).array() += value;
}

void BandedMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero(size_);
  for (int i = 0; i < size_; ++i) {
    y[i] += at(i, i) * x[i];
    for (int j = std::max(0, i - p_); j < i; ++j) {
      y[i] += at(i, j) * x[j];
      y[j] += at(i, j) * x[i];
    }
  }
}

Eigen::MatrixXd BandedMatrix::toDense() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size_, size_);
  for (int i = 0; i < size_; ++i)
    for (int j = std::max(0, i - p_); j <= i; ++j) A(i, j) = A(j, i) = at(i, j);
  return A;
}

bool BandedMatrix::factorize() {
  // Raw row pointers: the dot products are short (<= p), Eigen's segment overhead dominated.
  const int w = p_ + 1;
  double* band = band_.data();
  for (int i = 0; i < size_; ++i) {
    double* rowI = band + static_cast<std::ptrdiff_t>(i) * w;  // rowI[c] = L(i, i - p + c)
    const int k0 = std::max(0, i - p_);
    for (int j = k0; j <= i; ++j) {
      const double* rowJ = band + static_cast<std::ptrdiff_t>(j) * w;
      const double* a = rowI + (k0 - i + p_);
      const double* b = rowJ + (k0 - j + p_);
      double s = rowI[j - i + p_];
      for (int c = 0, len = j - k0; c < len; ++c) s -= a[c] * b[c];
      if (j < i) {
        rowI[j - i + p_] = s / rowJ[p_];
      } else {
        if (!(s > 0) || !std::isfinite(s)) return false;
        rowI[p_] = std::sqrt(s);
      }
    }
  }
  return true;
}

void BandedMatrix::solveInPlace(Eigen::VectorXd& b) const {
  for (int i = 0; i < size_; ++i) {  // L y = b
    const int k0 = std::max(0, i - p_);
    const int len = i - k0;
    double s = b[i];
    if (len > 0) s -= band_.row(i).segment(k0 - i + p_, len).dot(b.segment(k0, len));
    b[i] = s / at(i, i);
  }
  for (int i = size_ - 1; i >= 0; --i) {  // L^T x = y, row by row as axpy updates
    b[i] /= at(i, i);
    const int k0 = std::max(0, i - p_);
    const int len = i - k0;
    if (len > 0) b.segment(k0, len) -= b[i] * band_.row(i).segment(k0 - i + p_, len).transpose();
  }
}

}  // namespace relact::komo
