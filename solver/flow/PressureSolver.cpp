#include "solver/flow/PressureSolver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <Eigen/IterativeLinearSolvers>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace sailtank {

void ensureMpiInitialised() {
    static std::once_flag once;
    std::call_once(once, [] {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) {
            int provided = 0;
            MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
            std::atexit([] {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised) MPI_Finalize();
            });
        }
    });
}

struct HyprePressureSolver::Impl {
    double tolerance;
    int maxIterations;
    HYPRE_IJMatrix A = nullptr;
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_Solver amg = nullptr, krylov = nullptr;
    bool symmetric = true;
    bool setUp = false;  // the AMG hierarchy is built on the first solve and reused
    int n = 0;

    void release() {
        if (krylov) (symmetric ? HYPRE_ParCSRPCGDestroy : HYPRE_ParCSRGMRESDestroy)(krylov);
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (A) HYPRE_IJMatrixDestroy(A);
        krylov = amg = nullptr;
        A = nullptr;
        setUp = false;
    }
};

HyprePressureSolver::HyprePressureSolver(double tolerance, int maxIterations)
    : impl_(std::make_unique<Impl>()) {
    ensureMpiInitialised();
    impl_->tolerance = tolerance;
    impl_->maxIterations = maxIterations;
}

HyprePressureSolver::~HyprePressureSolver() { impl_->release(); }

void HyprePressureSolver::setMatrix(const SparseRowMatrix& M, bool symmetric) {
    Impl& s = *impl_;
    s.release();
    s.symmetric = symmetric;
    s.n = int(M.rows());
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, s.n - 1, 0, s.n - 1, &s.A);
    HYPRE_IJMatrixSetObjectType(s.A, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(std::size_t(s.n)), rows(std::size_t(s.n));
    for (int r = 0; r < s.n; ++r) {
        sizes[std::size_t(r)] = M.outerIndexPtr()[r + 1] - M.outerIndexPtr()[r];
        rows[std::size_t(r)] = r;
    }
    HYPRE_IJMatrixSetRowSizes(s.A, sizes.data());
    HYPRE_IJMatrixInitialize(s.A);
    std::vector<HYPRE_Int> cols(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    std::vector<HYPRE_Real> vals(M.valuePtr(), M.valuePtr() + M.nonZeros());
    HYPRE_IJMatrixSetValues(s.A, s.n, sizes.data(), rows.data(), cols.data(), vals.data());
    HYPRE_IJMatrixAssemble(s.A);
    HYPRE_IJMatrixGetObject(s.A, reinterpret_cast<void**>(&s.parA));

    HYPRE_BoomerAMGCreate(&s.amg);
    HYPRE_BoomerAMGSetCoarsenType(s.amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(s.amg, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(s.amg, 4);
    HYPRE_BoomerAMGSetRelaxType(s.amg, symmetric ? 8 : 6);  // l1 symmetric Gauss-Seidel
    HYPRE_BoomerAMGSetStrongThreshold(s.amg, 0.25);
    HYPRE_BoomerAMGSetAggNumLevels(s.amg, 1);
    HYPRE_BoomerAMGSetMaxIter(s.amg, 1);
    HYPRE_BoomerAMGSetTol(s.amg, 0.0);
    HYPRE_BoomerAMGSetPrintLevel(s.amg, 0);
    if (symmetric) {
        HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &s.krylov);
        HYPRE_PCGSetTol(s.krylov, s.tolerance);
        HYPRE_PCGSetMaxIter(s.krylov, s.maxIterations);
        HYPRE_PCGSetTwoNorm(s.krylov, 1);
        HYPRE_PCGSetPrecond(s.krylov, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), s.amg);
    } else {
        HYPRE_ParCSRGMRESCreate(MPI_COMM_SELF, &s.krylov);
        HYPRE_GMRESSetTol(s.krylov, s.tolerance);
        HYPRE_GMRESSetMaxIter(s.krylov, s.maxIterations);
        HYPRE_GMRESSetKDim(s.krylov, 50);
        HYPRE_GMRESSetPrecond(s.krylov, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                              reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), s.amg);
    }
}

