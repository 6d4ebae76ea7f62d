#include "arclmi/estimation/covariance_prediction.hpp"

namespace arclmi::estimation {
namespace {

namespace ei = error_index;
constexpr int kP = ei::kPosition, kV = ei::kVelocity, kTh = ei::kAttitude;
constexpr int kG = ei::kGyroBias, kA = ei::kAccelBias, kS = ei::kGpsBias;

// The two off-diagonal columns of row c of A (ascending): A(c, c) = 0.
constexpr int OffDiagonal1(int c) { return c == 0 ? 1 : 0; }
constexpr int OffDiagonal2(int c) { return c == 2 ? 1 : 2; }

// X = P F^T on the columns F^T changes (p, v, theta, b_gps), in place, column by column
// (contiguous: vectorised); each reads only columns not yet changed (p reads v before v changes,
// v reads theta before theta changes, theta reads b_g, which never changes). Above its own block
// a column's rows are upper-triangle entries of F X, set later by symmetry: the v columns start at
// row 3, the theta columns at row 6.
void PostMultiply(const ErrorTransition& f, ErrorCovariance& P) {
  const Eigen::Matrix3d& A = f.A;
  const Eigen::Matrix3d& B = f.B;
  for (int c = 0; c < 3; ++c) P.col(kP + c) += f.dt_s * P.col(kV + c);
  constexpr int kNv = kErrorStateSize - kV;
  for (int c = 0; c < 3; ++c) {
    const int k1 = OffDiagonal1(c), k2 = OffDiagonal2(c);
    P.col(kV + c).tail<kNv>() += A(c, k1) * P.col(kTh + k1).tail<kNv>() +
                                 A(c, k2) * P.col(kTh + k2).tail<kNv>() +
                                 B(c, 0) * P.col(kA).tail<kNv>() +
                                 B(c, 1) * P.col(kA + 1).tail<kNv>() +
                                 B(c, 2) * P.col(kA + 2).tail<kNv>();
  }
  constexpr int kNth = kErrorStateSize - kTh;
  for (int c = 0; c < 3; ++c) {
    P.col(kTh + c).tail<kNth>() += B(c, 0) * P.col(kG).tail<kNth>() +
                                   B(c, 1) * P.col(kG + 1).tail<kNth>() +
                                   B(c, 2) * P.col(kG + 2).tail<kNth>();
  }
  P.middleCols<3>(kS) *= f.phi;
}

// P' = F X on the rows F changes, for the columns of T at and below the diagonal blocks only
// (p's rows of p's columns; v's of p's and v's; theta's of p's, v's and theta's; b_gps's of all
// of T), the blocks above them set later by symmetry. In the order p, v, theta: each reads rows
// of X that only the later ones change.
void PreMultiply(const ErrorTransition& f, ErrorCovariance& P) {
  const Eigen::Matrix3d& A = f.A;
  const Eigen::Matrix3d& B = f.B;
  P.block<3, 3>(kP, kP) += f.dt_s * P.block<3, 3>(kV, kP);
  P.block<3, 6>(kV, kP) +=
      A.lazyProduct(P.block<3, 6>(kTh, kP)) + B.lazyProduct(P.block<3, 6>(kA, kP));
  P.block<3, 9>(kTh, kP) += B.lazyProduct(P.block<3, 9>(kG, kP));
  P.block<3, 9>(kS, kP) *= f.phi;
  P.block<3, 3>(kS, kS) *= f.phi;
}

// The strict upper triangle of square block m from its lower triangle.
template <class Block>
void CopyLowerToUpper(Block&& m) {
  for (int j = 1; j < m.cols(); ++j) {
    for (int i = 0; i < j; ++i) m(i, j) = m(j, i);
  }
}

}  // namespace

ErrorCovariance DenseTransition(const ErrorTransition& f) {
  ErrorCovariance F = ErrorCovariance::Identity();
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * f.dt_s;
  F.block<3, 3>(kV, kTh) = f.A;
  F.block<3, 3>(kV, kA) = f.B;
  F.block<3, 3>(kTh, kG) = f.B;
  F.block<3, 3>(kS, kS) = Eigen::Matrix3d::Identity() * f.phi;
  return F;
}

void PropagateErrorCovariance(const ErrorTransition& f, ErrorCovariance* P_ptr) {
  ErrorCovariance& P = *P_ptr;
  PostMultiply(f, P);
  PreMultiply(f, P);
  // The rest by symmetry. Rows outside T of the columns in T are X's and are F X's entries of
  // the transposed place (F's rows there are I's): b_g, b_a, b_h (7 rows and columns) against
  // p, v, theta and b_gps.
  constexpr int kBiases = kS - kG;
  P.block<kG, kBiases>(0, kG) = P.block<kBiases, kG>(kG, 0).transpose();
  P.block<3, kBiases>(kS, kG) = P.block<kBiases, 3>(kG, kS).transpose();
  CopyLowerToUpper(P.topLeftCorner<kG, kG>());
  CopyLowerToUpper(P.block<3, 3>(kS, kS));
  P.block<kG, 3>(0, kS) = P.block<3, kG>(kS, 0).transpose();
}

}  // namespace arclmi::estimation
