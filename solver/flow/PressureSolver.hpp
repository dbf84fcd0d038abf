#pragma once
// Linear solvers for the pressure equation: hypre BoomerAMG-preconditioned Krylov (the default,
// cost O(N): iteration counts flat in N) and Eigen's preconditioned Krylov solvers, kept for
// comparison (bench/bench_flow_step).
#include <Eigen/Sparse>
#include <memory>

#include "solver/flow/FlowModel.hpp"

namespace sailtank {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct PressureSolveReport {
    int iterations = 0;
    double relativeResidual = 0.0;
    bool converged = false;
};

class PressureSolver {
public:
    virtual ~PressureSolver() = default;
    virtual const char* name() const = 0;
    // Set up for matrix A (kept by reference until the next call).
    virtual void setMatrix(const SparseRowMatrix& A, bool symmetric) = 0;
    // Solve A x = b from the initial guess in x.
    virtual PressureSolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
    // The next setMatrix builds its preconditioner anew, whatever a reuse policy would keep (for
    // solvers that keep one across matrices; the others build one per matrix anyway).
    virtual void renewPreconditioner() {}
};

// MPI is initialised once per process, idempotently (a serial program needs no mpirun).
void ensureMpiInitialised();

// preconditionerReuse = K > 0: a new matrix (the grid moved) keeps the AMG hierarchy of an earlier
// one for up to K matrices, the Krylov iteration running on the new matrix; it is rebuilt sooner
// when a solve needs 50 % more iterations than the first on that hierarchy, and at once (the solve
// going on from where it stopped) when a solve fails to converge. 0: a new hierarchy per matrix.
class HyprePressureSolver final : public PressureSolver {
public:
    HyprePressureSolver(double tolerance, int maxIterations, int preconditionerReuse = 0);
    ~HyprePressureSolver() override;
    HyprePressureSolver(const HyprePressureSolver&) = delete;
    HyprePressureSolver& operator=(const HyprePressureSolver&) = delete;
    const char* name() const override { return "hypre BoomerAMG"; }
    int hierarchiesBuilt() const;  // AMG set-ups so far
    void setMatrix(const SparseRowMatrix& A, bool symmetric) override;
    PressureSolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
    void renewPreconditioner() override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

class EigenPressureSolver final : public PressureSolver {
public:
    enum class Preconditioner { Diagonal, IncompleteLUT };
    EigenPressureSolver(double tolerance, int maxIterations, Preconditioner preconditioner);
    ~EigenPressureSolver() override;
    const char* name() const override;
    void setMatrix(const SparseRowMatrix& A, bool symmetric) override;
    PressureSolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

std::unique_ptr<PressureSolver> makePressureSolver(const SchemeOptions& options);

}  // namespace sailtank
