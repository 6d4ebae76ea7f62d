#pragma once
// Private to arclmi_lmi: a dense "dual-form LMI" problem handed to CSDP.
//   minimise cost^T y  subject to  sum_k y_k F[b][k] - C[b] >= 0  for every block b,
// which is CSDP's dual problem (y = the decision variables, F = the constraint matrices A_k,
// C = the constant term, cost = CSDP's right-hand side a).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace arclmi::lmi::internal {

struct DualLmiProblem {
  int num_vars = 0;
  std::vector<Eigen::MatrixXd> C;               ///< C[b], symmetric, one per block
  std::vector<std::vector<Eigen::MatrixXd>> F;  ///< F[b][k], symmetric (empty = zero)
  Eigen::VectorXd cost;                         ///< size num_vars
};

struct CsdpOutcome {
  int return_code = -1;  ///< CSDP's: 0 solved, 1 primal infeasible, 2 dual infeasible, 3 reduced
                         ///< accuracy, 4 iteration limit, 5-9 numerical trouble
  Eigen::VectorXd y;     ///< the decision variables
  std::vector<Eigen::MatrixXd> Z;  ///< dual slack blocks sum y_k F - C
  std::vector<Eigen::MatrixXd> X;  ///< primal blocks (the certificate when code is 2)
  double primal_objective = 0.0;   ///< tr(C X)
  double dual_objective = 0.0;     ///< cost^T y
};

/// Throws std::invalid_argument if the problem would make CSDP call exit() (asymmetric C, a
/// variable that appears in no block, a block of size 0). Serialised by one process-wide mutex.
CsdpOutcome SolveWithCsdp(const DualLmiProblem& problem);

/// Human-readable meaning of a CSDP return code.
std::string DescribeCsdpCode(int code);

}  // namespace arclmi::lmi::internal
