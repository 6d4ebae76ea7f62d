// CSDP behind a dense interface. What we avoid on purpose (see docs/lmi.md):
//  - easy_sdp() and initparams() read ./param.csdp and print; we fill paramstruc ourselves and
//    call sdp() with printlevel 0 (the set-up below is what easy_sdp does before sdp()).
//  - CSDP calls exit() on malformed input (asymmetric C, an empty constraint); we check first.
//  - CSDP keeps static work arrays: every call runs under one process-wide mutex.
#include "csdp_backend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>

extern "C" {
#include <csdp/declarations.h>
}

namespace arclmi::lmi::internal {
namespace {

std::mutex& CsdpMutex() {
  static std::mutex mutex;
  return mutex;
}

// Entries below this are structural zeros of the coefficient matrices (they are built from
// products of user matrices, so exact zeros stay exact; this only drops denormal noise).
constexpr double kStructuralZero = 0.0;

template <typename T>
T* Allocate(std::size_t count) {
  void* p = std::calloc(count, sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<T*>(p);
}

// CSDP's default parameters (its documented defaults, as initparams() sets them when no
// param.csdp exists), set in code so that no file is ever read.
paramstruc DefaultParameters() {
  paramstruc p{};
  p.axtol = 1.0e-8;
  p.atytol = 1.0e-8;
  p.objtol = 1.0e-8;
  p.pinftol = 1.0e8;
  p.dinftol = 1.0e8;
  p.maxiter = 100;
  p.minstepfrac = 0.90;
  p.maxstepfrac = 0.97;
  p.minstepp = 1.0e-8;
  p.minstepd = 1.0e-8;
  p.usexzgap = 1;
  p.tweakgap = 0;
  p.affine = 0;
  p.perturbobj = 1.0;
  p.fastmode = 0;
  return p;
}

void CheckProblem(const DualLmiProblem& problem) {
  const int k = problem.num_vars;
  if (k <= 0) throw std::invalid_argument("SolveWithCsdp: num_vars must be >= 1");
  if (problem.cost.size() != k) throw std::invalid_argument("SolveWithCsdp: cost size != num_vars");
  if (problem.C.empty() || problem.F.size() != problem.C.size()) {
    throw std::invalid_argument("SolveWithCsdp: need one C and one F list per block");
  }
  std::vector<bool> used(static_cast<std::size_t>(k), false);
  for (std::size_t b = 0; b < problem.C.size(); ++b) {
    const Eigen::MatrixXd& c = problem.C[b];
    if (c.rows() == 0 || c.rows() != c.cols()) {
      throw std::invalid_argument("SolveWithCsdp: block " + std::to_string(b) + " is not square");
    }
    // CSDP exit()s on an asymmetric C, and compares entries exactly.
    if (!(c.array() == c.transpose().array()).all() || !c.allFinite()) {
      throw std::invalid_argument("SolveWithCsdp: C of block " + std::to_string(b) +
                                  " is not symmetric and finite");
    }
    if (!problem.F[b].empty() && static_cast<int>(problem.F[b].size()) != k) {
      throw std::invalid_argument("SolveWithCsdp: F of block " + std::to_string(b) +
                                  " must have num_vars entries");
    }
    for (std::size_t v = 0; v < problem.F[b].size(); ++v) {
      const Eigen::MatrixXd& f = problem.F[b][v];
      if (f.size() == 0) continue;
      if (f.rows() != c.rows() || f.cols() != c.cols() || !f.allFinite()) {
        throw std::invalid_argument("SolveWithCsdp: F of block " + std::to_string(b) +
                                    " has the wrong size or a non-finite entry");
      }
      if ((f.array() != 0.0).any()) used[v] = true;
    }
  }
  for (int v = 0; v < k; ++v) {
    // CSDP exit()s on a constraint matrix with no block.
    if (!used[static_cast<std::size_t>(v)]) {
      throw std::invalid_argument("SolveWithCsdp: variable " + std::to_string(v) +
                                  " appears in no block");
    }
  }
}

Eigen::MatrixXd ReadBlock(const blockmatrix& m, int b) {
  const blockrec& rec = m.blocks[b];
  const int size = rec.blocksize;
  Eigen::MatrixXd out(size, size);
  for (int i = 1; i <= size; ++i) {
    for (int j = 1; j <= size; ++j) out(i - 1, j - 1) = rec.data.mat[ijtok(i, j, size)];
  }
  return out;
}

}  // namespace

std::string DescribeCsdpCode(int code) {
  switch (code) {
    case 0:
      return "solved to full accuracy";
    case 1:
      return "primal infeasible (the objective is unbounded below)";
    case 2:
      return "dual infeasible: the LMIs have no solution (CSDP returned a certificate)";
    case 3:
      return "solved only to reduced accuracy";
    case 4:
      return "iteration limit reached";
    case 5:
      return "stuck at the edge of primal feasibility";
    case 6:
      return "stuck at the edge of dual feasibility";
    case 7:
      return "lack of progress";
    case 8:
      return "X, Z or O was singular";
    case 9:
      return "detected NaN or Inf values";
    default:
      return "unknown CSDP return code " + std::to_string(code);
  }
}

CsdpOutcome SolveWithCsdp(const DualLmiProblem& problem) {
  CheckProblem(problem);
  const int k = problem.num_vars;
  const int nblocks = static_cast<int>(problem.C.size());

  std::lock_guard<std::mutex> lock(CsdpMutex());

  // Everything below is malloc'ed in CSDP's layout (1-based) so that free_prob() releases it.
  blockmatrix C{};
  C.nblocks = nblocks;
  C.blocks = Allocate<blockrec>(static_cast<std::size_t>(nblocks) + 1);
  int n_total = 0;
  for (int b = 1; b <= nblocks; ++b) {
    const Eigen::MatrixXd& c = problem.C[static_cast<std::size_t>(b - 1)];
    const int size = static_cast<int>(c.rows());
    n_total += size;
    C.blocks[b].blockcategory = MATRIX;
    C.blocks[b].blocksize = size;
    C.blocks[b].data.mat = Allocate<double>(static_cast<std::size_t>(size) * size);
    for (int i = 1; i <= size; ++i) {
      for (int j = 1; j <= size; ++j) C.blocks[b].data.mat[ijtok(i, j, size)] = c(i - 1, j - 1);
    }
  }

  double* a = Allocate<double>(static_cast<std::size_t>(k) + 1);
  for (int v = 1; v <= k; ++v) a[v] = problem.cost(v - 1);

  constraintmatrix* constraints = Allocate<constraintmatrix>(static_cast<std::size_t>(k) + 1);
  for (int v = 1; v <= k; ++v) {
    constraints[v].blocks = nullptr;
    // Prepend, from the last block to the first, so the list runs in block order.
    for (int b = nblocks; b >= 1; --b) {
      const auto& fb = problem.F[static_cast<std::size_t>(b - 1)];
      if (fb.empty()) continue;
      const Eigen::MatrixXd& f = fb[static_cast<std::size_t>(v - 1)];
      if (f.size() == 0) continue;
      const int size = static_cast<int>(f.rows());
      int count = 0;
      for (int j = 0; j < size; ++j) {
        for (int i = 0; i <= j; ++i) count += std::abs(f(i, j)) > kStructuralZero ? 1 : 0;
      }
      if (count == 0) continue;
      auto* block = Allocate<sparseblock>(1);
      block->next = constraints[v].blocks;
      block->nextbyblock = nullptr;
      block->entries = Allocate<double>(static_cast<std::size_t>(count) + 1);
      block->iindices = Allocate<int>(static_cast<std::size_t>(count) + 1);
      block->jindices = Allocate<int>(static_cast<std::size_t>(count) + 1);
      block->numentries = count;
      block->blocknum = b;
      block->blocksize = size;
      block->constraintnum = v;
      block->issparse = 1;
      int e = 1;
      // Upper triangle, i <= j, 1-based: CSDP's convention for constraint blocks.
      for (int j = 0; j < size; ++j) {
        for (int i = 0; i <= j; ++i) {
          // Symmetrise so that a tiny rounding asymmetry in F cannot matter.
          const double value = 0.5 * (f(i, j) + f(j, i));
          if (std::abs(f(i, j)) <= kStructuralZero) continue;
          block->entries[e] = value;
          block->iindices[e] = i + 1;
          block->jindices[e] = j + 1;
          ++e;
        }
      }
      constraints[v].blocks = block;
    }
  }

  blockmatrix X{}, Z{};
  double* y = nullptr;
  initsoln(n_total, k, C, a, constraints, &X, &y, &Z);

  // The set-up easy_sdp() performs before sdp(), without its printing and param.csdp.
  paramstruc params = DefaultParameters();
  const int printlevel = 0;
  blockmatrix work1{}, work2{}, work3{}, bestx{}, bestz{}, Zi{}, dZ{}, dX{}, cholxinv{}, cholzinv{};
  alloc_mat(C, &work1);
  alloc_mat(C, &work2);
  alloc_mat(C, &work3);
  alloc_mat_packed(C, &bestx);
  alloc_mat_packed(C, &bestz);
  alloc_mat_packed(C, &cholxinv);
  alloc_mat_packed(C, &cholzinv);
  const std::size_t vec_len = static_cast<std::size_t>(std::max(n_total, k)) + 1;
  double* besty = Allocate<double>(static_cast<std::size_t>(k) + 1);
  double* workvec[8];
  for (auto& w : workvec) w = Allocate<double>(vec_len);
  double* diagO = Allocate<double>(vec_len);
  double* rhs = Allocate<double>(static_cast<std::size_t>(k) + 1);
  double* dy = Allocate<double>(static_cast<std::size_t>(k) + 1);
  double* dy1 = Allocate<double>(static_cast<std::size_t>(k) + 1);
  double* Fp = Allocate<double>(static_cast<std::size_t>(k) + 1);
  const int ldam = (k % 2 == 0) ? k + 1 : k;
  double* O = Allocate<double>(static_cast<std::size_t>(ldam) * ldam);
  alloc_mat(C, &Zi);
  alloc_mat(C, &dZ);
  alloc_mat(C, &dX);

  // issparse (CSDP's hand-tuned rule) and the cross links between constraints by block.
  for (int v = 1; v <= k; ++v) {
    for (sparseblock* p = constraints[v].blocks; p != nullptr; p = p->next) {
      const double kk = k;
      const double ne = p->numentries;
      const double bs = p->blocksize;
      p->issparse = (kk * kk * ne * ne > 0.125 * kk * bs * bs * bs && p->numentries > 5) ? 0 : 1;
      p->nextbyblock = nullptr;
    }
  }
  for (int v = 1; v <= k; ++v) {
    for (sparseblock* p = constraints[v].blocks; p != nullptr; p = p->next) {
      if (p->nextbyblock != nullptr) continue;
      sparseblock* prev = nullptr;
      for (int w = v + 1; w <= k; ++w) {
        for (sparseblock* q = constraints[w].blocks; q != nullptr; q = q->next) {
          if (q->blocknum != p->blocknum) continue;
          if (prev == nullptr) {
            p->nextbyblock = q;
          } else {
            prev->nextbyblock = q;
          }
          q->nextbyblock = nullptr;
          prev = q;
          break;
        }
      }
    }
  }
  auto** byblocks = Allocate<sparseblock*>(static_cast<std::size_t>(nblocks) + 1);
  for (int v = 1; v <= k; ++v) {
    for (sparseblock* p = constraints[v].blocks; p != nullptr; p = p->next) {
      if (byblocks[p->blocknum] == nullptr) byblocks[p->blocknum] = p;
    }
  }
  constraintmatrix fill{};
  makefill(k, C, constraints, &fill, work1, printlevel);
  sort_entries(k, C, constraints);

  double pobj = 0.0;
  double dobj = 0.0;
  const int ret = sdp(n_total, k, C, a, 0.0, constraints, byblocks, fill, X, y, Z, cholxinv,
                      cholzinv, &pobj, &dobj, work1, work2, work3, workvec[0], workvec[1],
                      workvec[2], workvec[3], workvec[4], workvec[5], workvec[6], workvec[7], diagO,
                      bestx, besty, bestz, Zi, O, rhs, dZ, dX, dy, dy1, Fp, printlevel, params);

  CsdpOutcome out;
  out.return_code = ret;
  out.primal_objective = pobj;
  out.dual_objective = dobj;
  out.y.resize(k);
  for (int v = 1; v <= k; ++v) out.y(v - 1) = y[v];
  for (int b = 1; b <= nblocks; ++b) {
    out.X.push_back(ReadBlock(X, b));
    out.Z.push_back(ReadBlock(Z, b));
  }

  // Release the work storage (as easy_sdp does) and then the problem itself.
  free_mat(work1);
  free_mat(work2);
  free_mat(work3);
  free_mat_packed(bestx);
  free_mat_packed(bestz);
  free_mat_packed(cholxinv);
  free_mat_packed(cholzinv);
  free_mat(Zi);
  free_mat(dZ);
  free_mat(dX);
  std::free(besty);
  for (auto& w : workvec) std::free(w);
  std::free(diagO);
  std::free(rhs);
  std::free(dy);
  std::free(dy1);
  std::free(Fp);
  std::free(O);
  std::free(byblocks);
  for (sparseblock* p = fill.blocks; p != nullptr;) {
    std::free(p->entries);
    std::free(p->iindices);
    std::free(p->jindices);
    sparseblock* next = p->next;
    std::free(p);
    p = next;
  }
  free_prob(n_total, k, C, a, constraints, X, y, Z);
  return out;
}

}  // namespace arclmi::lmi::internal
