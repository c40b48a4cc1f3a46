#include "core/common/ipopt_solve.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <type_traits>

namespace spheremorph::core {

namespace {

using Ipopt::Index;
using Ipopt::Number;
static_assert(std::is_same_v<Index, int> && std::is_same_v<Number, double>,
              "IpoptProblem passes Ipopt's arrays as int and double");

// Thrown from a callback when the user cancels: Ipopt's catch-all ends the solve at once.
struct Cancelled {};

// Ipopt's SolverReturn in words.
std::string statusText(Ipopt::SolverReturn status) {
  switch (status) {
  case Ipopt::SUCCESS: return "converged";
  case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "converged to an acceptable point";
  case Ipopt::MAXITER_EXCEEDED: return "iteration limit reached before convergence";
  case Ipopt::CPUTIME_EXCEEDED: return "CPU time limit reached before convergence";
  case Ipopt::USER_REQUESTED_STOP: return "cancelled";
  case Ipopt::LOCAL_INFEASIBILITY: return "converged to a point of local infeasibility";
  case Ipopt::RESTORATION_FAILURE: return "the restoration phase failed";
  default: return "stopped without convergence (status " + std::to_string(static_cast<int>(status)) + ")";
  }
}

// The TNLP that Ipopt drives: forwards to the problem, starts from `start`, reports progress,
// polls for a cancel and keeps the final iterate.
class Adapter : public Ipopt::TNLP {
public:
  Adapter(const IpoptProblem& problem, const Eigen::VectorXd& start, const IpoptOptions& options, Progress& progress)
      : problem_(problem), start_(start), options_(options), progress_(progress) {}

  IpoptSolveResult result;

  bool get_nlp_info(Index& n, Index& m, Index& nnzJ, Index& nnzH, IndexStyleEnum& style) override {
    n = static_cast<Index>(start_.size());
    problem_.sizes(m, nnzJ, nnzH);
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    std::fill(xl, xl + n, -2e19);
    std::fill(xu, xu + n, 2e19);
    problem_.bounds(xl, xu, gl, gu);
    return true;
  }

  bool get_starting_point(Index n, bool initX, Number* x, bool initZ, Number*, Number*, Index, bool initLambda,
                          Number*) override {
    if (initZ || initLambda) return false;
    std::copy(start_.data(), start_.data() + n, x);
    return initX;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    poll();
    f = problem_.objective(x);
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    poll();
    problem_.gradient(x, grad);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    poll();
    problem_.constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    poll();
    problem_.jacobian(x, rows, cols, values);
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    poll();
    problem_.hessian(x, sigma, lambda, rows, cols, values);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result.iterations = iter;
    progress_.report(std::min(options_.progressCap, iter / options_.progressIterations), options_.stage);
    if (!progress_.cancelled()) return true;
    result.cancelled = true;
    if (options_.cancelInEvaluations) throw Cancelled{};
    return false;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    result.converged = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    result.message = statusText(status);
  }

private:
  void poll() {
    if (options_.cancelInEvaluations && progress_.cancelled()) {
      result.cancelled = true;
      throw Cancelled{};
    }
  }

  const IpoptProblem& problem_;
  const Eigen::VectorXd& start_;
  const IpoptOptions& options_;
  Progress& progress_;
};

} // namespace

IpoptSolveResult solveIpopt(const IpoptProblem& problem, const Eigen::VectorXd& start, const IpoptOptions& options,
                            Progress& progress) {
  Ipopt::SmartPtr<Adapter> nlp = new Adapter(problem, start, options, progress);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options.printLevel);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", options.maxIterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetStringValue("mu_strategy", options.muStrategy);
  app->Options()->SetStringValue("hessian_approximation", "exact");
  for (const auto& [name, value] : options.numbers) app->Options()->SetNumericValue(name, value);
  for (const auto& [name, value] : options.integers) app->Options()->SetIntegerValue(name, value);
  for (const auto& [name, value] : options.strings) app->Options()->SetStringValue(name, value);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return {};
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  app->Jnlst()->FlushBuffer();  // an output_file is complete once this returns
  IpoptSolveResult out = nlp->result;
  out.initialised = true;
  out.status = static_cast<int>(status);
  return out;
}

} // namespace spheremorph::core