PressureSolveReport HyprePressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    Impl& s = *impl_;
    if (!s.A) throw std::logic_error("HyprePressureSolver: solve before setMatrix");
    HYPRE_IJVector hb, hx;
    HYPRE_ParVector pb, px;
    std::vector<HYPRE_Int> idx(std::size_t(s.n));
    for (int r = 0; r < s.n; ++r) idx[std::size_t(r)] = r;
    for (auto [v, data] : {std::pair<HYPRE_IJVector*, const double*>{&hb, b.data()}, std::pair<HYPRE_IJVector*, const double*>{&hx, x.data()}}) {
        HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, s.n - 1, v);
        HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*v);
        HYPRE_IJVectorSetValues(*v, s.n, idx.data(), const_cast<double*>(data));
        HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(hb, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(hx, reinterpret_cast<void**>(&px));
    static_assert(sizeof(HYPRE_Int) == sizeof(int));
    PressureSolveReport report;
    HYPRE_Int its = 0;
    HYPRE_Real res = 0.0;
    if (s.symmetric) {
        if (!s.setUp) HYPRE_ParCSRPCGSetup(s.krylov, s.parA, pb, px);
        HYPRE_ParCSRPCGSolve(s.krylov, s.parA, pb, px);
        HYPRE_PCGGetNumIterations(s.krylov, &its);
        HYPRE_PCGGetFinalRelativeResidualNorm(s.krylov, &res);
    } else {
        if (!s.setUp) HYPRE_ParCSRGMRESSetup(s.krylov, s.parA, pb, px);
        HYPRE_ParCSRGMRESSolve(s.krylov, s.parA, pb, px);
        HYPRE_GMRESGetNumIterations(s.krylov, &its);
        HYPRE_GMRESGetFinalRelativeResidualNorm(s.krylov, &res);
    }
    s.setUp = true;
    HYPRE_ClearAllErrors();
    HYPRE_IJVectorGetValues(hx, s.n, idx.data(), x.data());
    HYPRE_IJVectorDestroy(hb);
    HYPRE_IJVectorDestroy(hx);
    report.iterations = its;
    report.relativeResidual = res;
    report.converged = res <= s.tolerance * 1.0001 || b.norm() == 0.0;
    return report;
}

struct EigenPressureSolver::Impl {
    double tolerance;
    int maxIterations;
    Preconditioner preconditioner;
    bool symmetric = true;
    const SparseRowMatrix* A = nullptr;
    Eigen::ConjugateGradient<SparseRowMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
    Eigen::BiCGSTAB<SparseRowMatrix, Eigen::DiagonalPreconditioner<double>> bicgDiagonal;
    Eigen::BiCGSTAB<SparseRowMatrix, Eigen::IncompleteLUT<double>> bicgIlu;
};

EigenPressureSolver::EigenPressureSolver(double tolerance, int maxIterations, Preconditioner p)
    : impl_(std::make_unique<Impl>()) {
    impl_->tolerance = tolerance;
    impl_->maxIterations = maxIterations;
    impl_->preconditioner = p;
}

EigenPressureSolver::~EigenPressureSolver() = default;

const char* EigenPressureSolver::name() const {
    if (impl_->preconditioner == Preconditioner::IncompleteLUT) return "Eigen BiCGSTAB + IncompleteLUT";
    return impl_->symmetric ? "Eigen CG + diagonal" : "Eigen BiCGSTAB + diagonal";
}

void EigenPressureSolver::setMatrix(const SparseRowMatrix& A, bool symmetric) {
    Impl& s = *impl_;
    s.A = &A;
    s.symmetric = symmetric;
    if (s.preconditioner == Preconditioner::IncompleteLUT) {
        s.bicgIlu.setTolerance(s.tolerance);
        s.bicgIlu.setMaxIterations(s.maxIterations);
        s.bicgIlu.compute(A);
    } else if (symmetric) {
        s.cg.setTolerance(s.tolerance);
        s.cg.setMaxIterations(s.maxIterations);
        s.cg.compute(A);
    } else {
        s.bicgDiagonal.setTolerance(s.tolerance);
        s.bicgDiagonal.setMaxIterations(s.maxIterations);
        s.bicgDiagonal.compute(A);
    }
}

PressureSolveReport EigenPressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    Impl& s = *impl_;
    if (!s.A) throw std::logic_error("EigenPressureSolver: solve before setMatrix");
    PressureSolveReport r;
    auto run = [&](auto& solver) {
        x = solver.solveWithGuess(b, x);
        r.iterations = int(solver.iterations());
        r.relativeResidual = solver.error();
        r.converged = solver.info() == Eigen::Success;
    };
    if (s.preconditioner == Preconditioner::IncompleteLUT) run(s.bicgIlu);
    else if (s.symmetric) run(s.cg);
    else run(s.bicgDiagonal);
    return r;
}

std::unique_ptr<PressureSolver> makePressureSolver(const SchemeOptions& o) {
    if (o.pressureSolver == PressureSolverKind::EigenBiCGSTAB)
        return std::make_unique<EigenPressureSolver>(o.pressureTolerance, o.pressureMaxIterations,
                                                     EigenPressureSolver::Preconditioner::IncompleteLUT);
    return std::make_unique<HyprePressureSolver>(o.pressureTolerance, o.pressureMaxIterations);
}

}  // namespace sailtank
