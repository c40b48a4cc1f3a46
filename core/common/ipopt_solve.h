#pragma once
// One Ipopt solve with progress and cancel, for the solvers that state their own NLP; Ipopt's
// headers stay in the .cpp.
#include "core/common/progress.h"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace spheremorph::core {

// A smooth NLP min f(x) s.t. gl <= g(x) <= gu, xl <= x <= xu, in Ipopt's terms: C-style indices,
// the Lagrangian Hessian as its lower triangle. Only the problem: the start, options, progress
// and cancel belong to solveIpopt().
class IpoptProblem {
public:
  virtual ~IpoptProblem() = default;
  // m rows of g, and the nonzeros of g's Jacobian and of the Lagrangian Hessian's lower triangle.
  virtual void sizes(int& m, int& nnzJacobian, int& nnzHessian) const = 0;
  // Variable bounds (xl, xu arrive set to ±2e19, i.e. none) and the rows' bounds gl, gu.
  virtual void bounds(double* xl, double* xu, double* gl, double* gu) const = 0;
  // f(x).
  virtual double objective(const double* x) const = 0;
  // ∇f(x) into grad (n values).
  virtual void gradient(const double* x, double* grad) const = 0;
  // g(x) into g (m values).
  virtual void constraints(const double* x, double* g) const = 0;
  // values null: the Jacobian's (row, col) pattern; else its values at x, in that order.
  virtual void jacobian(const double* x, int* rows, int* cols, double* values) const = 0;
  // values null: the pattern of the Hessian of sigma·f + Σ lambda_i g_i (lower triangle); else its values at x.
  virtual void hessian(const double* x, double sigma, const double* lambda, int* rows, int* cols,
                       double* values) const = 0;
};

// Settings of solveIpopt(). Every solve uses exact Hessians and prints no banner.
struct IpoptOptions {
  int maxIterations = 3000;             // max_iter
  double tolerance = 1e-8;              // tol: the scaled optimality tolerance
  int printLevel = 0;                   // print_level (0: silent)
  std::string muStrategy = "adaptive";  // mu_strategy: "adaptive" or "monotone"
  std::vector<std::pair<std::string, double>> numbers;       // further numeric options, by Ipopt's names
  std::vector<std::pair<std::string, int>> integers;         // further integer options
  std::vector<std::pair<std::string, std::string>> strings;  // further string options
  std::string stage;                // the stage name reported after every iteration
  double progressIterations = 200;  // reported fraction: iterations / this, at most progressCap
  double progressCap = 0.99;        // the largest fraction reported
  // Also poll for a cancel in every evaluation and throw out of Ipopt, so that a cancel lands
  // within one linear solve; otherwise Ipopt is stopped at the next iteration boundary.
  bool cancelInEvaluations = true;
};

// What one Ipopt solve did.
struct IpoptSolveResult {
  bool initialised = false;  // false: Ipopt could not be initialised and nothing ran
  int status = 0;            // Ipopt's ApplicationReturnStatus
  Eigen::VectorXd x;         // the final iterate; empty when Ipopt stopped without one
  bool converged = false;    // solved to the tolerance or to an acceptable point
  bool cancelled = false;    // the Progress asked to stop
  int iterations = 0;        // the last iteration Ipopt reported
  std::string message;       // how Ipopt stopped, in words
};

// Solves `problem` from `start` (its size is n) with Ipopt's interior-point method.
IpoptSolveResult solveIpopt(const IpoptProblem& problem, const Eigen::VectorXd& start, const IpoptOptions& options,
                            Progress& progress);

} // namespace spheremorph::core
