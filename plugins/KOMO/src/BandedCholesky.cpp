#include "komo/BandedCholesky.h"

#include <algorithm>
#include <cmath>

namespace relact::komo {

void BandedMatrix::resize(int size, int bandwidth) {
  size_ = size;
  p_ = std::min(bandwidth, std::max(size - 1, 0));
  band_.setZero(size_, p_ + 1);
  columns_.resize(0);  // allocated by factorize(): only a factor needs it
  first_.resize(static_cast<std::size_t>(size_));
  inverseDiagonal_.resize(static_cast<std::size_t>(size_));
  for (int i = 0; i < size_; ++i) first_[static_cast<std::size_t>(i)] = std::max(0, i - p_);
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
  // Raw pointers: the loops are short (<= p), Eigen's segment overhead would dominate.
  const int w = p_ + 1;
  // Every entry the row updates read is written earlier in this call: no zeroing needed.
  const Eigen::Index columnEntries = static_cast<Eigen::Index>(size_) * w;
  if (columns_.size() != columnEntries) columns_.resize(columnEntries);
  double* band = band_.data();
  double* columns = columns_.data();
  // Each row's first nonzero column: L has A's profile, so the sums start there. KOMO's rows
  // of one time step start at the same column, up to n - 1 columns later than the band.
  for (int i = 0; i < size_; ++i) {
    const double* row = band + static_cast<std::ptrdiff_t>(i) * w;
    int c = std::max(0, p_ - i);
    while (c < p_ && row[c] == 0.0) ++c;
    first_[i] = i - p_ + c;
  }
  for (int i = 0; i < size_; ++i) {
    double* rowI = band + static_cast<std::ptrdiff_t>(i) * w;  // rowI[c] = L(i, i - p + c)
    // Row i of L is zero before its profile; the column copy may hold an earlier factor there.
    for (int j = std::max(0, i - p_); j < first_[i]; ++j)
      columns[static_cast<std::ptrdiff_t>(j) * w + (i - j)] = 0.0;
    // Row i is a forward substitution with the rows above. Once L(i, j) is known it is
    // subtracted from all later entries of the row at once: those updates are independent of
    // each other, where a dot product per entry would be one chain of dependent additions.
    for (int j = first_[i]; j < i; ++j) {
      const double lij = (rowI[j - i + p_] *= inverseDiagonal_[j]);
      double* columnJ = columns + static_cast<std::ptrdiff_t>(j) * w;  // columnJ[r] = L(j + r, j)
      columnJ[i - j] = lij;
      if (lij == 0.0) continue;
      // L(jj, j) for jj = j + 1 .. i - 1: contiguous in the column copy, so this vectorises.
      const double* column = columnJ + 1;
      double* target = rowI + (j + 1 - i + p_);
      const int count = i - j - 1;
      for (int r = 0; r < count; ++r) target[r] -= lij * column[r];
      rowI[p_] -= lij * lij;
    }
    const double d = rowI[p_];
    if (!(d > 0) || !std::isfinite(d)) return false;
    rowI[p_] = std::sqrt(d);
    inverseDiagonal_[i] = 1.0 / rowI[p_];
  }
  return true;
}

void BandedMatrix::solveInPlace(Eigen::VectorXd& b) const {
  // Raw pointers, as in factorize(): rows hold about 2n entries, too short for Eigen's segments.
  const int w = p_ + 1;
  const double* band = band_.data();
  double* x = b.data();
  for (int i = 0; i < size_; ++i) {  // L y = b
    const int k0 = first_[i];
    const double* row = band + static_cast<std::ptrdiff_t>(i) * w + (k0 - i + p_);
    double s = x[i];
    for (int k = 0; k < i - k0; ++k) s -= row[k] * x[k0 + k];
    x[i] = s * inverseDiagonal_[i];
  }
  for (int i = size_ - 1; i >= 0; --i) {  // L^T x = y, row by row as axpy updates
    const double xi = (x[i] *= inverseDiagonal_[i]);
    const int k0 = first_[i];
    const double* row = band + static_cast<std::ptrdiff_t>(i) * w + (k0 - i + p_);
    double* target = x + k0;
    for (int k = 0; k < i - k0; ++k) target[k] -= xi * row[k];
  }
}

}  // namespace relact::komo
